// The pair lists against the grid's answers.

#include "lookout/agents/neighbour_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace lookout::agents {
namespace {

// By hand, the grid test's points: 0 (10, 10), 1 (3, 4), 2 (0, 0), 3 (0, 4),
// 4 (3, 0). Within 4 m: 2-4 (3 m), 2-3 (4 m, kept), 1-3 (3 m), 1-4 (4 m);
// 1-2 and 3-4 are 5 m apart, 0 is alone. Each pair at its lower end, so the
// lists are 0: -, 1: 3 4, 2: 3 4, 3: -, 4: -, in slots 0-1 and 2-3.
TEST(NeighbourPairs, ListsEachPairOnceAtItsLowerEndInIndexOrder) {
  const std::vector<Vec2> points{{10.0, 10.0}, {3.0, 4.0}, {0.0, 0.0}, {0.0, 4.0}, {3.0, 0.0}};
  NeighbourGrid grid;
  grid.build(points, 1.0);
  NeighbourPairs pairs;
  pairs.build(points, 4.0, grid);
  const std::vector<int> begins{0, 0, 2, 4, 4};
  const std::vector<int> ends{0, 2, 4, 4, 4};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(pairs.begin(i), begins[static_cast<std::size_t>(i)]) << i;
    EXPECT_EQ(pairs.end(i), ends[static_cast<std::size_t>(i)]) << i;
  }
  const std::vector<int> neighbours{3, 4, 3, 4};
  ASSERT_EQ(pairs.slots(), 4);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(pairs.neighbour(s), neighbours[static_cast<std::size_t>(s)]) << s;
}

// A jittered lattice: each list is the grid's sorted answer above the point,
// whatever the grid's cell size.
TEST(NeighbourPairs, AgreeWithTheGrid) {
  std::vector<Vec2> points;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 25; ++k) points.emplace_back(0.7 * i + 0.013 * ((k * 7) % 11), 0.6 * k + 0.011 * (i % 5));
  }
  for (const double cell : {0.5, 1.25, 5.0}) {
    NeighbourGrid grid;
    grid.build(points, cell);
    NeighbourPairs pairs;
    pairs.build(points, 2.5, grid);
    std::vector<int> expected;
    int total = 0;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      grid.within(points[static_cast<std::size_t>(i)], 2.5, expected);
      expected.erase(expected.begin(), std::upper_bound(expected.begin(), expected.end(), i));
      std::vector<int> listed;
      for (int s = pairs.begin(i); s < pairs.end(i); ++s) listed.push_back(pairs.neighbour(s));
      ASSERT_EQ(listed, expected) << "cell " << cell << " point " << i;
      total += static_cast<int>(expected.size());
    }
    EXPECT_EQ(pairs.slots(), total);
  }
}

}  // namespace
}  // namespace lookout::agents
