// Polyline helpers on a 3-4-5 path: (0, 0) -> (3, 0) -> (3, 4), 7 m long.

#include "lookout/planner/polyline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::planner {
namespace {

const std::vector<Vec2> kPath{{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}};

TEST(PolylineTest, LengthIsTheSumOfTheSegments) {
  EXPECT_DOUBLE_EQ(polylineLength(kPath), 7.0);
  EXPECT_DOUBLE_EQ(polylineLength({}), 0.0);
  EXPECT_DOUBLE_EQ(polylineLength({{1.0, 1.0}}), 0.0);
}

TEST(PolylineTest, ProjectionFindsTheNearestPointAndItsArcLength) {
  // (1, 1) drops onto (1, 0) of the first leg: arc length 1, distance 1.
  const PathProjection first = projectOntoPath(kPath, {1.0, 1.0});
  EXPECT_NEAR((first.point - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(first.arc_length, 1.0);
  EXPECT_DOUBLE_EQ(first.distance, 1.0);
  EXPECT_EQ(first.segment, 0);
  // (4, 2) drops onto (3, 2) of the second leg: arc length 3 + 2 = 5.
  const PathProjection second = projectOntoPath(kPath, {4.0, 2.0});
  EXPECT_NEAR((second.point - Vec2(3.0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(second.arc_length, 5.0);
  EXPECT_EQ(second.segment, 1);
  // Beyond the end: the end itself, 1 m away.
  const PathProjection past = projectOntoPath(kPath, {3.0, 5.0});
  EXPECT_DOUBLE_EQ(past.arc_length, 7.0);
  EXPECT_DOUBLE_EQ(past.distance, 1.0);
}

TEST(PolylineTest, PointAtArcLengthIsClampedToTheEnds) {
  EXPECT_NEAR((pointAtArcLength(kPath, 5.0) - Vec2(3.0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pointAtArcLength(kPath, 1.5) - Vec2(1.5, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pointAtArcLength(kPath, 99.0) - Vec2(3.0, 4.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pointAtArcLength(kPath, -1.0) - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(PolylineTest, DirectionIsTakenOverAWindowEitherSide) {
  // Along the first leg, +x. At the corner (3, 0), arc length 3: the points
  // 0.05 m either side are (2.95, 0) and (3, 0.05), so (0.05, 0.05) / |.|,
  // 45 degrees. Halfway up the second leg, +y; a 1 m window at arc length
  // 3.5 spans (2.5, 0) to (3, 1.5): (0.5, 1.5) / sqrt(2.5).
  EXPECT_NEAR((directionAtArcLength(kPath, 1.0) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((directionAtArcLength(kPath, 3.0) - Vec2(std::sqrt(0.5), std::sqrt(0.5))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((directionAtArcLength(kPath, 5.0) - Vec2(0.0, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((directionAtArcLength(kPath, 3.5, 1.0) - Vec2(0.5, 1.5) / std::sqrt(2.5)).norm(), 0.0, 1e-12);
  // Past the end both window points are the end: no direction. Nor on a point.
  EXPECT_TRUE(directionAtArcLength(kPath, 20.0).isZero());
  EXPECT_TRUE(directionAtArcLength({Vec2(1.0, 2.0)}, 0.0).isZero());
}

TEST(PolylineTest, ResamplingKeepsTheCornersAndEvenSpacing) {
  // Leg 1: 3 m at <= 0.4 m -> 8 pieces of 0.375; leg 2: 4 m -> 10 pieces of 0.4.
  // 1 + 8 + 10 = 19 points, the corner (3, 0) among them at index 8.
  const std::vector<Vec2> points = resamplePolyline(kPath, 0.4);
  ASSERT_EQ(points.size(), 19u);
  EXPECT_NEAR((points[8] - Vec2(3.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((points[1] - Vec2(0.375, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(polylineLength(points), 7.0, 1e-12);
  // Duplicate points vanish.
  EXPECT_EQ(resamplePolyline({{0.0, 0.0}, {0.0, 0.0}, {0.2, 0.0}}, 0.1).size(), 3u);
}

}  // namespace
}  // namespace lookout::planner
