// Cost term values worked out by hand on small bands, and what each profile
// reports.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/cost_term_registry.hpp"
#include "lookout/planner/band/terms/invisible_human_stopping_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"
#include "lookout/planner/band/terms/kinematics_term.hpp"
#include "lookout/planner/band/teb_planner.hpp"
#include "lookout/planner/band/terms/time_term.hpp"
#include "lookout/planner/band/terms/velocity_term.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

Band threePoses(double x1, double dt0, double x2, double dt1) {
  Band band;
  band.poses = {{0.0, 0.0, 0.0}, {x1, 0.0, 0.0}, {x2, 0.0, 0.0}};
  band.dts = {dt0, dt1};
  band.refreshTimes();
  return band;
}

PlanningScene hiddenHumanAt(double x, double y) {
  PlanningScene scene;  // robot radius 0.34
  InvisibleHuman h;
  h.position = {x, y};
  h.radius = 0.3;
  scene.invisible_humans.push_back(h);
  return scene;
}

TEST(InvisibleHumanTermTest, TheCostOfEquationSixByHand) {
  // Hidden human at (1, 1.64). Pose 1 at (1, 0), t = 0.3 s: d = 1.64 - 0.64 =
  // 1.0 m, within the reaction time: V / d = 1.5, 0.7 over the threshold,
  // cost 2 * 0.7^2 = 0.98. Pose 2 at (1, 1.14)... is off the x axis, so put
  // pose 2 at (2, 0), t = 1.0 s: centre distance sqrt(1 + 1.64^2) = 1.921,
  // d = 1.281, (1.5 - 0.68) / 1.281 = 0.640 < 0.8: no cost.
  const InvisibleHumanTerm term{InvisibleHumanTermConfig{}};
  const PlanningScene scene = hiddenHumanAt(1.0, 1.64);
  const Band band = threePoses(1.0, 0.3, 2.0, 0.7);
  BandGradient grad;
  grad.reset(band.size());
  EXPECT_NEAR(term.evaluate(scene, band, grad), 0.98, 1e-12);
  // d cost / d y_1 = 2 * 2 * 0.7 * (-1.5 / 1.0^2) * (dy / centre = -1) = +4.2.
  EXPECT_NEAR(grad.y[1], 4.2, 1e-12);
  EXPECT_DOUBLE_EQ(grad.t[1], 0.0);  // within the reaction time V / d does not change with t
}

TEST(InvisibleHumanTermTest, AfterTheReactionTimeTheHumanSlowsDown) {
  // Pose 1 at t = 1.0 s, d = 0.5 m: (1.5 - 0.68 * 1) / 0.5 = 1.64, 0.84 over:
  // 2 * 0.84^2 = 1.4112. d cost / d t = 2 * 2 * 0.84 * (-0.68 / 0.5) = -4.5696.
  const InvisibleHumanTerm term{InvisibleHumanTermConfig{}};
  const PlanningScene scene = hiddenHumanAt(1.0, 1.14);
  const Band band = threePoses(1.0, 1.0, 5.0, 0.5);
  BandGradient grad;
  grad.reset(band.size());
  EXPECT_NEAR(term.evaluate(scene, band, grad), 1.4112, 1e-12);
  EXPECT_NEAR(grad.t[1], -4.5696, 1e-12);
  // The paper's V = 1.3: (1.3 - 0.68) / 0.5 = 1.24, 0.44 over: 2 * 0.44^2 = 0.3872.
  InvisibleHumanTermConfig paper;
  paper.human_speed = 1.3;
  EXPECT_NEAR(InvisibleHumanTerm(paper).evaluate(scene, band, grad), 0.3872, 1e-12);
}

TEST(InvisibleHumanTermTest, OffInPassThroughAndClampedWhenTouching) {
  const InvisibleHumanTerm term{InvisibleHumanTermConfig{}};
  PlanningScene scene = hiddenHumanAt(1.0, 0.5);  // pose 1 overlaps the disc
  const Band band = threePoses(1.0, 0.3, 5.0, 0.5);
  BandGradient grad;
  grad.reset(band.size());
  // d clamped to 0.05: 1.5 / 0.05 = 30, 29.2 over: 2 * 29.2^2 = 1705.28; finite.
  EXPECT_NEAR(term.evaluate(scene, band, grad), 1705.28, 1e-9);
  scene.invisible_humans_active = false;
  EXPECT_DOUBLE_EQ(term.evaluate(scene, band, grad), 0.0);
}

InvisibleHumanTermConfig stoppingForm() {
  InvisibleHumanTermConfig c;
  c.formulation = planner::InvisibleHumanFormulation::Stopping;
  return c;
}

TEST(InvisibleHumanStoppingTermTest, TheStoppingWayOverTheGapByHand) {
  // Hidden human at (1, 1.64); pose 1 at (1, 0), reached in 2 s: v = 0.5
  // m/s, d = 1.64 - 0.64 = 1 m. c = 1.5 (0.5 + 0.5 / 0.6) / 1 = 1.5 * 4/3 =
  // 2, 1 over the threshold 1: cost 2 * 1^2 = 2. Pose 2 at (5, 0) in 4 s:
  // v = 1, d = hypot(4, 1.64) - 0.64 = 3.683, c = 1.5 * (0.5 + 1/0.6) / 3.683
  // = 0.88 < 1: nothing.
  const InvisibleHumanStoppingTerm term{stoppingForm()};
  const PlanningScene scene = hiddenHumanAt(1.0, 1.64);
  const Band band = threePoses(1.0, 2.0, 5.0, 4.0);
  BandGradient grad;
  grad.reset(band.size());
  EXPECT_NEAR(term.evaluate(scene, band, grad), 2.0, 1e-12);
  // d cost / d c = 2 * 2 * 1 = 4. Through d: d c / d d = -2, d d / d y_1 =
  // -1 (the human is above): +8. Through v: d c / d v = 1.5 / 0.6 = 2.5, so
  // d cost / d v = 10; d v / d x_1 = 1 / 2 s: +5; d v / d dt_0 = -0.5 / 2:
  // -2.5 (arriving later, i.e. slower, is cheaper); nothing on the clock.
  EXPECT_NEAR(grad.y[1], 8.0, 1e-12);
  EXPECT_NEAR(grad.x[1], 5.0, 1e-12);
  EXPECT_NEAR(grad.dt[0], -2.5, 1e-12);
  EXPECT_DOUBLE_EQ(grad.t[1], 0.0);
}

TEST(InvisibleHumanStoppingTermTest, WaitingBesideTheHumanCostsTheSameHoweverLong) {
  // Poses 0 and 1 both at the origin (standing), the human at (0, 1.14):
  // d = 0.5. Stopping: v = 0, c = 1.5 * 0.5 / 0.5 = 1.5, cost 2 * 0.5^2 =
  // 0.5 whether the wait lasts 0.3 s or 3 s. The paper's clock instead
  // forgets the human: 1.5 / 0.5 = 3 within the reaction time (cost
  // 2 * 2.2^2 = 9.68), but 1.5 - 0.68 * 3 < 0 after 3 s (cost 0), which is
  // why postponing pays there. Pose 2, 5 m on in 10 s, costs nothing in both.
  const PlanningScene scene = hiddenHumanAt(0.0, 1.14);
  const InvisibleHumanStoppingTerm stopping{stoppingForm()};
  const InvisibleHumanTerm paper{InvisibleHumanTermConfig{}};
  BandGradient grad;
  grad.reset(3);
  EXPECT_NEAR(stopping.evaluate(scene, threePoses(0.0, 0.3, 5.0, 10.0), grad), 0.5, 1e-12);
  EXPECT_NEAR(stopping.evaluate(scene, threePoses(0.0, 3.0, 5.0, 10.0), grad), 0.5, 1e-12);
  EXPECT_NEAR(paper.evaluate(scene, threePoses(0.0, 0.3, 5.0, 10.0), grad), 9.68, 1e-12);
  EXPECT_DOUBLE_EQ(paper.evaluate(scene, threePoses(0.0, 3.0, 5.0, 10.0), grad), 0.0);
}

TEST(InvisibleHumanStoppingTermTest, ChosenByTheFormulationAndChecked) {
  TebConfig config;
  config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  CostTerms terms = makeCostTerms(config, tebProfile("cohan-invisible"));
  EXPECT_NE(dynamic_cast<const InvisibleHumanStoppingTerm*>(terms.back().get()), nullptr);
  EXPECT_STREQ(terms.back()->name(), "invisible_human");
  EXPECT_NO_THROW(validateTebConfig(config));
  // The one name table, both ways.
  EXPECT_STREQ(formulationNames().name(InvisibleHumanFormulation::Stopping), "stopping");
  EXPECT_EQ(formulationNames().find("paper"), InvisibleHumanFormulation::Paper);
  EXPECT_EQ(formulationNames().find("sight"), std::nullopt);
  config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  config.invisible_human.braking = 0.0;
  EXPECT_THROW(validateTebConfig(config), sim::ConfigError);
}

TEST(BandTermsTest, TimeVelocityAndKinematicsByHand) {
  // 1 m in 2 s (0.5 m/s) then 1 m in 1.25 s (0.8 m/s): time 3.25 s; the
  // second interval is 0.8 - (0.7 - 0.01) = 0.11 m/s over: 100 * 0.11^2 =
  // 1.21. On a straight line with headings along it the arc residual is zero.
  const Band band = threePoses(1.0, 2.0, 2.0, 1.25);
  const PlanningScene scene;
  BandGradient grad;
  grad.reset(band.size());
  EXPECT_NEAR(TimeTerm(TimeTermConfig{}).evaluate(scene, band, grad), 3.25, 1e-12);
  EXPECT_NEAR(VelocityTerm(VelocityTermConfig{}).evaluate(scene, band, grad), 1.21, 1e-12);
  EXPECT_NEAR(KinematicsTerm(KinematicsTermConfig{}).evaluate(scene, band, grad), 0.0, 1e-12);
  // A sideways step of 0.1 m with both headings 0: e = 2 * 0.1 = 0.2, 1000 * 0.04 = 40.
  Band sideways = threePoses(1.0, 1.0, 2.0, 1.0);
  sideways.poses[2].y = 0.1;
  EXPECT_NEAR(KinematicsTerm(KinematicsTermConfig{}).evaluate(scene, sideways, grad), 40.0, 1e-12);
}

TEST(TermListTest, EachProfileHasItsTerms) {
  auto names = [](const TebProfile& profile) {
    std::vector<std::string> out;
    for (const auto& term : makeCostTerms(TebConfig{}, profile)) out.push_back(term->name());
    return out;
  };
  const std::vector<std::string> common{"time", "velocity", "acceleration", "kinematics", "obstacle", "path"};
  std::vector<std::string> smb = common;
  smb.push_back("human_obstacle");
  EXPECT_EQ(names(tebProfile("smb")), smb);
  std::vector<std::string> cohan = common;
  for (const char* n : {"human_safety", "time_to_collision", "directional", "visibility"}) cohan.push_back(n);
  EXPECT_EQ(names(tebProfile("cohan")), cohan);
  cohan.push_back("invisible_human");
  EXPECT_EQ(names(tebProfile("cohan-invisible")), cohan);
}

TEST(TermListTest, TheRegistryNamesEachTermOnceAsItReportsItself) {
  std::vector<std::string> names;
  for (const CostTermEntry& entry : costTermRegistry()) {
    EXPECT_EQ(std::count(names.begin(), names.end(), entry.name), 0) << entry.name << " twice";
    names.push_back(entry.name);
    EXPECT_EQ(entry.make(TebConfig{})->name(), entry.name);
  }
  // A profile that knows everything optimizes every term, in the registry's order.
  const TebProfile all{"all", {Knowledge::HumanObstacles, Knowledge::HumanAware, Knowledge::InvisibleHumans}, false};
  std::vector<std::string> made;
  for (const auto& term : makeCostTerms(TebConfig{}, all)) made.push_back(term->name());
  EXPECT_EQ(made, names);
}

TEST(TermListTest, EachTermsConfigBlockIsItsOwnListUnderItsName) {
  // planner.teb: the planner's own blocks, then one block per term, in the
  // registry's order, each the list from the term's own files.
  std::vector<std::string> keys;
  for (const sim::FieldSpec& spec : tebConfigFields().fields()) keys.push_back(spec.key);
  std::vector<std::string> expected{"band", "optimizer", "modes", "fallback", "patience", "keep_right", "pull_over"};
  for (const CostTermEntry& entry : costTermRegistry()) expected.push_back(entry.name);
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(tebConfigFields().find("human_safety")->block, &humanSafetyTermFields());
  EXPECT_EQ(tebConfigFields().find("invisible_human")->block, &invisibleHumanTermFields());
}

TEST(TermListTest, ThePlanReportsEachTermsShareSummingToTheCost) {
  const std::vector<Vec2> path = testing::straightPath({0.0, 0.0}, {10.0, 0.0});
  TebPlanner planner(TebConfig{}, tebProfile("cohan-invisible"), testing::kPr2);
  LocalPlannerInput input;
  input.robot.pose = {0.0, 0.0, 0.0};
  input.goal = {10.0, 0.0, 0.0};
  input.global_path = &path;
  InvisibleHuman hidden;
  hidden.position = {1.0, 1.0};
  input.invisible_humans.push_back(hidden);
  const LocalPlannerOutput out = planner.plan(input);
  ASSERT_TRUE(out.ok);
  ASSERT_EQ(out.costs.size(), 11u);
  double sum = 0.0;
  for (const TermCost& c : out.costs) sum += c.cost;
  EXPECT_NEAR(sum, planner.lastResult().cost, 1e-9);
  const auto invisible = std::find_if(out.costs.begin(), out.costs.end(),
                                      [](const TermCost& c) { return c.name == "invisible_human"; });
  ASSERT_NE(invisible, out.costs.end());
  EXPECT_GT(invisible->cost, 0.0);  // 1.41 m centre to centre, 0.77 m surface: active
}

}  // namespace
}  // namespace lookout::planner
