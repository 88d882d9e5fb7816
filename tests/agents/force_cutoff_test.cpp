// The pair-force and wall cut-offs (human_cutoff, wall_cutoff): a cut-off
// wider than the hall changes nothing, bit for bit (the grid sums the same
// neighbours in the same order as the loop over all); the suggested 5 m and
// 1.5 m move people by millimetres over 20 s of a crossing crowd; and a pair
// beyond the cut-off does not push at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lookout/agents/social_force.hpp"
#include "lookout/agents/triggers/at_time.hpp"
#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

// 24 people in a 20 x 12 m hall with walls all round: two groups of 12 that
// cross each other, one walking right along y = 3..8.5, one left.
std::vector<HumanConfig> crossingCrowd(double human_cutoff, double wall_cutoff) {
  std::vector<HumanConfig> humans;
  for (int i = 0; i < 24; ++i) {
    const double y = 3.0 + 0.5 * (i % 12);
    const bool rightwards = i < 12;
    HumanConfig h = testing::walker({rightwards ? 2.0 + (i % 3) : 18.0 - (i % 3), y},
                                    {{rightwards ? 18.0 : 2.0, y + (rightwards ? 0.2 : -0.2)}});
    h.social.human_cutoff = human_cutoff;
    h.social.wall_cutoff = wall_cutoff;
    humans.push_back(h);
  }
  return humans;
}

SmallWorld hall() {
  sim::OccupancyGrid grid = testing::freeGrid(20.0, 12.0, 0.05, Vec2::Zero());
  testing::fillBox(grid, {0.0, 0.0}, {20.0, 0.3});
  testing::fillBox(grid, {0.0, 11.7}, {20.0, 12.0});
  testing::fillBox(grid, {0.0, 0.0}, {0.3, 12.0});
  testing::fillBox(grid, {19.7, 0.0}, {20.0, 12.0});
  return SmallWorld(grid);
}

// The positions of everyone after each of 2000 steps (20 s).
std::vector<std::vector<Vec2>> walk(const std::vector<HumanConfig>& humans) {
  SmallWorld w = hall();
  Crowd crowd(humans, w.world, w.field);
  std::vector<std::vector<Vec2>> positions;
  for (int k = 0; k < 2000; ++k) {
    testing::step(w, crowd, testing::robotAt({-50.0, -50.0}));
    std::vector<Vec2> now;
    for (const HumanState& s : crowd.states()) now.push_back(s.position);
    positions.push_back(now);
  }
  return positions;
}

std::vector<std::vector<Vec2>> walk(double human_cutoff, double wall_cutoff) {
  return walk(crossingCrowd(human_cutoff, wall_cutoff));
}

double largestGap(const std::vector<std::vector<Vec2>>& a, const std::vector<std::vector<Vec2>>& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) gap = std::max(gap, (a[k][i] - b[k][i]).norm());
  }
  return gap;
}

TEST(ForceCutoff, ACutoffWiderThanTheHallChangesNothing) {
  // The hall's diagonal is 23.3 m, so at 30 m everyone is a neighbour, and the
  // largest clearance in the hall is under 6 m.
  EXPECT_EQ(largestGap(walk(0.0, 0.0), walk(30.0, 30.0)), 0.0);
}

// The crowd works a pair's exp out once for both ends only when both walk
// the neighbour lists, see each other within their cut-offs and share B and
// step_time. A crowd that mixes all of it (other B, other step_time, people
// starting 2 s late, some with no cut-off among those with one) walks as it
// does with every pair summed: a cut-off wider than the hall keeps the bits.
TEST(ForceCutoff, ACutoffWiderThanTheHallChangesNothingWithMixedParameters) {
  auto mixed = [](double cutoff) {
    std::vector<HumanConfig> humans = crossingCrowd(cutoff, 0.0);
    for (std::size_t i = 0; i < humans.size(); ++i) {
      SocialForceParams& p = humans[i].social;
      if (i % 3 == 1) p.human_range = 0.35;
      if (i % 4 == 2) p.step_time = 0.8;
      if (i % 5 == 3) humans[i].trigger = atTime(2.0);
      if (cutoff > 0.0 && i % 7 == 4) p.human_cutoff = 0.0;
    }
    return humans;
  };
  EXPECT_EQ(largestGap(walk(mixed(0.0)), walk(mixed(30.0))), 0.0);
}

TEST(ForceCutoff, FiveAndOneAndAHalfMetresMovePeopleByMillimetres) {
  // The dropped pushes are below 1.2e-3 m/s^2 (pairs, worst case closing at
  // 3.4 m/s) and 8e-6 m/s^2 (walls): over 20 s such a push moves a free body
  // at most 0.5 * 1.2e-3 * 20^2 = 0.24 m, but the social force damps it
  // (relaxation 0.5 s: a constant push a moves the steady state by a * tau =
  // 0.6 mm/s). Box2D's contacts amplify differences; 5 cm is the bound.
  const double gap = largestGap(walk(0.0, 0.0), walk(5.0, 1.5));
  EXPECT_LT(gap, 0.05);
}

// The crowd keeps its neighbour lists for many steps (built a skin wider
// than the cut-off, rebuilt once someone has moved nearly half of it). With
// a 3 m cut-off the crossing groups walk 16 m through each other in 20 s, so
// the lists are rebuilt many times and pairs come within the cut-off
// between builds; at every step each person's push must still be the sum,
// in index order, of discRepulsion over exactly the others within 3 m of
// the step's snapshot, bit for bit. (A rebuild at the full skin's
// displacement instead of half of it lets pairs slip through.)
TEST(ForceCutoff, KeptNeighbourListsMissNoPairAsPeopleWalk) {
  const double cutoff = 3.0;
  const std::vector<HumanConfig> humans = crossingCrowd(cutoff, 0.0);
  SmallWorld w = hall();
  Crowd crowd(humans, w.world, w.field);
  int within_checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::vector<HumanState> before = crowd.states();
    testing::step(w, crowd, testing::robotAt({-50.0, -50.0}));
    for (std::size_t i = 0; i < before.size(); ++i) {
      const SocialForceParams& p = humans[i].social;
      const Disc self{before[i].position, humans[i].radius, before[i].velocity};
      const Vec2 heading(std::cos(before[i].yaw), std::sin(before[i].yaw));
      Vec2 expected = Vec2::Zero();
      for (std::size_t j = 0; j < before.size(); ++j) {
        if (j == i || !((before[j].position - before[i].position).squaredNorm() <= cutoff * cutoff)) continue;
        const Disc other{before[j].position, humans[j].radius, before[j].velocity};
        expected += discRepulsion(self, heading, other, p.human_strength, p.human_range, p);
        ++within_checked;
      }
      ASSERT_EQ(crowd.forces()[i].humans, expected) << "step " << k << " person " << i;
    }
  }
  // The groups meet: many pairs were within the cut-off (each counted at
  // both ends, every step).
  EXPECT_GT(within_checked, 100000);
}

TEST(ForceCutoff, APairBeyondTheCutoffDoesNotPush) {
  // Two people 6 m apart, standing still in an open hall: with no cut-off the
  // push is 2.1 exp((0.6 - 6) / 0.3) = 3.2e-8 m/s^2, not zero; with a 5 m
  // cut-off it is exactly zero.
  for (const double cutoff : {0.0, 5.0}) {
    SmallWorld w(testing::freeGrid(20.0, 20.0, 0.05, Vec2::Zero()));
    HumanConfig a = testing::walker({7.0, 10.0}, {});
    HumanConfig b = testing::walker({13.0, 10.0}, {});
    a.social.human_cutoff = b.social.human_cutoff = cutoff;
    Crowd crowd({a, b}, w.world, w.field);
    testing::step(w, crowd, testing::robotAt({-50.0, -50.0}));
    if (cutoff == 0.0) {
      // b = 6 m (both still), weight 1 (b is ahead of a, who faces +x), and
      // the evasion adds half the push sideways: a factor sqrt(1 + 0.25).
      EXPECT_NEAR(crowd.forces()[0].humans.norm(), 2.1 * std::exp(-5.4 / 0.3) * std::hypot(1.0, 0.5), 1e-15);
      EXPECT_GT(crowd.forces()[0].humans.norm(), 0.0);
    } else {
      EXPECT_EQ(crowd.forces()[0].humans, Vec2::Zero());
    }
  }
}

}  // namespace
}  // namespace lookout::agents
