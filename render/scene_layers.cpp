// One function per layer of the scene (see scene_layers.hpp).

#include "lookout/render/scene_layers.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/render/colormap.hpp"

namespace lookout::render {

namespace {

Vec2 heading(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

// Ray end point in the world (Scan::endPoint's formula, kept here so that
// drawing needs no perception code).
Vec2 rayEnd(const perception::Scan& scan, int i) {
  const double a = scan.sensor_pose.yaw + scan.angle(i);
  return scan.sensor_pose.position() + scan.ranges[i] * heading(a);
}

}  // namespace

void drawWalls(const LayerContext& c, const std::vector<std::vector<Vec2>>& wall_triangles,
               const std::vector<sim::Polygon>& walls) {
  for (const auto& triangles : wall_triangles) {
    std::vector<Vec2> corners;
    corners.reserve(triangles.size());
    for (const Vec2& p : triangles) corners.push_back(c.px(p));
    c.painter.triangles(corners, c.style.wall);
  }
  for (const sim::Polygon& wall : walls) drawPolylineWorld(c, wall.points, 1.0, c.style.wall);
  // Close each outline.
  for (const sim::Polygon& wall : walls) {
    if (wall.points.size() > 2) c.painter.line(c.px(wall.points.back()), c.px(wall.points.front()), 1.0, c.style.wall);
  }
}

void drawPolylineWorld(const LayerContext& c, const std::vector<Vec2>& points, double width_px, const Color& color) {
  std::vector<Vec2> pixels;
  pixels.reserve(points.size());
  for (const Vec2& p : points) pixels.push_back(c.px(p));
  c.painter.polyline(pixels, width_px, color);
}

void drawScanContour(const LayerContext& c, const perception::Scan& scan) {
  const int n = static_cast<int>(scan.ranges.size());
  if (n < 2) return;
  const SceneStyle& s = c.style;
  const double full = scan.range_max * (1.0 - 1e-9);
  LineBatch batch;
  Vec2 a = rayEnd(scan, 0);
  for (int i = 0; i + 1 < n; ++i) {
    const Vec2 b = rayEnd(scan, i + 1);
    const Color* color = nullptr;
    if ((b - a).norm() > s.scan_gap_threshold) {
      color = &s.scan_gap;  // interpolated line across a gap
    } else if (scan.ranges[i] >= full || scan.ranges[i + 1] >= full) {
      color = &s.scan_max_range;  // nothing hit within range
    } else {
      const double relative = sim::wrapAngle(scan.angle(i));
      color = std::abs(relative) < 0.5 * sim::kPi ? &s.scan_front : &s.scan_back;
    }
    batch.add(c.px(a), c.px(b), *color);
    a = b;
  }
  c.painter.lines(batch, s.scan_line_px);
}

void drawCorners(const LayerContext& c, const std::vector<perception::CornerPair>& corners) {
  const double r = c.style.corner_radius_px;
  for (const auto& corner : corners) {
    c.painter.disc(c.px(corner.v1), r + 1.0, c.style.corner_rim);
    c.painter.disc(c.px(corner.v1), r, c.style.corner);
  }
}

void drawPassage(const LayerContext& c, const perception::Passage& passage) {
  if (passage.kind == perception::PassageKind::None) return;
  const Vec2 apex = c.px(passage.apex), a = c.px(passage.base_a), b = c.px(passage.base_b);
  c.painter.line(apex, a, 1.5, c.style.passage);
  c.painter.line(apex, b, 1.5, c.style.passage);
  c.painter.line(a, b, 4.0, c.style.passage);
}

void drawPlan(const LayerContext& c, const planner::TimedTrajectory& plan) {
  if (plan.empty()) return;
  std::vector<Vec2> points;
  points.reserve(plan.size());
  for (const auto& pose : plan) points.push_back(pose.pose.position());
  drawPolylineWorld(c, points, 1.0, Color{0.3f, 0.3f, 0.3f, 0.6f});
  const double span = plan.back().t - plan.front().t;
  for (const auto& pose : plan) {
    const double s = span > 0.0 ? (pose.t - plan.front().t) / span : 0.0;
    c.painter.disc(c.px(pose.pose.position()), c.style.plan_pose_radius_px, timeColor(s));
  }
}

void drawHumans(const LayerContext& c, const std::vector<scenarios::HumanRecord>& humans) {
  for (const auto& h : humans) {
    Color fill = h.visible ? c.style.human_visible : c.style.human_hidden;
    if (!h.active) fill = mix(fill, Color{1, 1, 1, 1}, 0.45);  // not yet walking its route
    const Vec2 center = c.px(h.position);
    const double r = c.len(h.radius);
    c.painter.disc(center, r, fill);
    c.painter.circle(center, r, 1.2, c.style.human_rim);
    const Vec2 dir(std::cos(h.yaw), -std::sin(h.yaw));  // image y points down
    c.painter.line(center + 0.4 * r * dir, center + r * dir, 2.0, c.style.human_rim);
  }
}

void drawInvisibleHumans(const LayerContext& c, const std::vector<perception::InvisibleHuman>& humans) {
  for (const auto& h : humans) {
    const Vec2 center = c.px(h.position);
    c.painter.circle(center, c.len(h.radius), 2.0, c.style.invisible_human);
    const Vec2 tip = h.position + c.style.invisible_arrow_length * heading(h.yaw);
    c.painter.arrow(center, c.px(tip), 2.0, std::max(6.0, c.len(0.2)), c.style.invisible_arrow);
  }
}

void drawGoal(const LayerContext& c, const sim::Pose2& goal) {
  const Vec2 g = c.px(goal.position());
  const double r = std::max(5.0, c.len(0.25));
  c.painter.circle(g, r, 2.0, c.style.goal);
  c.painter.line(g - Vec2(r, r) * 0.6, g + Vec2(r, r) * 0.6, 2.0, c.style.goal);
  c.painter.line(g - Vec2(r, -r) * 0.6, g + Vec2(r, -r) * 0.6, 2.0, c.style.goal);
}

void drawRobot(const LayerContext& c, const sim::Pose2& pose, double radius) {
  const Vec2 center = c.px(pose.position());
  const double r = c.len(radius);
  c.painter.disc(center, r, c.style.robot);
  c.painter.circle(center, r, 1.5, c.style.robot_rim);
  // The heading starts off-centre so that the centre keeps the footprint colour.
  const Vec2 dir(std::cos(pose.yaw), -std::sin(pose.yaw));
  c.painter.arrow(center + 0.35 * r * dir, center + 0.95 * r * dir, std::max(1.5, 0.12 * r),
                  std::max(4.0, 0.35 * r), c.style.robot_heading);
}

void drawCollision(const LayerContext& c, const Vec2& robot, double radius, const Vec2& contact, bool with_person) {
  const double r = c.len(radius);
  c.painter.circle(c.px(robot), r + 4.0, 3.0, c.style.collision);
  if (with_person) c.painter.disc(c.px(contact), std::max(5.0, 0.35 * r), c.style.collision);
}

}  // namespace lookout::render
