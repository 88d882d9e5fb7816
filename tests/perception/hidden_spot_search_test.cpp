// The nearest_hidden placement (hidden_spot_search.hpp) on a hand-made map:
// a 10 x 10 m walled grid with a wall x in [3, 3.2), y in [4, 6), the robot
// at (1, 5) facing +x.

#include <gtest/gtest.h>

#include "lookout/perception/hidden_spot_search.hpp"
#include "lookout/perception/perception.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using test_worlds::fillRect;
using test_worlds::walledGrid;

sim::OccupancyGrid wallAhead() {
  sim::OccupancyGrid grid = walledGrid(10.0, 10.0);
  fillRect(grid, 3.0, 4.0, 3.2, 6.0);
  return grid;
}

// Behind the upper corner (3, 6): the disc, 0.3 m plus the 0.1 m margin,
// must sit 0.4 m below the shadow's edge y = 5 + (x - 1) / 2, i.e.
// (x - 3) - 2 (y - 6) >= 0.4 sqrt(5) = 0.894, and 0.3 m clear of the back
// face, x >= 3.5. The nearest such point to (3, 6) is (3.5, 5.803), 0.537 m
// away; the ring search (5 cm rings) finds it on ring 11 (0.55 m), within a
// ring step of it. The lower corner gives the mirror image.
TEST(NearestHidden, TakesTheSpotNearestTheCornerThatIsHiddenAndFits) {
  const sim::OccupancyGrid grid = wallAhead();
  const sim::DistanceField field(grid);
  PerceptionConfig config;
  config.invisible.placement = Placement::NearestHidden;
  const Perception perception(config, field);
  const PerceptionResult r = perception.detect({1.0, 5.0, 0.0});
  ASSERT_EQ(r.invisible_humans.size(), 2u);
  for (const InvisibleHuman& h : r.invisible_humans) {
    const bool upper = h.position.y() > 5.0;
    EXPECT_NEAR(h.position.x(), 3.5, 0.06);
    EXPECT_NEAR(std::abs(h.position.y() - 5.0), 0.803, 0.06);
    const Vec2 corner(3.0, upper ? 6.0 : 4.0);
    EXPECT_NEAR((h.position - corner).norm(), 0.55, 0.03);
    EXPECT_GE(field.clearance(h.position), 0.3);
  }
}

// From (1, 5) the wall hides the wedge between -26.57 and +26.57 deg.
TEST(NearestHidden, DiscHiddenInScanUsesTheRaysAcrossTheDisc) {
  const sim::OccupancyGrid grid = wallAhead();
  const sim::DistanceField field(grid);
  const Perception perception(PerceptionConfig{}, field);
  const Scan scan = perception.detect({1.0, 5.0, 0.0}).map_scan;
  EXPECT_TRUE(discHiddenInScan(scan, {5.0, 5.0}, 0.3));    // half-width 4.3 deg, inside the wedge
  EXPECT_FALSE(discHiddenInScan(scan, {5.0, 6.95}, 0.3));  // bearing 26.3 deg, its upper edge past the wedge's
  EXPECT_FALSE(discHiddenInScan(scan, {2.0, 5.0}, 0.3));   // in front of the wall
}

TEST(NearestHidden, PaperPlacementStaysTheDefault) {
  EXPECT_EQ(InvisibleHumanConfig{}.placement, Placement::GapLine);
}

}  // namespace
}  // namespace lookout::perception
