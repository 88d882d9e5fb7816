// Camera: world metres to image pixels, worked out by hand.

#include <gtest/gtest.h>

#include "lookout/render/camera.hpp"

namespace lookout::render {
namespace {

TEST(CameraTest, FitCentresTheBoxAndKeepsTheMargin) {
  // A 10 x 10 m box in a 100 x 100 px image with 10 px margins: 80 px for
  // 10 m = 8 px/m; the box centre (5, 5) sits at the image centre (50, 50).
  const Camera camera = Camera::fit(WorldBox{{0, 0}, {10, 10}}, 100, 100, 10.0);
  EXPECT_DOUBLE_EQ(camera.pixelsPerMeter(), 8.0);
  // (2.5, 7.5): x = 50 + (2.5 - 5) * 8 = 30; y = 50 - (7.5 - 5) * 8 = 30 (y down).
  const sim::Vec2 p = camera.toPixel({2.5, 7.5});
  EXPECT_DOUBLE_EQ(p.x(), 30.0);
  EXPECT_DOUBLE_EQ(p.y(), 30.0);
  // The box's corners land on the margin.
  EXPECT_DOUBLE_EQ(camera.toPixel({0, 10}).x(), 10.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({0, 10}).y(), 10.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({10, 0}).x(), 90.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({10, 0}).y(), 90.0);
}

TEST(CameraTest, FitUsesTheTighterAxis) {
  // 20 x 5 m into 200 x 200 px, no margin: x allows 10 px/m, y 40 px/m; 10 wins.
  const Camera camera = Camera::fit(WorldBox{{-10, 0}, {10, 5}}, 200, 200, 0.0);
  EXPECT_DOUBLE_EQ(camera.pixelsPerMeter(), 10.0);
  // Centre (0, 2.5) at (100, 100); the bottom edge y = 0 at 100 + 25 = 125.
  EXPECT_DOUBLE_EQ(camera.toPixel({0, 0}).y(), 125.0);
  const WorldBox seen = camera.visible();
  EXPECT_DOUBLE_EQ(seen.min.y(), -7.5);  // 200 px / 10 px/m = 20 m tall, centred on 2.5
  EXPECT_DOUBLE_EQ(seen.max.y(), 12.5);
}

TEST(CameraTest, FollowCentresTheRobotWithTheExtentAcrossTheNarrowSide) {
  // 10 m across 400 px (the narrower side of 600 x 400): 40 px/m.
  const Camera camera = Camera::follow({3.0, -2.0}, 10.0, 600, 400);
  EXPECT_DOUBLE_EQ(camera.pixelsPerMeter(), 40.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({3.0, -2.0}).x(), 300.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({3.0, -2.0}).y(), 200.0);
  // One metre up is 40 px up the image.
  EXPECT_DOUBLE_EQ(camera.toPixel({3.0, -1.0}).y(), 160.0);
}

TEST(CameraTest, ToWorldInvertsToPixel) {
  const Camera camera = Camera::follow({1.0, 2.0}, 7.0, 320, 240);
  const sim::Vec2 w(4.25, -0.5);
  const sim::Vec2 back = camera.toWorld(camera.toPixel(w));
  EXPECT_NEAR(back.x(), w.x(), 1e-12);
  EXPECT_NEAR(back.y(), w.y(), 1e-12);
}

TEST(CameraTest, FitRectPlacesTheBoxInTheRectangle) {
  // A 4 x 2 m box into the rectangle (100, 50)-(500, 250): 100 px/m both ways,
  // so the box fills it exactly; (0, 0) is the bottom-left corner (100, 250).
  const Camera camera = Camera::fitRect(WorldBox{{0, 0}, {4, 2}}, {100, 50}, {500, 250}, 600, 300);
  EXPECT_DOUBLE_EQ(camera.toPixel({0, 0}).x(), 100.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({0, 0}).y(), 250.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({4, 2}).x(), 500.0);
  EXPECT_DOUBLE_EQ(camera.toPixel({4, 2}).y(), 50.0);
}

TEST(CameraTest, RejectsEmptyBoxesAndTooLargeMargins) {
  EXPECT_THROW(Camera::fit(WorldBox{{0, 0}, {0, 5}}, 100, 100, 0.0), std::invalid_argument);
  EXPECT_THROW(Camera::fit(WorldBox{{0, 0}, {5, 5}}, 100, 100, 50.0), std::invalid_argument);
  EXPECT_THROW(Camera::follow({0, 0}, 0.0, 100, 100), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::render
