// The human-aware terms skip people and poses beyond their reach (a box per
// band, then a bound per pose without a square root); skipping must give the
// cost and gradient of evaluating every pair, bit for bit. Checked on a case
// worked by hand and on random scenes against the terms with skipping off.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/terms/directional_term.hpp"
#include "lookout/planner/band/terms/human_safety_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"
#include "lookout/planner/band/terms/visibility_term.hpp"

namespace lookout::planner {
namespace {

PlannedHuman standing(double x, double y) {
  PlannedHuman h;
  h.position = {x, y};
  return h;
}

struct Evaluated {
  double cost = 0.0;
  BandGradient grad;
};

Evaluated evaluate(const CostTerm& term, const PlanningScene& scene, const Band& band) {
  Evaluated e;
  e.grad.reset(band.size());
  const BandCache cache(scene, band);
  e.cost = term.evaluate(scene, band, cache, e.grad);
  return e;
}

// Bit for bit: == on every double (none is NaN here).
void expectIdentical(const Evaluated& a, const Evaluated& b) {
  EXPECT_EQ(a.cost, b.cost);
  for (std::size_t k = 0; k < a.grad.x.size(); ++k) {
    EXPECT_EQ(a.grad.x[k], b.grad.x[k]) << "x " << k;
    EXPECT_EQ(a.grad.y[k], b.grad.y[k]) << "y " << k;
    EXPECT_EQ(a.grad.yaw[k], b.grad.yaw[k]) << "yaw " << k;
    EXPECT_EQ(a.grad.t[k], b.grad.t[k]) << "t " << k;
  }
  for (std::size_t k = 0; k < a.grad.dt.size(); ++k) EXPECT_EQ(a.grad.dt[k], b.grad.dt[k]) << "dt " << k;
}

TEST(ReachSkipTest, TheDirectionalCostByHandWithAPersonOnTheBoundAndOneBeyond) {
  // Poses (0, 0), (0.5, 0), (1, 0), one second apart: the robot's velocity is
  // (0.5, 0) at poses 1 and 2 (pose 2 takes the interval before it).
  // Person A stands at (2.5, 0). Pose 1: |d| = 2, closing 0.5, value
  // (0.5 + 0.5 + 1) / 2 = 1.0, not above the threshold 1: no cost; the bound
  // (2 * 0.5 + 0 + 1) / 2 = 1 is not below it either, so the exact test
  // decides. Pose 2: |d| = 1.5, value 2 / 1.5 = 4/3, over by 1/3: cost
  // 2 * (1/3)^2 = 2/9.
  // Person B stands at (4, 0): the band's box reaches x = 1, 3 m from B,
  // beyond (2 * 0.5 + 0 + 1) / 1 = 2 m: skipped for the whole band.
  Band band;
  band.poses = {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  band.dts = {1.0, 1.0};
  band.refreshTimes();
  PlanningScene scene;
  scene.humans.emplace_back(standing(2.5, 0.0));
  scene.humans.emplace_back(standing(4.0, 0.0));
  const DirectionalTermConfig config;  // threshold 1, weight 2
  const Evaluated skipping = evaluate(DirectionalTerm(config), scene, band);
  EXPECT_NEAR(skipping.cost, 2.0 / 9.0, 1e-12);
  expectIdentical(skipping, evaluate(DirectionalTerm(config, false), scene, band));
}

TEST(ReachSkipTest, TheSafetyCostByHandWithAPoseJustBeyondItsReach) {
  // Reach 0.34 + 0.3 + 0.6 = 1.24 m, centre to centre. A person standing at
  // (1, 1.2): pose 1 at (0.5, 0) is sqrt(0.25 + 1.44) = 1.3 m away, beyond;
  // pose 2 at (1, 0) is 1.2 m away, 0.04 m short: cost 50 * 0.04^2 = 0.08.
  Band band;
  band.poses = {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  band.dts = {1.0, 1.0};
  band.refreshTimes();
  PlanningScene scene;
  scene.humans.emplace_back(standing(1.0, 1.2));
  const HumanSafetyTermConfig config;
  const Evaluated skipping = evaluate(HumanSafetyTerm(config), scene, band);
  EXPECT_NEAR(skipping.cost, 0.08, 1e-12);
  expectIdentical(skipping, evaluate(HumanSafetyTerm(config, false), scene, band));
}

// Random bands, walking people and hidden ones, many of them at the edge of
// a term's reach: skipping changes nothing.
TEST(ReachSkipTest, SkippingGivesTheCostAndGradientOfEveryPair) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * unit(random); };
  const DirectionalTermConfig directional;
  const HumanSafetyTermConfig safety;
  const VisibilityTermConfig visibility;
  const InvisibleHumanTermConfig invisible;  // the paper's formulation
  int active = 0;  // pairs with a cost, so that the case is not empty
  for (int trial = 0; trial < 200; ++trial) {
    Band band;
    const int n = 3 + trial % 20;
    Pose2 pose{0.0, 0.0, between(-0.5, 0.5)};
    for (int k = 0; k < n; ++k) {
      band.poses.push_back(pose);
      pose.x += between(0.0, 0.3);
      pose.y += between(-0.1, 0.1);
      pose.yaw += between(-0.2, 0.2);
      if (k + 1 < n) band.dts.push_back(between(0.1, 0.5));
    }
    band.refreshTimes();
    PlanningScene scene;
    for (int i = 0; i < 8; ++i) {
      PlannedHuman h = standing(between(-3.0, 8.0), between(-3.0, 3.0));
      h.velocity = {between(-1.2, 1.2), between(-0.5, 0.5)};
      if (i % 3 == 0) {  // a prediction that turns, uniform knots 0.4 s apart
        Vec2 p = h.position;
        for (int j = 0; j < 8; ++j) {
          h.prediction.push_back({{p.x(), p.y(), 0.0}, 0.4 * j});
          p += 0.4 * Vec2(h.velocity.x(), h.velocity.y() + 0.3 * (j % 2 == 0 ? 1.0 : -1.0));
        }
      }
      scene.humans.emplace_back(h);
    }
    for (int i = 0; i < 3; ++i) {
      InvisibleHuman hidden;
      hidden.position = {between(-2.0, 6.0), between(-3.0, 3.0)};
      scene.invisible_humans.push_back(hidden);
    }
    const Evaluated d = evaluate(DirectionalTerm(directional), scene, band);
    expectIdentical(d, evaluate(DirectionalTerm(directional, false), scene, band));
    const Evaluated s = evaluate(HumanSafetyTerm(safety), scene, band);
    expectIdentical(s, evaluate(HumanSafetyTerm(safety, false), scene, band));
    const Evaluated v = evaluate(VisibilityTerm(visibility), scene, band);
    expectIdentical(v, evaluate(VisibilityTerm(visibility, false), scene, band));
    const Evaluated i = evaluate(InvisibleHumanTerm(invisible), scene, band);
    expectIdentical(i, evaluate(InvisibleHumanTerm(invisible, false), scene, band));
    active += (d.cost > 0.0) + (s.cost > 0.0) + (v.cost > 0.0) + (i.cost > 0.0);
    if (testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
  EXPECT_GT(active, 300);  // most trials have costs to compare
}

}  // namespace
}  // namespace lookout::planner
