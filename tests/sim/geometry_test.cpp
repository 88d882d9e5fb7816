// Geometry predicates on shapes whose answers are known on paper.

#include "lookout/sim/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lookout::sim {
namespace {

const Polygon kUnitSquare{{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}};
// An L: the unit square minus [0.5, 1] x [0.5, 1].
const Polygon kL{{Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.5), Vec2(0.5, 0.5), Vec2(0.5, 1), Vec2(0, 1)}};

TEST(GeometryTest, WrapAngleIntoHalfOpenRange) {
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(kPi), -kPi, 1e-12);  // pi itself maps to -pi
  EXPECT_NEAR(wrapAngle(-kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(GeometryTest, DistanceToSegment) {
  const Segment s{Vec2(0, 0), Vec2(2, 0)};
  EXPECT_DOUBLE_EQ(distanceToSegment(Vec2(1, 1), s), 1.0);               // above the middle
  EXPECT_DOUBLE_EQ(distanceToSegment(Vec2(3, 4), s), std::sqrt(17.0));   // past b: (1, 4)
  EXPECT_DOUBLE_EQ(distanceToSegment(Vec2(-3, -4), s), 5.0);             // before a
  EXPECT_DOUBLE_EQ(distanceToSegment(Vec2(3, 4), {Vec2(0, 0), Vec2(0, 0)}), 5.0);  // a point
}

TEST(GeometryTest, CrossSign) {
  EXPECT_DOUBLE_EQ(cross(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)), 1.0);   // left
  EXPECT_DOUBLE_EQ(cross(Vec2(0, 0), Vec2(1, 0), Vec2(0, -2)), -2.0);  // right
  EXPECT_DOUBLE_EQ(cross(Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)), 0.0);   // collinear
}

TEST(GeometryTest, PointInPolygon) {
  EXPECT_TRUE(pointInPolygon(Vec2(0.5, 0.5), kUnitSquare));
  EXPECT_FALSE(pointInPolygon(Vec2(1.5, 0.5), kUnitSquare));
  EXPECT_TRUE(pointInPolygon(Vec2(1.0, 0.5), kUnitSquare));  // on an edge
  EXPECT_TRUE(pointInPolygon(Vec2(0.0, 0.0), kUnitSquare));  // on a vertex
  EXPECT_TRUE(pointInPolygon(Vec2(0.25, 0.75), kL));
  EXPECT_FALSE(pointInPolygon(Vec2(0.75, 0.75), kL));  // the notch
  EXPECT_FALSE(pointInPolygon(Vec2(0.5, 0.5), Polygon{}));
}

TEST(GeometryTest, SegmentsIntersect) {
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 2), Vec2(0, 2), Vec2(2, 0)));   // an X
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(0, 1), Vec2(2, 1)));  // parallel
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(2, 0), Vec2(3, 5)));   // end touches end
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(1, 3)));   // end on the middle
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0)));   // collinear overlap
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)));  // collinear apart
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 1), Vec2(2, 0), Vec2(1.6, 0.9)));  // would cross if longer
}

TEST(GeometryTest, SignedArea) {
  EXPECT_DOUBLE_EQ(signedArea(kUnitSquare), 1.0);
  Polygon clockwise = kUnitSquare;
  std::reverse(clockwise.points.begin(), clockwise.points.end());
  EXPECT_DOUBLE_EQ(signedArea(clockwise), -1.0);
  EXPECT_DOUBLE_EQ(signedArea(kL), 0.75);  // 1 - 0.25
}

TEST(GeometryTest, Convexity) {
  EXPECT_TRUE(isConvex(kUnitSquare));
  Polygon clockwise = kUnitSquare;
  std::reverse(clockwise.points.begin(), clockwise.points.end());
  EXPECT_TRUE(isConvex(clockwise));
  EXPECT_FALSE(isConvex(kL));
  // A pentagram: a regular pentagon's vertices taken two at a time turn the
  // same way at every corner but wind twice.
  Polygon star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * kPi * (2 * k % 5) / 5.0;
    star.points.push_back(Vec2(std::cos(a), std::sin(a)));
  }
  EXPECT_FALSE(isConvex(star));
  EXPECT_FALSE(isConvex({{Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}}));  // no area
  // A collinear point on an edge keeps a square convex.
  EXPECT_TRUE(isConvex({{Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}}));
}

}  // namespace
}  // namespace lookout::sim
