// The neighbour lists against the grid's answers, and their mirrors.

#include "lookout/agents/neighbour_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace lookout::agents {
namespace {

// By hand, the grid test's points: 0 (10, 10), 1 (3, 4), 2 (0, 0), 3 (0, 4),
// 4 (3, 0). Within 4 m: 2-4 (3 m), 2-3 (4 m, kept), 1-3 (3 m), 1-4 (4 m);
// 1-2 and 3-4 are 5 m apart, 0 is alone. So the lists are 0: -, 1: 3 4,
// 2: 3 4, 3: 1 2, 4: 1 2, in slots 0-1, 2-3, 4-5, 6-7, and the mirrors pair
// slot 0 (1 lists 3) with 4 (3 lists 1), 1 with 6, 2 with 5, 3 with 7.
TEST(NeighbourPairs, ListsEachPairAtBothEndsInIndexOrder) {
  const std::vector<Vec2> points{{10.0, 10.0}, {3.0, 4.0}, {0.0, 0.0}, {0.0, 4.0}, {3.0, 0.0}};
  NeighbourGrid grid;
  grid.build(points, 1.0);
  NeighbourPairs pairs;
  pairs.build(points, 4.0, grid);
  const std::vector<int> begins{0, 0, 2, 4, 6};
  const std::vector<int> ends{0, 2, 4, 6, 8};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(pairs.begin(i), begins[static_cast<std::size_t>(i)]) << i;
    EXPECT_EQ(pairs.end(i), ends[static_cast<std::size_t>(i)]) << i;
  }
  const std::vector<int> neighbours{3, 4, 3, 4, 1, 2, 1, 2};
  const std::vector<int> mirrors{4, 6, 5, 7, 0, 2, 1, 3};
  ASSERT_EQ(pairs.slots(), 8);
  for (int s = 0; s < 8; ++s) {
    EXPECT_EQ(pairs.neighbour(s), neighbours[static_cast<std::size_t>(s)]) << s;
    EXPECT_EQ(pairs.mirror(s), mirrors[static_cast<std::size_t>(s)]) << s;
  }
}

// A jittered lattice: each list is the grid's sorted answer less the point
// itself, and each mirror points back at the pair's other end.
TEST(NeighbourPairs, AgreeWithTheGridAndMirrorEachOther) {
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
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      grid.within(points[static_cast<std::size_t>(i)], 2.5, expected);
      expected.erase(std::find(expected.begin(), expected.end(), i));
      std::vector<int> listed;
      for (int s = pairs.begin(i); s < pairs.end(i); ++s) {
        listed.push_back(pairs.neighbour(s));
        const int m = pairs.mirror(s);
        ASSERT_EQ(pairs.neighbour(m), i) << "cell " << cell << " slot " << s;
        ASSERT_EQ(pairs.mirror(m), s) << "cell " << cell << " slot " << s;
      }
      ASSERT_EQ(listed, expected) << "cell " << cell << " point " << i;
    }
  }
}

}  // namespace
}  // namespace lookout::agents
