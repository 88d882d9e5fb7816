// Every cost term's gradient against central finite differences, on one band
// built so that every term is active: intervals fast enough to break the
// speed limits and uneven enough to break the acceleration limits, headings
// off the chords, a wall close by, humans standing, crossing, walking away
// and coming on, and an invisible human beside the way.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "planner/cost_terms.hpp"
#include "planner/teb_optimizer.hpp"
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

// All 12 terms (every switch on, the human-obstacle one too); case 12 is the
// invisible-human term's "stopping" formulation, in the last term's place.
constexpr int kCases = 13;
CostTerms termsFor(int index) {
  TebProfile all;
  all.human_obstacles = all.human_aware = all.invisible_humans = true;
  TebConfig config;
  if (index == 12) config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  return makeCostTerms(config, all);
}
std::string caseName(int index) {
  const std::string name = termsFor(index)[std::min(index, 11)]->name();
  return index == 12 ? name + "_stopping" : name;
}

class TermGradientTest : public ::testing::TestWithParam<int> {};

TEST_P(TermGradientTest, MatchesCentralDifferences) {
  CostTerms terms = termsFor(GetParam());
  ASSERT_EQ(terms.size(), 12u);
  const int index = std::min(GetParam(), 11);
  const std::string name = caseName(GetParam());
  CostTerms one;
  one.push_back(std::move(terms[index]));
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

INSTANTIATE_TEST_SUITE_P(EveryTerm, TermGradientTest, ::testing::Range(0, kCases),
                         [](const ::testing::TestParamInfo<int>& info) { return caseName(info.param); });

}  // namespace
}  // namespace lookout::planner
