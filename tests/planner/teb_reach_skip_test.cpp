// The human-aware terms skip people and poses beyond their reach (a box per
// band, then a bound per pose without a square root); skipping must give the
// cost and gradient of evaluating every pair, bit for bit. Checked on a case
// worked by hand and on random scenes against the terms with skipping off.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/terms/directional_term.hpp"
#include "lookout/planner/band/terms/human_safety_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"
#include "lookout/planner/band/terms/time_to_collision_term.hpp"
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

// A random band of n poses heading along +x, and people around it, some of
// them walking a prediction that turns, and three hidden ones.
struct RandomScenes {
  std::mt19937 random{11};
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  double between(double a, double b) { return a + (b - a) * unit(random); }

  Band band(int n, double step) {
    Band band;
    Pose2 pose{0.0, 0.0, between(-0.5, 0.5)};
    for (int k = 0; k < n; ++k) {
      band.poses.push_back(pose);
      pose.x += between(0.0, step);
      pose.y += between(-0.1, 0.1);
      pose.yaw += between(-0.2, 0.2);
      if (k + 1 < n) band.dts.push_back(between(0.1, 0.5));
    }
    band.refreshTimes();
    return band;
  }

  PlanningScene scene(int people, double x_max) {
    PlanningScene scene;
    for (int i = 0; i < people; ++i) {
      PlannedHuman h = standing(between(-3.0, x_max), between(-3.0, 3.0));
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
      hidden.position = {between(-2.0, x_max - 2.0), between(-3.0, 3.0)};
      scene.invisible_humans.push_back(hidden);
    }
    return scene;
  }
};

// Skipping on and off; returns how many of the four terms had a cost.
int expectSkippingChangesNothing(const PlanningScene& scene, const Band& band) {
  const Evaluated d = evaluate(DirectionalTerm(DirectionalTermConfig{}), scene, band);
  expectIdentical(d, evaluate(DirectionalTerm(DirectionalTermConfig{}, false), scene, band));
  const Evaluated s = evaluate(HumanSafetyTerm(HumanSafetyTermConfig{}), scene, band);
  expectIdentical(s, evaluate(HumanSafetyTerm(HumanSafetyTermConfig{}, false), scene, band));
  const Evaluated v = evaluate(VisibilityTerm(VisibilityTermConfig{}), scene, band);
  expectIdentical(v, evaluate(VisibilityTerm(VisibilityTermConfig{}, false), scene, band));
  const InvisibleHumanTermConfig invisible;  // the paper's formulation
  const Evaluated i = evaluate(InvisibleHumanTerm(invisible), scene, band);
  expectIdentical(i, evaluate(InvisibleHumanTerm(invisible, false), scene, band));
  return (d.cost > 0.0) + (s.cost > 0.0) + (v.cost > 0.0) + (i.cost > 0.0);
}

// Random bands, walking people and hidden ones, many of them at the edge of
// a term's reach: skipping changes nothing.
TEST(ReachSkipTest, SkippingGivesTheCostAndGradientOfEveryPair) {
  RandomScenes random;
  int active = 0;  // pairs with a cost, so that the case is not empty
  for (int trial = 0; trial < 200; ++trial) {
    const Band band = random.band(3 + trial % 20, 0.3);
    const PlanningScene scene = random.scene(8, 8.0);
    active += expectSkippingChangesNothing(scene, band);
    if (testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
  EXPECT_GT(active, 300);  // most trials have costs to compare
}

// The terms keep their marks on the stack for up to 256 poses and, for the
// directional cost, 64 people a word: a longer band and a larger crowd take
// the other paths.
TEST(ReachSkipTest, LongBandsAndLargeCrowdsToo) {
  RandomScenes random;
  for (int trial = 0; trial < 4; ++trial) {
    const Band band = random.band(trial % 2 == 0 ? 300 : 40, 0.05);  // 15 m or 2 m
    const PlanningScene scene = random.scene(trial < 2 ? 70 : 130, 16.0);
    // with 70 or more people about, at least three of the four terms cost
    EXPECT_GE(expectSkippingChangesNothing(scene, band), 3) << "trial " << trial;
    if (testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
}

// The time-to-collision term marks the poses that may be on a collision
// course two at a time, then decides those: its cost must be that of the
// plain formula over every pair (TimeToCollisionTerm's header), here on a
// band of 301 poses with 70 people, and on a short one.
TEST(ReachSkipTest, TheTimeToCollisionCostIsThatOfEveryPair) {
  RandomScenes random;
  const TimeToCollisionTermConfig config;  // threshold 5 s, margin 0, weight 2
  for (int trial = 0; trial < 4; ++trial) {
    const Band band = random.band(trial % 2 == 0 ? 301 : 13, 0.05);  // odd: the last pose takes the scalar test
    const PlanningScene scene = random.scene(70, 16.0);
    const BandCache cache(scene, band);
    double expected = 0.0;
    int pairs = 0;
    for (int h = 0; h < static_cast<int>(scene.humans.size()); ++h) {
      const double R = scene.robot_radius + scene.humans[h].radius() + config.margin;
      for (int k = 1; k < band.size(); ++k) {
        const HumanMotion::Sample s = scene.humans[h].sample(band.times[k]);
        const Vec2 C = s.position - band.poses[k].position();
        const Vec2 V = cache.robotVelocity(k) - s.velocity;
        const double cc = C.dot(C), cv = C.dot(V), vv = V.dot(V);
        double error = 0.0;
        if (cc <= R * R) {
          error = config.threshold;
        } else {
          const double disc = cv * cv - vv * (cc - R * R);
          if (vv < 1e-9 || cv <= 0.0 || disc <= 0.0) continue;
          const double tau = (cv - std::sqrt(disc)) / vv;
          if (tau >= config.threshold) continue;
          error = (config.threshold - tau) * disc / (vv * R * R);
        }
        expected += config.weight * error * error;
        ++pairs;
      }
    }
    EXPECT_GT(pairs, 0) << "trial " << trial;
    const Evaluated got = evaluate(TimeToCollisionTerm(config), scene, band);
    EXPECT_NEAR(got.cost, expected, 1e-9 * expected) << "trial " << trial << ", " << pairs << " pairs";
  }
}

}  // namespace
}  // namespace lookout::planner
