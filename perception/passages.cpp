// The three passage tests of section III-B on one perception result.

#include "lookout/perception/passages.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lookout/perception/lidar.hpp"
#include "lookout/perception/passage_corners.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::perception {

const sim::FieldListOf<PassageConfig>& passageFields() {
  using sim::FieldSource;
  using C = PassageConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The passage detector (paper section III-B): two invisible humans that make an isosceles "
                          "triangle with the robot at the apex mean a door, or a pillar when the map scan's centre "
                          "ray stops short of the base; one invisible human with a wall at about the same distance "
                          "on the mirrored side means a wall passage.");
    l.number("side_tolerance", &C::side_tolerance, sim::between(0.0, 20.0)).unitIs("m")
        .means("the triangle's equal sides (robot to each of the two nearest invisible humans) may differ by less "
               "than this")
        .from(FieldSource::ReferenceCode, "0.1 m; paper: \"approximately equal\", no value");
    l.number("min_base", &C::min_base, sim::between(0.0, 20.0)).unitIs("m")
        .means("the triangle's base (between the two humans) at least this")
        .from(FieldSource::Paper, "1.6 m: a 0.3 m human and a 0.5 m robot side by side; reference code: no lower "
                                  "limit (0)");
    l.number("max_base", &C::max_base, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("the triangle's base at most this").from(FieldSource::Paper, "3 m; reference code: below 3 m");
    l.number("min_side", &C::min_side, sim::between(0.0, 20.0)).unitIs("m")
        .means("the equal sides at least this").from(FieldSource::Paper, "0.8 m; reference code: no lower limit (0)");
    l.number("max_side", &C::max_side, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("the equal sides at most this")
        .from(FieldSource::Paper, "2 m; reference code: the nearer human within 2 m");
    l.boolean("code_door_test", &C::code_door_test)
        .means("door or pillar by the reference code's test: a door when the map scan's centre ray is longer than "
               "door_centre_range; off: the paper's, a pillar when the centre ray is shorter than the triangle's "
               "perpendicular bisector (apex to base midpoint)")
        .from(FieldSource::Paper, "off: the paper's test; on: the reference code's");
    l.number("door_centre_range", &C::door_centre_range, sim::between(0.0, 20.0)).unitIs("m")
        .means("with code_door_test: a door when the centre ray is longer than this")
        .from(FieldSource::ReferenceCode, "1.33 m");
    l.number("wall_range_tolerance", &C::wall_range_tolerance, sim::between(0.0, 20.0)).unitIs("m")
        .means("wall passage: the mirrored ray's range and the invisible human's distance differ by less than this")
        .from(FieldSource::Paper, "1 m, as the reference code");
    l.number("wall_max_distance", &C::wall_max_distance, sim::upToInfinity(0.0)).unitIs("m")
        .means("wall passage: only an invisible human this close counts; .inf: no limit (set it, to max_side say, "
               "to keep wall passages near the robot)")
        .from(FieldSource::Paper, "no limit");
    l.choice("rule", &C::rule, passageRuleNames())
        .means("paper: section III-B's tests on the invisible humans (the isosceles triangle, the centre ray, the "
               "mirrored ray); corners: Lookout's, on the map scan's corners and the map (a door's two jambs in "
               "line, a small obstacle's two sides, a wall end with a wall across)")
        .from(FieldSource::Paper, "paper; corners measured with lookout eval passages (issue 12)");
    l.number("max_distance", &C::max_distance, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("corners rule: only corners (wall ends) this close count")
        .from(FieldSource::ReferenceCode, "3 m, the reference code's wall-passage range");
    l.angle("max_bearing_deg", &C::max_bearing, sim::aboveUpTo(0.0, 135.0)).unitIs("deg")
        .means("corners rule: only corners within this angle of the heading count (\"ahead\")")
        .from(FieldSource::Lookout, "60 deg, the eval's \"ahead\"");
    l.number("door_min", &C::door_min, sim::between(0.0, 20.0)).unitIs("m")
        .means("corners rule: a door's jambs at least this far apart")
        .from(FieldSource::Lookout, "0.7 m, issue 12's door (a 0.3 m human passes)");
    l.number("door_max", &C::door_max, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("corners rule: a door's jambs at most this far apart")
        .from(FieldSource::Lookout, "2 m, issue 12's door");
    l.number("jamb_in_line", &C::jamb_in_line, sim::between(0.0, 5.0)).unitIs("m")
        .means("corners rule: a door's wall must lie within this of the point 0.25 m on from each jamb, along the "
               "line through both (a door in a wall) or back towards the robot square to it (a corridor's end)")
        .from(FieldSource::Lookout, "0.15 m, a wall's thickness in the mazes");
    l.number("max_pillar", &C::max_pillar, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("corners rule: a pillar's blocked cells fit in a box this wide and stay off the map's edge")
        .from(FieldSource::Lookout, "2 m, the triangle's longest side (paper)");
    l.number("wall_min_gap", &C::wall_min_gap, sim::between(0.0, 20.0)).unitIs("m")
        .means("corners rule: a wall passage's wall across from the wall end at least this far")
        .from(FieldSource::Lookout, "0.7 m, as door_min");
    l.number("wall_max_gap", &C::wall_max_gap, sim::aboveUpTo(0.0, 20.0)).unitIs("m")
        .means("corners rule: and at most this far").from(FieldSource::Paper, "3 m, the triangle's longest base");
    l.relation("door_min", "must not exceed door_max", [](const C& c) { return c.door_min <= c.door_max; });
    l.relation("wall_min_gap", "must not exceed wall_max_gap",
               [](const C& c) { return c.wall_min_gap <= c.wall_max_gap; });
    l.relation("min_base", "must not exceed max_base", [](const C& c) { return c.min_base <= c.max_base; });
    l.relation("min_side", "must not exceed max_side", [](const C& c) { return c.min_side <= c.max_side; });
    return l;
  }();
  return list;
}

const sim::NameTable<PassageRule>& passageRuleNames() {
  static const sim::NameTable<PassageRule> table{{PassageRule::Paper, "paper"}, {PassageRule::Corners, "corners"}};
  return table;
}

PassageDetector::PassageDetector(const PassageConfig& config) : config_(config) {
  sim::checkFields(passageFields(), config, "passages.");
}

Passage PassageDetector::detect(const PerceptionResult& result, const sim::DistanceField& field) const {
  if (config_.rule == PassageRule::Corners) {
    return result.map_scan.empty() ? Passage{} : cornerPassage(result, field, config_);
  }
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
