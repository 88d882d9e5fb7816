// Hand-made scenes (see render_fixture.hpp).

#include "render_fixture.hpp"

#include <cmath>
#include <filesystem>

namespace lookout::render::testing {

std::string freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LOOKOUT_BINARY_DIR) / "render_test_output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

namespace {

void fillBox(sim::OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  const auto a = grid.cellOf({x0 + 1e-9, y0 + 1e-9});
  const auto b = grid.cellOf({x1 - 1e-9, y1 - 1e-9});
  for (int cy = a.y(); cy <= b.y(); ++cy) {
    for (int cx = a.x(); cx <= b.x(); ++cx) {
      if (grid.inBounds(cx, cy)) grid.set(cx, cy, sim::Cell::Occupied);
    }
  }
}

sim::Polygon box(double x0, double y0, double x1, double y1) {
  return sim::Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

}  // namespace

std::vector<sim::Polygon> doorWalls() {
  return {box(0.0, 0.0, 12.0, 0.2), box(0.0, 7.8, 12.0, 8.0), box(0.0, 0.0, 0.2, 8.0), box(11.8, 0.0, 12.0, 8.0),
          box(6.0, 0.0, 6.2, 3.4), box(6.0, 4.6, 6.2, 8.0)};
}

sim::OccupancyGrid doorGrid() {
  sim::OccupancyGrid grid(240, 160, 0.05, sim::Vec2(0.0, 0.0));
  for (const auto& wall : doorWalls()) {
    fillBox(grid, wall.points[0].x(), wall.points[0].y(), wall.points[2].x(), wall.points[2].y());
  }
  return grid;
}

perception::Scan marchScan(const sim::OccupancyGrid& grid, const sim::Pose2& pose) {
  perception::Scan scan;
  scan.sensor_pose = pose;
  scan.angle_min = -0.75 * sim::kPi;
  scan.angle_increment = 1.5 * sim::kPi / 1080;
  scan.range_max = 7.0;
  for (int i = 0; i <= 1080; ++i) {
    const double a = pose.yaw + scan.angle(i);
    const sim::Vec2 u(std::cos(a), std::sin(a));
    double r = 0.0;
    while (r < scan.range_max && !grid.blockedAt(pose.position() + r * u)) r += 0.01;
    scan.ranges.push_back(std::min(r, scan.range_max));
  }
  return scan;
}

scenarios::StepRecord doorRecord(const sim::OccupancyGrid& grid, double t) {
  scenarios::StepRecord r;
  r.index = static_cast<int>(std::lround(t * 10.0));
  r.time = t;
  r.robot = sim::Pose2{3.0 + 0.3 * t, 3.6, 0.1};
  r.twist = sim::Twist{0.3, 0.05};
  r.command = r.twist;
  r.mode = planner::PlannerMode::PassThrough;

  scenarios::HumanRecord seen;
  seen.position = {4.5, 6.0};
  seen.yaw = -1.2;
  seen.active = true;
  seen.visible = true;
  scenarios::HumanRecord hidden;
  hidden.position = {8.0, 5.5};
  hidden.yaw = -2.6;
  hidden.active = true;
  r.humans = {seen, hidden};

  for (int k = 0; k <= 20; ++k) {
    const double s = 0.1 * k;
    r.plan.push_back(planner::TimedPose{sim::Pose2{r.robot.x + 0.3 * s, r.robot.y + 0.04 * s * s, 0.1}, s});
  }
  for (double x = r.robot.x; x <= 10.0; x += 0.25) r.global_path.push_back({x, 4.0 + 0.1 * std::sin(x)});

  auto& p = r.perception;
  p.map_scan = marchScan(grid, r.robot);
  // Corners: consecutive end points more than 0.5 m apart, front half only.
  const auto& scan = p.map_scan;
  auto end = [&](int i) -> sim::Vec2 {
    const double a = scan.sensor_pose.yaw + scan.angle(i);
    return scan.sensor_pose.position() + scan.ranges[i] * sim::Vec2(std::cos(a), std::sin(a));
  };
  for (int i = 0; i + 1 < static_cast<int>(scan.ranges.size()); ++i) {
    if (std::abs(scan.angle(i)) > 0.5 * sim::kPi) continue;
    const sim::Vec2 a = end(i), b = end(i + 1);
    if ((a - b).norm() <= 0.5) continue;
    perception::CornerPair pair;
    const bool first_nearer = scan.ranges[i] < scan.ranges[i + 1];
    pair.v1 = first_nearer ? a : b;
    pair.v2 = first_nearer ? b : a;
    pair.ray = first_nearer ? i : i + 1;
    p.corners.push_back(pair);
  }
  for (int k = 0; k < static_cast<int>(p.corners.size()); ++k) {
    const auto& c = p.corners[k];
    perception::InvisibleHuman h;
    const double side = c.v1.y() < 4.0 ? -1.0 : 1.0;
    h.position = c.v1 + sim::Vec2(0.45, side * 0.45);
    h.yaw = std::atan2(r.robot.y - h.position.y(), r.robot.x - h.position.x());
    h.corner = k;
    p.invisible_humans.push_back(h);
  }
  if (p.invisible_humans.size() >= 2) {
    p.passage.kind = perception::PassageKind::Door;
    p.passage.apex = r.robot.position();
    p.passage.base_a = p.invisible_humans[0].position;
    p.passage.base_b = p.invisible_humans[1].position;
    p.passage.width = (p.passage.base_a - p.passage.base_b).norm();
    p.passage.humans = {0, 1};
  }
  return r;
}

scenarios::EpisodeInfo doorInfo(const sim::OccupancyGrid& grid, int width, int height) {
  scenarios::EpisodeInfo info;
  info.scenario_name = "door";
  info.planner = "cohan-invisible";
  info.grid = &grid;
  info.walls = doorWalls();
  info.robot_radius = 0.34;
  info.start = sim::Pose2{2.0, 3.6, 0.0};
  info.goal = sim::Pose2{10.0, 4.0, 0.0};
  info.render.width = width;
  info.render.height = height;
  return info;
}

}  // namespace lookout::render::testing
