// Corners and Algorithm 1.
//
// The hidden side. V1 and V2 are the end points of two neighbouring rays, so
// the robot O, V1 and V2 form a thin triangle. The corner's own ray, from O
// through V1, crosses the line V1V2 at V1: beyond V1 it runs on the side of
// V1V2 away from O, and that side, behind the surface at V1, is the one the
// robot cannot see. Which side that is follows from the ray order: with
// r1, r2 the ranges and theta1, theta2 the ray angles,
//   cross(V2 - V1, O - V1) = r1 r2 sin(theta2 - theta1)   (O at the origin),
// so the robot is on the right of V1 -> V2, and the hidden side on the left,
// exactly when V1's ray comes after V2's (theta1 > theta2). This is robust
// where the cross product itself is tiny. The paper's "H to the right of
// V1V2" is the same rule for its ordering (V1 the lower ray index).

#include "lookout/perception/invisible_humans.hpp"

#include <cmath>

#include "lookout/perception/hidden_spot_search.hpp"
#include "lookout/perception/lidar.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::perception {

const sim::FieldListOf<InvisibleHumanConfig>& invisibleHumanFields() {
  using sim::FieldSource;
  using C = InvisibleHumanConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The invisible-human detector (paper section II, Algorithm 1): corners from gaps in the "
                          "map scan, then from each a disc of a human's size slid along the gap until it is hidden "
                          "from the robot and clear of the map.");
    l.angle("front_half_angle_deg", &C::front_half_angle, sim::aboveUpTo(0.0, 180.0)).unitIs("deg")
        .means("both rays of a corner pair must have |angle| (robot frame) below this")
        .from(FieldSource::Paper, "\"in front of the robot\", the front half (DESIGN.md); reference code 1.3 rad");
    l.number("detection_radius", &C::detection_radius, sim::aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the corner (the nearer end point of a pair) must be this close")
        .from(FieldSource::Paper, "5 m, as the reference code");
    l.number("gap_threshold", &C::gap_threshold, sim::aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("consecutive end points of the map scan farther apart than this form a pair (V1 the nearer, V2 "
               "the farther)")
        .from(FieldSource::Paper, "0.5 m, taken as the Euclidean distance (DESIGN.md)");
    l.boolean("code_gap_test", &C::code_gap_test)
        .means("the reference code's gap test instead: |dx| >= gap or |dy| >= gap (end points in the sensor "
               "frame), and more than 0.15 m apart")
        .from(FieldSource::Paper, "off: the paper's Euclidean distance; on: the reference code's test");
    l.number("alpha", &C::alpha, sim::between(0.001, 10.0)).unitIs("m")
        .means("alpha, the step of P along V1V2")
        .from(FieldSource::Paper, "0.2 m (section IV), as the reference code");
    l.number("human_radius", &C::human_radius, sim::aboveUpTo(0.0, 2.0)).unitIs("m")
        .means("h_rad, the hidden human's radius").from(FieldSource::Paper, "0.3 m, as the reference code");
    l.number("epsilon", &C::epsilon, sim::between(0.0, 2.0)).unitIs("m")
        .means("eps, the offset on the radius: H sits d = h_rad + eps from V1V2, on the hidden side")
        .from(FieldSource::Paper, "h_rad / 2; reference code 0 (d = h_rad)");
    l.number("walk_start", &C::walk_start, sim::between(0.0, 100.0)).unitIs("m")
        .means("where P starts, measured from V1 towards V2")
        .from(FieldSource::Paper, "at V1 (0); reference code h_rad");
    l.choice("placement", &C::placement, placementNames())
        .means("gap_line: Algorithm 1, the disc slid along V1V2; nearest_hidden: the spot nearest V1 where the "
               "disc fits the map and is hidden in the scan, searched on rings around V1")
        .from(FieldSource::Paper, "gap_line (the paper's); nearest_hidden measured with lookout eval (issue 12)");
    l.number("search_radius", &C::search_radius, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("nearest_hidden: how far from V1 to search").from(FieldSource::Lookout, "1.5 m, past a jamb's pocket");
    l.number("search_step", &C::search_step, sim::aboveUpTo(0.0, 5.0)).unitIs("m")
        .means("nearest_hidden: the spacing of the candidate spots").from(FieldSource::Lookout, "5 cm, a map cell");
    l.number("hidden_margin", &C::hidden_margin, sim::between(0.0, 5.0)).unitIs("m")
        .means("nearest_hidden: the disc must stay hidden with this much added to its radius, so that the spot "
               "nearest the view is not seen between two scan rays")
        .from(FieldSource::Lookout, "0.1 m, measured with lookout eval detection (issue 12)");
    return l;
  }();
  return list;
}

const sim::NameTable<Placement>& placementNames() {
  static const sim::NameTable<Placement> table{{Placement::GapLine, "gap_line"},
                                               {Placement::NearestHidden, "nearest_hidden"}};
  return table;
}

InvisibleHumanDetector::InvisibleHumanDetector(const InvisibleHumanConfig& config) : config_(config) {
  sim::checkFields(invisibleHumanFields(), config, "invisible_humans.");
}

bool hiddenInScan(const Scan& scan, const Vec2& p) {
  const int ray = nearestRay(scan, bearingInScan(scan, p));
  if (ray < 0) return true;
  return (p - scan.sensor_pose.position()).norm() >= scan.ranges[ray];
}

std::vector<CornerPair> InvisibleHumanDetector::findCorners(const Scan& map_scan) const {
  std::vector<CornerPair> corners;
  const int n = static_cast<int>(map_scan.ranges.size());
  const std::vector<double>& r = map_scan.ranges;
  // Neighbouring rays are one increment apart, so the distance between their
  // end points is, by the law of cosines, sqrt(r1^2 + r2^2 - 2 r1 r2 cos inc):
  // no trigonometry per ray. The code's per-axis test needs the end points in
  // the sensor frame; their ray directions are rotated on from ray to ray.
  const double cos_inc = std::cos(map_scan.angle_increment);
  const double sin_inc = std::sin(map_scan.angle_increment);
  double c = n > 0 ? std::cos(map_scan.angle(0)) : 1.0;  // direction of ray i, sensor frame
  double s = n > 0 ? std::sin(map_scan.angle(0)) : 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double c_next = c * cos_inc - s * sin_inc;
    const double s_next = s * cos_inc + c * sin_inc;
    const double ci = c;
    const double si = s;
    c = c_next;
    s = s_next;
    // Both rays in the front half.
    if (std::abs(map_scan.angle(i)) >= config_.front_half_angle ||
        std::abs(map_scan.angle(i + 1)) >= config_.front_half_angle) {
      continue;
    }
    // A gap between their end points.
    const double gap = std::sqrt(std::max(0.0, r[i] * r[i] + r[i + 1] * r[i + 1] - 2.0 * r[i] * r[i + 1] * cos_inc));
    bool is_gap = gap > config_.gap_threshold;
    if (config_.code_gap_test) {
      const double gx = r[i + 1] * c_next - r[i] * ci;
      const double gy = r[i + 1] * s_next - r[i] * si;
      is_gap = gap > 0.15 && (std::abs(gx) >= config_.gap_threshold || std::abs(gy) >= config_.gap_threshold);
    }
    if (!is_gap) continue;
    // V1 is the nearer end, and must lie within the detection radius.
    const int near = r[i] <= r[i + 1] ? i : i + 1;
    const int far = near == i ? i + 1 : i;
    if (r[near] > config_.detection_radius) continue;
    corners.push_back(CornerPair{map_scan.endPoint(near), map_scan.endPoint(far), near, far});
  }
  return corners;
}

std::optional<InvisibleHuman> InvisibleHumanDetector::locate(const CornerPair& corner, const Scan& map_scan,
                                                             const sim::DistanceField& field) const {
  const Vec2 v1v2 = corner.v2 - corner.v1;
  const double length = v1v2.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  const Vec2 u = v1v2 / length;
  // The hidden side (see the top of this file).
  const bool hidden_left = corner.ray > corner.far_ray;
  const Vec2 normal = hidden_left ? Vec2(-u.y(), u.x()) : Vec2(u.y(), -u.x());
  const double d = config_.human_radius + config_.epsilon;
  const Vec2 robot = map_scan.sensor_pose.position();

  // Walk P from V1 towards V2: H is P moved d onto the hidden side, accepted
  // once it is hidden and its whole disc is clear of the map.
  for (int k = 0;; ++k) {
    const double along = config_.walk_start + k * config_.alpha;
    if (along > length) return std::nullopt;  // past V2
    const Vec2 p = corner.v1 + along * u;
    if ((p - robot).norm() > map_scan.range_max) return std::nullopt;  // past the scan range
    const Vec2 h = p + d * normal;
    const bool visible = !hiddenInScan(map_scan, h);
    const bool overlaps_map = field.clearance(h) < config_.human_radius;
    if (visible || overlaps_map) continue;
    InvisibleHuman human;
    human.position = h;
    human.yaw = std::atan2(robot.y() - h.y(), robot.x() - h.x());
    human.radius = config_.human_radius;
    return human;
  }
}

void InvisibleHumanDetector::detect(const Scan& map_scan, const sim::DistanceField& field,
                                    PerceptionResult& result) const {
  result.corners = findCorners(map_scan);
  result.invisible_humans.clear();
  for (int i = 0; i < static_cast<int>(result.corners.size()); ++i) {
    auto human = config_.placement == Placement::GapLine
                     ? locate(result.corners[i], map_scan, field)
                     : nearestHiddenSpot(result.corners[i], map_scan, field, config_);
    if (human) {
      human->corner = i;
      result.invisible_humans.push_back(*human);
    }
  }
}

}  // namespace lookout::perception
