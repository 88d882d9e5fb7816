// Every registered cost term's gradient against central finite differences,
// on one band built so that every term is active: intervals fast enough to
// break the speed limits and uneven enough to break the acceleration limits,
// headings off the chords, a wall close by, humans standing, crossing,
// walking away and coming on, and an invisible human beside the way.
//
// The cases come from the registry (cost_term_registry.hpp): one per term,
// and one per other value of each choice in the term's config block (the
// invisible-human term's formulation gives its stopping form), so that a
// term added to the registry, or a formulation added to a term, is checked
// without editing this file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "lookout/planner/band/cost_term_registry.hpp"
#include "lookout/planner/band/teb_optimizer.hpp"
#include "lookout/sim/field_list.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

PlannedHuman human(double x, double y, double vx, double vy) {
  PlannedHuman h;
  h.position = Vec2(x, y);
  h.velocity = Vec2(vx, vy);
  h.radius = 0.3;
  return h;
}

struct GradientScene {
  sim::DistanceField field;
  PlanningScene scene;
  Band band;

  GradientScene() : field(testing::boxWorld(10.0, 6.0, {{0.0, 0.0, 10.0, 2.2}})) {
    // The wall's top is y = 2.2; the band runs 0.5 to 0.8 m above it (centre).
    const double xs[] = {1.0, 1.31, 1.68, 2.05, 2.33, 2.71, 3.02, 3.40};
    const double ys[] = {2.80, 2.83, 2.91, 2.95, 3.02, 2.97, 2.90, 2.86};
    const double yaws[] = {0.05, 0.12, 0.21, 0.08, -0.05, -0.19, -0.12, 0.03};
    for (int k = 0; k < 8; ++k) band.poses.push_back({xs[k], ys[k], yaws[k]});
    band.dts = {0.22, 0.35, 0.41, 0.28, 0.33, 0.45, 0.30};
    band.refreshTimes();  // 0, 0.22, 0.57, 0.98, 1.26, 1.59, 2.04, 2.34: none at 0.5 s

    scene.robot_radius = 0.34;
    scene.start_twist = {0.2, 0.1};
    scene.end_at_rest = true;
    scene.field = &field;
    scene.local_path = testing::straightPath({1.0, 2.7}, {4.0, 2.7});
    scene.humans.emplace_back(human(2.4, 3.75, 0.0, 0.0));    // standing beside the way
    scene.humans.emplace_back(human(3.9, 2.75, -0.9, 0.05));  // coming on
    scene.humans.emplace_back(human(3.3, 3.55, 0.5, 0.1));    // walking away, ahead
    InvisibleHuman hidden;
    hidden.position = Vec2(2.6, 3.9);
    hidden.radius = 0.3;
    scene.invisible_humans.push_back(hidden);
  }
};

double costOf(const TebOptimizer& optimizer, const PlanningScene& scene, Band band) {
  band.refreshTimes();
  BandGradient unused;
  return optimizer.evaluate(scene, band, unused);
}

struct GradientCase {
  std::string name;   // the term's, or term_choice for a choice of its config
  std::size_t entry;  // the term's line in costTermRegistry()
  TebConfig config;
};

// A test name's characters: letters, digits and underscores.
std::string testName(std::string name) {
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::vector<GradientCase> makeCases() {
  std::vector<GradientCase> cases;
  const std::vector<CostTermEntry>& registry = costTermRegistry();
  for (std::size_t i = 0; i < registry.size(); ++i) {
    const CostTermEntry& entry = registry[i];
    cases.push_back({entry.name, i, TebConfig{}});
    // The term's block in the planner's field list, and each choice in it.
    const sim::FieldSpec* block = tebConfigFields().find(entry.name);
    if (block == nullptr || block->block == nullptr) continue;
    for (const sim::FieldSpec& field : block->block->fields()) {
      if (field.kind != sim::FieldKind::Choice) continue;
      TebConfig defaults;
      const std::string chosen = field.choice_name(block->at(&defaults));
      for (const std::string& choice : field.choices) {
        if (choice == chosen) continue;
        GradientCase variant{testName(entry.name + "_" + choice), i, TebConfig{}};
        if (!field.set_choice(block->at(&variant.config), choice)) continue;
        cases.push_back(std::move(variant));
      }
    }
  }
  return cases;
}

const std::vector<GradientCase>& cases() {
  static const std::vector<GradientCase> all = makeCases();
  return all;
}

class TermGradientTest : public ::testing::TestWithParam<int> {};

TEST_P(TermGradientTest, MatchesCentralDifferences) {
  const GradientCase& test_case = cases()[static_cast<std::size_t>(GetParam())];
  const CostTermEntry& entry = costTermRegistry()[test_case.entry];
  const std::string& name = test_case.name;
  CostTerms one;
  one.push_back(entry.make(test_case.config));
  ASSERT_STREQ(one.front()->name(), entry.name.c_str());
  const TebOptimizer optimizer(OptimizerConfig{}, std::move(one));

  const GradientScene g;
  BandGradient grad;
  const double cost = optimizer.evaluate(g.scene, g.band, grad);
  EXPECT_GT(cost, 0.0) << name << " is not active in the test scene";

  // Each coordinate of each pose and each interval, stepped by h either way:
  // the central difference's error is O(h^2) ~ 1e-12 relative.
  const double h = 1e-6;
  double largest = 0.0;
  std::vector<double> analytic, numeric;
  std::vector<std::string> labels;
  for (int k = 0; k < g.band.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      Band plus = g.band, minus = g.band;
      double* p = c == 0 ? &plus.poses[k].x : c == 1 ? &plus.poses[k].y : &plus.poses[k].yaw;
      double* m = c == 0 ? &minus.poses[k].x : c == 1 ? &minus.poses[k].y : &minus.poses[k].yaw;
      *p += h;
      *m -= h;
      numeric.push_back((costOf(optimizer, g.scene, plus) - costOf(optimizer, g.scene, minus)) / (2 * h));
      analytic.push_back(c == 0 ? grad.x[k] : c == 1 ? grad.y[k] : grad.yaw[k]);
      labels.push_back(std::string("xyz").substr(c, 1) + std::to_string(k));
    }
  }
  for (int k = 0; k + 1 < g.band.size(); ++k) {
    Band plus = g.band, minus = g.band;
    plus.dts[k] += h;
    minus.dts[k] -= h;
    numeric.push_back((costOf(optimizer, g.scene, plus) - costOf(optimizer, g.scene, minus)) / (2 * h));
    analytic.push_back(grad.dt[k]);
    labels.push_back("dt" + std::to_string(k));
  }
  for (double n : numeric) largest = std::max(largest, std::abs(n));
  EXPECT_GT(largest, 0.0) << name << " has no gradient in the test scene";
  for (std::size_t i = 0; i < numeric.size(); ++i) {
    EXPECT_NEAR(analytic[i], numeric[i], 1e-6 * std::max(largest, 1.0) + 1e-5 * std::abs(numeric[i]))
        << name << " d/d " << labels[i];
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTerm, TermGradientTest, ::testing::Range(0, static_cast<int>(cases().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return cases()[static_cast<std::size_t>(info.param)].name;
                         });

// The registry's terms with a choice in their config get a case per choice.
TEST(TermGradientCases, EveryTermAndEveryFormulationHasACase) {
  std::vector<std::string> names;
  for (const GradientCase& c : cases()) names.push_back(c.name);
  for (const CostTermEntry& entry : costTermRegistry()) {
    EXPECT_NE(std::find(names.begin(), names.end(), entry.name), names.end()) << entry.name;
  }
  const auto stopping = std::find(names.begin(), names.end(), "invisible_human_stopping");
  ASSERT_NE(stopping, names.end());
  EXPECT_EQ(cases()[static_cast<std::size_t>(stopping - names.begin())].config.invisible_human.formulation,
            InvisibleHumanFormulation::Stopping);
  EXPECT_EQ(names.size(), costTermRegistry().size() + 1);  // one term has a choice of two formulations
}

// The solve reports the costs at its start and at its solution from the
// evaluations it made: they must be what evaluating those bands gives, bit
// for bit, term by term.
TEST(TebOptimizerCosts, TheStartAndTheSolutionCostWhatEvaluatingThemGives) {
  CostTerms all;
  for (const CostTermEntry& entry : costTermRegistry()) all.push_back(entry.make(TebConfig{}));
  const TebOptimizer optimizer(OptimizerConfig{}, std::move(all));
  const GradientScene g;
  Band band = g.band;  // its intervals lie within [0.05, 1] s, so the solve starts from it as it is
  const OptimizerResult result = optimizer.optimize(g.scene, 0.05, 1.0, band);
  ASSERT_TRUE(result.ok) << result.status;
  BandGradient grad;
  EXPECT_EQ(result.initial_cost, optimizer.evaluate(g.scene, g.band, grad));
  std::vector<TermCost> costs;
  EXPECT_EQ(result.cost, optimizer.evaluate(g.scene, band, grad, &costs));
  ASSERT_EQ(result.costs.size(), costs.size());
  for (std::size_t i = 0; i < costs.size(); ++i) {
    EXPECT_EQ(result.costs[i].name, costs[i].name);
    EXPECT_EQ(result.costs[i].cost, costs[i].cost) << costs[i].name;
  }
  EXPECT_LT(result.cost, result.initial_cost);  // the solve improved on its start
  EXPECT_GT(result.evaluations, 1);
}

}  // namespace
}  // namespace lookout::planner
