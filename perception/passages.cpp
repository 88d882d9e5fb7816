// The three passage tests of section III-B on one perception result.

#include "perception/passages.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "perception/lidar.hpp"
#include "sim/input_error.hpp"

namespace lookout::perception {

namespace {

void require(bool ok, const char* key, const char* rule) {
  if (!ok) throw sim::InputError("", 0, std::string("passage.") + key, rule);
}

bool nonNegative(double v) { return !std::isnan(v) && v >= 0.0; }

}  // namespace

PassageDetector::PassageDetector(const PassageConfig& config) : config_(config) {
  require(nonNegative(config.side_tolerance), "side_tolerance", "must be a number >= 0");
  require(nonNegative(config.min_base) && config.max_base >= config.min_base, "min_base",
          "must be >= 0 and at most max_base");
  require(nonNegative(config.min_side) && config.max_side >= config.min_side, "min_side",
          "must be >= 0 and at most max_side");
  require(nonNegative(config.door_centre_range), "door_centre_range", "must be a number >= 0");
  require(nonNegative(config.wall_range_tolerance), "wall_range_tolerance", "must be a number >= 0");
  require(nonNegative(config.wall_max_distance), "wall_max_distance", "must be a number >= 0");
}

Passage PassageDetector::detect(const PerceptionResult& result) const {
  Passage passage;
  if (result.map_scan.empty() || result.invisible_humans.empty()) return passage;
  if (triangle(result, passage) || wall(result, passage)) return passage;
  return Passage{};
}

bool PassageDetector::triangle(const PerceptionResult& result, Passage& passage) const {
  const auto& humans = result.invisible_humans;
  if (humans.size() < 2) return false;
  const Vec2 apex = result.map_scan.sensor_pose.position();

  // The two nearest invisible humans are the base ends.
  std::vector<int> order(humans.size());
  std::iota(order.begin(), order.end(), 0);
  auto distance = [&](int i) { return (humans[i].position - apex).norm(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return distance(a) < distance(b); });
  const int ia = order[0];
  const int ib = order[1];
  const Vec2& a = humans[ia].position;
  const Vec2& b = humans[ib].position;
  const double side_a = distance(ia);
  const double side_b = distance(ib);
  const double base = (a - b).norm();

  // Isosceles, with the paper's limits on the sides and the base.
  if (std::abs(side_a - side_b) >= config_.side_tolerance) return false;
  if (base < config_.min_base || base > config_.max_base) return false;
  if (side_a < config_.min_side || side_a > config_.max_side) return false;
  if (side_b < config_.min_side || side_b > config_.max_side) return false;

  // Door or pillar, by the centre ray of the map scan.
  const int centre = nearestRay(result.map_scan, 0.0);
  if (centre < 0) return false;
  const double centre_range = result.map_scan.ranges[centre];
  const double bisector = (0.5 * (a + b) - apex).norm();
  const bool door = config_.code_door_test ? centre_range > config_.door_centre_range : centre_range >= bisector;

  passage.kind = door ? PassageKind::Door : PassageKind::Pillar;
  passage.apex = apex;
  passage.base_a = a;
  passage.base_b = b;
  passage.width = base;
  passage.humans = {ia, ib};
  return true;
}

bool PassageDetector::wall(const PerceptionResult& result, Passage& passage) const {
  const auto& humans = result.invisible_humans;
  const Scan& scan = result.map_scan;
  const Vec2 apex = scan.sensor_pose.position();

  // The nearest invisible human, and the corner it came from.
  int nearest = 0;
  for (int i = 1; i < static_cast<int>(humans.size()); ++i) {
    if ((humans[i].position - apex).norm() < (humans[nearest].position - apex).norm()) nearest = i;
  }
  const InvisibleHuman& human = humans[nearest];
  const double human_distance = (human.position - apex).norm();
  if (human_distance > config_.wall_max_distance) return false;
  if (human.corner < 0 || human.corner >= static_cast<int>(result.corners.size())) return false;
  const CornerPair& corner = result.corners[human.corner];

  // The ray mirrored about the robot's heading must hit a wall at about the
  // human's distance.
  const int mirrored = nearestRay(scan, -scan.angle(corner.ray));
  if (mirrored < 0 || scan.ranges[mirrored] >= scan.range_max) return false;
  if (std::abs(scan.ranges[mirrored] - human_distance) >= config_.wall_range_tolerance) return false;

  passage.kind = PassageKind::Wall;
  passage.apex = apex;
  passage.base_a = human.position;
  passage.base_b = scan.endPoint(mirrored);
  passage.width = (passage.base_a - passage.base_b).norm();
  passage.humans = {nearest};
  return true;
}

}  // namespace lookout::perception
