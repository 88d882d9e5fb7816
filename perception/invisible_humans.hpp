#pragma once
// The paper's invisible humans (section II, Algorithm 1): where on the map a
// human the robot cannot see could step out from. Corners come from gaps in
// the map scan; from each corner, a disc of a human's size is slid along the
// gap until it is both hidden from the robot and clear of the map.
//
// Every parameter is in InvisibleHumanConfig with the paper's value as the
// default; where the reference code differs, its value is an option.

#include <optional>
#include <vector>

#include "perception/perception_result.hpp"
#include "sim/distance_field.hpp"

namespace lookout::perception {

struct InvisibleHumanConfig {
  // Corner detection (section II-A).
  // rad; both rays of a pair must have |angle| below this. DESIGN.md: the
  // front half (90 deg); paper: "in front of the robot"; code: 1.3 rad.
  double front_half_angle = 0.5 * sim::kPi;
  // m; the corner (the nearer end) must be this close. Paper and code: 5 m.
  double detection_radius = 5.0;
  // m; consecutive end points farther apart than this form a pair. Paper:
  // 0.5 m, taken as the Euclidean distance (DESIGN.md).
  double gap_threshold = 0.5;
  // Code option: its test instead, |dx| >= gap or |dy| >= gap (end points in
  // the sensor frame), and more than 0.15 m apart.
  bool code_gap_test = false;

  // Locating a human (section II-B, Algorithm 1).
  // m; the step of P along V1V2. Paper (section IV): alpha = 0.2; code: 0.2.
  double alpha = 0.2;
  // m; h_rad, the human's radius. Paper and code: 0.3.
  double human_radius = 0.3;
  // m; the offset on the radius, so that H sits d = h_rad + eps from V1V2.
  // Paper: h_rad / 2; code: 0 (d = h_rad).
  double epsilon = 0.15;
  // m; where P starts, measured from V1 towards V2. Paper: at V1 (0); code:
  // h_rad.
  double walk_start = 0.0;
  // The overlap test is the exact one (distance-field clearance of H at least
  // h_rad, the whole disc); the paper samples k = 10 points on each side.
};

class InvisibleHumanDetector {
 public:
  // Throws sim::InputError (key "invisible_humans.<field>") for a config it
  // cannot use.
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
