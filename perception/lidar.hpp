#pragma once
// The simulated 2D lidar. Two kinds of sweep from the same ray layout: the
// full scan sees walls and humans (with range noise and dropout from the
// episode's generator), the map scan sees the static map only (the paper's
// "custom laser", which keeps invisible-human detection the same on every
// robot). Walls come from the exact grid caster, humans are exact ray-circle
// hits. Ray directions are computed once, at construction. The two sensors
// built on it, sensors/full_scan.hpp and sensors/map_scan.hpp, are the
// registry's `lidar` and `map_scan`.

#include <vector>

#include "lookout/perception/grid_ray_caster.hpp"
#include "lookout/perception/perception_result.hpp"
#include "lookout/perception/sensors/sensor.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::perception {

// Each field's rule, unit, source and meaning are in lidarFields().
struct LidarConfig {
  int rays = 721;                          // 0.375 deg apart over 270 deg, ray 360 straight ahead
  double fov = 270.0 * sim::kPi / 180.0;   // rad, full angle
  double range_max = 10.0;                 // m
  Pose2 mount;                             // m, m, rad, in the robot frame
  double range_noise_stddev = 0.01;        // m
  double dropout_probability = 0.0;        // per ray
};

// The keys of `robot.sensors.lidar` and `robot.sensors.map_scan`.
const sim::FieldListOf<LidarConfig>& lidarFields();

// The paper's custom laser (reference code: 1081 rays over 270 degrees, an
// angle increment of 0.25 degrees, 7 m), noise-free, on the robot's base.
LidarConfig mapScanConfig();

class Lidar {
 public:
  // Throws sim::ConfigError (field "lidar.<key>") for a config its field
  // list refuses.
  explicit Lidar(const LidarConfig& config);

  const LidarConfig& config() const { return config_; }
  int rays() const { return config_.rays; }
  double angleMin() const { return angle_min_; }
  double angleIncrement() const { return angle_increment_; }

  // World pose of the sensor on a robot at `robot`.
  Pose2 sensorPose(const Pose2& robot) const;

  // The static map only, without noise or dropout. hit_human stays empty.
  Scan mapScan(const GridRayCaster& map, const Pose2& robot) const;

  // Walls and humans. hit_human[i] is the index in `humans` of the human ray i
  // hit (-1 for a wall, nothing, or a dropped ray). Draws from rng per ray, in
  // ray order: the dropout (when its probability is above 0), then the noise
  // (when its deviation is above 0 and the ray hit something). Noisy ranges
  // are clamped to [0, range_max]. A human whose disc holds the sensor is not
  // seen.
  Scan fullScan(const GridRayCaster& map, const Pose2& robot, const std::vector<HumanCircle>& humans,
                sim::Rng& rng) const;

 private:
  Scan emptyScan(const Pose2& robot) const;
  void castWalls(const GridRayCaster& map, Scan& scan) const;

  LidarConfig config_;
  double angle_min_ = 0.0;
  double angle_increment_ = 0.0;
  bool full_circle_ = false;
  std::vector<double> cos_;  // per ray, in the sensor frame
  std::vector<double> sin_;
};

// Index of the scan ray nearest `angle` (sensor frame, radians), or -1 when
// the angle is outside the scan by more than half an increment.
int nearestRay(const Scan& scan, double angle);

// Bearing of world point p in the scan's sensor frame, in [-pi, pi).
double bearingInScan(const Scan& scan, const Vec2& p);

}  // namespace lookout::perception
