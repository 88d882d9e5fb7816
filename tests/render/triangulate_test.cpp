// Ear clipping on polygons whose triangles can be checked on paper.

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/render/triangulate.hpp"

namespace lookout::render {
namespace {

double area(const std::vector<sim::Vec2>& t) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    sum += 0.5 * ((t[i + 1] - t[i]).x() * (t[i + 2] - t[i]).y() - (t[i + 1] - t[i]).y() * (t[i + 2] - t[i]).x());
  }
  return sum;
}

TEST(TriangulateTest, SquareGivesTwoTrianglesOfItsArea) {
  const sim::Polygon square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  const auto t = triangulate(square);
  ASSERT_EQ(t.size(), 6u);     // n - 2 = 2 triangles
  EXPECT_DOUBLE_EQ(area(t), 4.0);  // 2 x 2, every triangle counter-clockwise (positive)
}

TEST(TriangulateTest, ClockwiseInputComesOutCounterClockwise) {
  const sim::Polygon square{{{0, 2}, {2, 2}, {2, 0}, {0, 0}}};
  EXPECT_DOUBLE_EQ(area(triangulate(square)), 4.0);
}

TEST(TriangulateTest, LShapeKeepsItsNotch) {
  // An L: the 2 x 2 square minus its top-right 1 x 1 quarter; area 3.
  // Six corners -> four triangles, none covering the notch centre (1.5, 1.5).
  const sim::Polygon l{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  const auto t = triangulate(l);
  ASSERT_EQ(t.size(), 12u);
  EXPECT_DOUBLE_EQ(area(t), 3.0);
  const sim::Vec2 notch(1.5, 1.5);
  for (std::size_t i = 0; i < t.size(); i += 3) {
    const auto side = [&](const sim::Vec2& a, const sim::Vec2& b) {
      return (b - a).x() * (notch - a).y() - (b - a).y() * (notch - a).x();
    };
    const bool inside = side(t[i], t[i + 1]) > 0 && side(t[i + 1], t[i + 2]) > 0 && side(t[i + 2], t[i]) > 0;
    EXPECT_FALSE(inside) << "triangle " << i / 3 << " covers the notch";
  }
}

TEST(TriangulateTest, DegenerateInputGivesNoTriangles) {
  EXPECT_TRUE(triangulate(sim::Polygon{{{0, 0}, {1, 1}}}).empty());
  EXPECT_DOUBLE_EQ(area(triangulate(sim::Polygon{{{0, 0}, {1, 0}, {2, 0}}})), 0.0);  // collinear
}

}  // namespace
}  // namespace lookout::render
