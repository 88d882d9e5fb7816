#pragma once
// Doorways and narrow passages from the invisible humans (paper section
// III-B). Two invisible humans that make an isosceles triangle with the robot
// at the apex mean a door, or a pillar when the map scan's centre ray stops
// short of the triangle's base; one invisible human with a wall at about the
// same distance on the mirrored side means a wall passage. Stateless: the
// planner's mode logic holds the mode over time.

#include <limits>

#include "perception/perception_result.hpp"

namespace lookout::perception {

struct PassageConfig {
  // The isosceles triangle: robot at the apex, the two nearest invisible
  // humans at the base ends.
  // m; the equal sides may differ by less than this. Paper: "approximately
  // equal", no value; code: 0.1 m.
  double side_tolerance = 0.1;
  // m; the base. Paper: 1.6 m (a 0.3 m human and a 0.5 m robot side by side)
  // to 3 m; code: below 3 m only (set min_base = 0).
  double min_base = 1.6;
  double max_base = 3.0;
  // m; the equal sides. Paper: 0.8 m to 2 m; code: the nearer human within
  // 2 m only (set min_side = 0).
  double min_side = 0.8;
  double max_side = 2.0;
  // Door or pillar. Paper: a pillar when the map scan's centre ray is shorter
  // than the perpendicular bisector of the base (apex to base midpoint).
  // Code option: a door when the centre ray is longer than door_centre_range.
  bool code_door_test = false;
  double door_centre_range = 1.33;  // m, code value

  // Wall passage. Paper (and code): the mirrored ray's range and the
  // invisible human's distance differ by less than 1 m.
  double wall_range_tolerance = 1.0;
  // m; only an invisible human this close counts. Paper: no limit (infinity);
  // set it (to max_side, say) to keep wall passages near the robot.
  double wall_max_distance = std::numeric_limits<double>::infinity();
};

class PassageDetector {
 public:
  // Throws sim::InputError (key "passage.<field>") for a config it cannot use.
  explicit PassageDetector(const PassageConfig& config = {});

  // From result.invisible_humans, result.corners and result.map_scan (taken
  // from the robot's base, so scan angles are robot-frame angles): a door or
  // pillar first; failing that, a wall passage at the nearest invisible human.
  Passage detect(const PerceptionResult& result) const;

  const PassageConfig& config() const { return config_; }

 private:
  bool triangle(const PerceptionResult& result, Passage& passage) const;
  bool wall(const PerceptionResult& result, Passage& passage) const;

  PassageConfig config_;
};

}  // namespace lookout::perception
