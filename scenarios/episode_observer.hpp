#pragma once
// Observers of an episode: the episode calls begin() once, step() at every
// recorded control step, end() once. The log writer, the metrics and the
// renderer (attached by apps/) are observers; the episode knows none of them.

#include <string>
#include <vector>

#include "lookout/scenarios/step_record.hpp"
#include "lookout/sim/occupancy_grid.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::scenarios {

// How the frames are framed, with the one table of its names: "fit" (the
// whole map) and "follow" (the robot).
enum class CameraMode { Fit, Follow };
const char* cameraModeName(CameraMode mode);

struct RenderSettings {
  int width = 800;           // px
  int height = 800;          // px
  double fps = 10.0;         // frames per simulated second
  CameraMode camera = CameraMode::Fit;
  double follow_extent = 10.0; // m shown across the image when following
  int samples = 4;             // multisampling factor (supersampling where MSAA is unavailable)
};

// What does not change during an episode.
struct EpisodeInfo {
  std::string scenario_name;
  std::string planner;               // profile name
  const sim::OccupancyGrid* grid = nullptr;  // the static map, walls rasterized in
  std::vector<sim::Polygon> walls;   // exact scenario walls, for drawing
  double robot_radius = sim::RobotDescription{}.radius;  // m, the robot's footprint
  std::vector<std::string> human_names;  // the scenario's, in the records' order (for figures)
  sim::Pose2 start;
  sim::Pose2 goal;
  double control_period = 0.1;       // s between recorded steps
  RenderSettings render;
};

// Why the episode ended.
enum class EndReason { Goal, TimeLimit, Collision, NoPath };

struct EpisodeEnd {
  EndReason reason = EndReason::TimeLimit;
  double time = 0.0;
};

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void begin(const EpisodeInfo& info) { (void)info; }
  virtual void step(const StepRecord& record) = 0;
  virtual void end(const EpisodeEnd& end) { (void)end; }
};

}  // namespace lookout::scenarios
