#pragma once
// The paper's invisible humans (section II, Algorithm 1): where on the map a
// human the robot cannot see could step out from. Corners come from gaps in
// the map scan; from each corner, a disc of a human's size is slid along the
// gap until it is both hidden from the robot and clear of the map.
//
// Every parameter is in InvisibleHumanConfig with the paper's value as the
// default; where the reference code differs, its value is an option. Each
// field's rule, unit, source and meaning are in invisibleHumanFields().

#include <optional>
#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::perception {

// Where a corner's human goes. gap_line: the paper's Algorithm 1, a disc
// slid along V1V2. nearest_hidden (Lookout, issue 12): the spot nearest to
// V1 where the disc fits the map and is hidden in the scan, searched on
// rings around V1; it finds the pocket just inside a door jamb that the gap
// line misses. See hidden_spot_search.hpp.
enum class Placement { GapLine, NearestHidden };
const sim::NameTable<Placement>& placementNames();

struct InvisibleHumanConfig {
  // Corner detection (section II-A).
  double front_half_angle = 0.5 * sim::kPi;  // rad
  double detection_radius = 5.0;             // m
  double gap_threshold = 0.5;                // m
  bool code_gap_test = false;                // off: the paper's Euclidean gap

  // Locating a human (section II-B, Algorithm 1). The overlap test is the
  // exact one (distance-field clearance of H at least h_rad, the whole disc);
  // the paper samples k = 10 points on each side.
  double alpha = 0.2;         // m
  double human_radius = 0.3;  // m
  double epsilon = 0.15;      // m
  double walk_start = 0.0;    // m

  Placement placement = Placement::GapLine;  // the paper's
  double search_radius = 1.5;                // m around V1 (nearest_hidden)
  double search_step = 0.05;                 // m between candidate spots (nearest_hidden)
  double hidden_margin = 0.1;                // m added to the radius for the hidden test (nearest_hidden)
};

// The keys of `perception.invisible_humans`.
const sim::FieldListOf<InvisibleHumanConfig>& invisibleHumanFields();

class InvisibleHumanDetector {
 public:
  // Throws sim::ConfigError (field "invisible_humans.<key>") for a config its
  // field list refuses.
  explicit InvisibleHumanDetector(const InvisibleHumanConfig& config = {});

  // The corner pairs of a map scan (angles in the robot frame: the map scan is
  // taken from the robot's base): V1 the nearer end point, V2 the farther.
  std::vector<CornerPair> findCorners(const Scan& map_scan) const;

  // Algorithm 1 for one corner: nothing when the walk passes V2 or leaves the
  // scan range. The human faces (and would walk towards) the scan's origin.
  std::optional<InvisibleHuman> locate(const CornerPair& corner, const Scan& map_scan,
                                       const sim::DistanceField& field) const;

  // Both steps: fills result.corners and result.invisible_humans, each human
  // with the index of the corner it came from.
  void detect(const Scan& map_scan, const sim::DistanceField& field, PerceptionResult& result) const;

  const InvisibleHumanConfig& config() const { return config_; }

 private:
  InvisibleHumanConfig config_;
};

// True when world point p is not visible in the scan: its distance is at least
// the range of the ray nearest its bearing (the paper's |r| >= rho(beta)), or
// no ray of the scan points that way.
bool hiddenInScan(const Scan& scan, const Vec2& p);

}  // namespace lookout::perception
