#pragma once
// Doorways and narrow passages from the invisible humans (paper section
// III-B). Two invisible humans that make an isosceles triangle with the robot
// at the apex mean a door, or a pillar when the map scan's centre ray stops
// short of the triangle's base; one invisible human with a wall at about the
// same distance on the mirrored side means a wall passage. That is the
// `paper` rule; the `corners` rule (passage_corners.hpp) reads the scan's
// corners and the map instead. Stateless: the planner's mode logic holds the
// mode over time.

#include <limits>

#include "lookout/perception/perception_result.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::perception {

// paper: section III-B's tests on the invisible humans (the fields up to
// wall_max_distance); corners: Lookout's, on the map scan's corners and the
// map (the fields from max_distance on).
enum class PassageRule { Paper, Corners };
const sim::NameTable<PassageRule>& passageRuleNames();

// The isosceles triangle: robot at the apex, the two nearest invisible
// humans at the base ends. Each field's rule, unit, source and meaning are
// in passageFields().
struct PassageConfig {
  PassageRule rule = PassageRule::Paper;

  double side_tolerance = 0.1;      // m
  double min_base = 1.6;            // m
  double max_base = 3.0;            // m
  double min_side = 0.8;            // m
  double max_side = 2.0;            // m
  bool code_door_test = false;      // off: the paper's door-or-pillar test
  double door_centre_range = 1.33;  // m

  // Wall passage.
  double wall_range_tolerance = 1.0;                                   // m
  double wall_max_distance = std::numeric_limits<double>::infinity();  // m, infinity: no limit

  // The corners rule.
  double max_distance = 3.0;                     // m
  double max_bearing = 60.0 * sim::kPi / 180.0;  // rad either side of the heading
  double door_min = 0.7;                         // m
  double door_max = 2.0;                         // m
  double jamb_in_line = 0.15;                    // m
  double max_pillar = 2.0;                       // m
  double wall_min_gap = 0.7;                     // m
  double wall_max_gap = 3.0;                     // m
};

// The keys of `perception.passages`.
const sim::FieldListOf<PassageConfig>& passageFields();

class PassageDetector {
 public:
  // Throws sim::ConfigError (field "passages.<key>") for a config its field
  // list refuses.
  explicit PassageDetector(const PassageConfig& config = {});

  // From result.invisible_humans, result.corners and result.map_scan (taken
  // from the robot's base, so scan angles are robot-frame angles). paper: a
  // door or pillar first; failing that, a wall passage at the nearest
  // invisible human (the map is not read). corners: see passage_corners.hpp.
  Passage detect(const PerceptionResult& result, const sim::DistanceField& field) const;

  const PassageConfig& config() const { return config_; }

 private:
  bool triangle(const PerceptionResult& result, Passage& passage) const;
  bool wall(const PerceptionResult& result, Passage& passage) const;

  PassageConfig config_;
};

}  // namespace lookout::perception
