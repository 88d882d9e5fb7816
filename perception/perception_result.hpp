#pragma once
// What the robot perceives in one control step: the sensors' scans, the visible
// humans it tracks, the invisible humans it infers (the paper's Algorithm 1,
// with what each came from) and the passage it detects. Plain data: the
// planner consumes it, the episode logs it, the renderer draws it.

#include <map>
#include <string>
#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::perception {

using sim::Pose2;
using sim::Vec2;

// One lidar sweep. Ray i points at angle_min + i * angle_increment in the
// sensor frame; ranges[i] == range_max means nothing was hit. World-frame
// sensor pose kept so that end points can be drawn.
struct Scan {
  Pose2 sensor_pose;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;
  std::vector<int> hit_human;  // per ray: index of the human hit, -1 for a wall or nothing (full scan only)

  bool empty() const { return ranges.empty(); }
  double angle(int i) const { return angle_min + i * angle_increment; }
  Vec2 endPoint(int i) const;
};

// A human the tracker reports, from observations only.
struct TrackedHuman {
  int id = -1;                  // the simulator's human index (identity is given, not estimated)
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero(); // estimated from successive observations
  double radius = 0.3;
  double time_since_seen = 0.0; // s; 0 while visible
  double uncertainty = 0.0;     // m, how far from its prediction an unseen person may be
  bool visible = false;         // seen this step
  std::vector<Pose2> prediction;  // constant-velocity poses over the horizon
  double prediction_dt = 0.1;     // s between prediction poses
};

// A pair of consecutive map-scan rays whose end points are far apart: V1 is
// the nearer end (the corner), V2 the farther.
struct CornerPair {
  Vec2 v1 = Vec2::Zero();
  Vec2 v2 = Vec2::Zero();
  int ray = -1;      // index of the corner's ray in the map scan
  int far_ray = -1;  // index of V2's ray (ray - 1 or ray + 1): gives the hidden side
};

struct InvisibleHuman {
  Vec2 position = Vec2::Zero();
  double yaw = 0.0;      // facing the robot
  double radius = 0.3;
  int corner = -1;       // index into PerceptionResult::corners it came from
};

enum class PassageKind { None, Door, Pillar, Wall };
const char* passageName(PassageKind kind);

struct Passage {
  PassageKind kind = PassageKind::None;
  Vec2 apex = Vec2::Zero();    // the robot
  Vec2 base_a = Vec2::Zero();  // invisible human (door, pillar) or corner side (wall)
  Vec2 base_b = Vec2::Zero();  // second invisible human, or the wall point
  double width = 0.0;          // m, |base_a - base_b|
  std::vector<int> humans;     // indices into invisible_humans
};

struct PerceptionResult {
  Scan full_scan;  // walls and humans (the `lidar` sensor); the tracker reads it
  Scan map_scan;   // static map only (the paper's custom laser); the detectors read it
  // The readings of the sensors no detector reads, by sensor name: a new
  // sensor's scan lands here without a field of its own. Empty with the
  // registry's two scans.
  std::map<std::string, Scan> extra_scans;
  std::vector<TrackedHuman> humans;  // tracked: visible now or recently
  std::vector<CornerPair> corners;
  std::vector<InvisibleHuman> invisible_humans;
  Passage passage;

  int visibleCount() const;
};

}  // namespace lookout::perception
