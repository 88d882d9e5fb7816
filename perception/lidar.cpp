// Ray layout, the two sweeps, and ray-circle hits. Humans are tested only on
// the rays inside their angular extent (the bearing plus or minus
// asin(radius / distance)), so ten humans cost a few hundred ray tests.

#include "lookout/perception/lidar.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/sim/field_checks.hpp"

namespace lookout::perception {

const sim::FieldListOf<LidarConfig>& lidarFields() {
  using sim::FieldSource;
  using C = LidarConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("A simulated 2D lidar: the full scan (walls and humans, with noise and dropout) or the map "
                          "scan (the static map only, noise-free: the paper's custom laser). Walls come from the "
                          "exact grid caster, humans are exact ray-circle hits.");
    l.integer("rays", &C::rays, sim::between(1, 100000))
        .means("rays spread evenly over the field of view, both ends included (a full circle: n equal steps; "
               "1: a single ray straight ahead)")
        .from(FieldSource::Lookout, "the full scan's 721 over 270 deg; the map scan's 1081 (0.25 deg apart) is "
                                    "the reference code's");
    l.angle("fov_deg", &C::fov, sim::aboveUpTo(0.0, 360.0)).unitIs("deg")
        .means("full angle, centred on the sensor's heading")
        .from(FieldSource::ReferenceCode, "the custom laser's 270 deg; the full scan the same");
    l.number("range_max", &C::range_max, sim::aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("a ray that hits nothing reads this")
        .from(FieldSource::Lookout, "the full scan's 10 m; the map scan's 7 m is the reference code's");
    l.pose("mount", &C::mount, true).unitIs("m, m, rad")
        .means("the sensor's pose in the robot frame")
        .from(FieldSource::Lookout, "on the base");
    l.number("range_noise_stddev", &C::range_noise_stddev, sim::between(0.0, 10.0)).unitIs("m")
        .means("Gaussian noise on every hit of the full scan (the map scan has none); noisy ranges are clamped "
               "to [0, range_max]")
        .from(FieldSource::Lookout, "the full scan's 0.01; the map scan's 0");
    l.number("dropout_probability", &C::dropout_probability, sim::between(0.0, 1.0))
        .means("the chance that a ray of the full scan returns nothing (reads range_max)");
    return l;
  }();
  return list;
}

LidarConfig mapScanConfig() {
  LidarConfig config;
  config.rays = 1081;
  config.fov = 270.0 * sim::kPi / 180.0;
  config.range_max = 7.0;
  config.mount = Pose2{};
  config.range_noise_stddev = 0.0;
  config.dropout_probability = 0.0;
  return config;
}

Lidar::Lidar(const LidarConfig& config) : config_(config) {
  sim::checkFields(lidarFields(), config, "lidar.");

  // A full circle has no second end: n rays split it into n equal steps.
  full_circle_ = config.fov >= 2.0 * sim::kPi - 1e-9;
  angle_min_ = -0.5 * config.fov;
  angle_increment_ = config.rays == 1 ? 0.0 : config.fov / (full_circle_ ? config.rays : config.rays - 1);
  if (config.rays == 1) angle_min_ = 0.0;
  cos_.resize(config.rays);
  sin_.resize(config.rays);
  for (int i = 0; i < config.rays; ++i) {
    const double a = angle_min_ + i * angle_increment_;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
}

Pose2 Lidar::sensorPose(const Pose2& robot) const {
  const double c = std::cos(robot.yaw);
  const double s = std::sin(robot.yaw);
  const Pose2& m = config_.mount;
  return Pose2{robot.x + c * m.x - s * m.y, robot.y + s * m.x + c * m.y, sim::wrapAngle(robot.yaw + m.yaw)};
}

Scan Lidar::emptyScan(const Pose2& robot) const {
  Scan scan;
  scan.sensor_pose = sensorPose(robot);
  scan.angle_min = angle_min_;
  scan.angle_increment = angle_increment_;
  scan.range_max = config_.range_max;
  scan.ranges.assign(config_.rays, config_.range_max);
  return scan;
}

void Lidar::castWalls(const GridRayCaster& map, Scan& scan) const {
  const Vec2 origin = scan.sensor_pose.position();
  const double c = std::cos(scan.sensor_pose.yaw);
  const double s = std::sin(scan.sensor_pose.yaw);
  const double range_max = config_.range_max;
  for (int i = 0; i < config_.rays; ++i) {
    const Vec2 direction(c * cos_[i] - s * sin_[i], s * cos_[i] + c * sin_[i]);
    scan.ranges[i] = map.cast(origin, direction, range_max);
  }
}

Scan Lidar::mapScan(const GridRayCaster& map, const Pose2& robot) const {
  Scan scan = emptyScan(robot);
  castWalls(map, scan);
  return scan;
}

Scan Lidar::fullScan(const GridRayCaster& map, const Pose2& robot, const std::vector<HumanCircle>& humans,
                     sim::Rng& rng) const {
  Scan scan = emptyScan(robot);
  castWalls(map, scan);
  scan.hit_human.assign(config_.rays, -1);

  // Humans: exact ray-circle hits on the rays that can reach each disc.
  const Vec2 origin = scan.sensor_pose.position();
  const double c = std::cos(scan.sensor_pose.yaw);
  const double s = std::sin(scan.sensor_pose.yaw);
  const int n = config_.rays;
  for (int h = 0; h < static_cast<int>(humans.size()); ++h) {
    const HumanCircle& human = humans[h];
    const Vec2 rel = human.position - origin;
    const double r2 = human.radius * human.radius;
    const double dist2 = rel.squaredNorm();
    if (!(human.radius > 0.0) || !std::isfinite(dist2) || dist2 <= r2) continue;
    const double dist = std::sqrt(dist2);
    if (dist - human.radius >= config_.range_max) continue;
    const double bearing = sim::wrapAngle(std::atan2(rel.y(), rel.x()) - scan.sensor_pose.yaw);
    const double half = std::asin(human.radius / dist);
    int lo = 0;
    int hi = n - 1;
    if (angle_increment_ > 0.0) {
      lo = static_cast<int>(std::ceil((bearing - half - angle_min_) / angle_increment_)) - 1;
      hi = static_cast<int>(std::floor((bearing + half - angle_min_) / angle_increment_)) + 1;
      if (full_circle_) {
        hi = std::min(hi, lo + n - 1);
      } else {
        lo = std::max(lo, 0);
        hi = std::min(hi, n - 1);
      }
    }
    for (int k = lo; k <= hi; ++k) {
      const int i = full_circle_ ? ((k % n) + n) % n : k;
      const Vec2 direction(c * cos_[i] - s * sin_[i], s * cos_[i] + c * sin_[i]);
      const double b = direction.dot(rel);
      const double disc = b * b - (dist2 - r2);
      if (disc < 0.0 || b <= 0.0) continue;
      const double t = b - std::sqrt(disc);
      if (t >= 0.0 && t < scan.ranges[i]) {
        scan.ranges[i] = t;
        scan.hit_human[i] = h;
      }
    }
  }

  // Sensor imperfections, drawn in ray order.
  const bool dropout = config_.dropout_probability > 0.0;
  const bool noise = config_.range_noise_stddev > 0.0;
  if (dropout || noise) {
    for (int i = 0; i < n; ++i) {
      if (dropout && rng.uniform() < config_.dropout_probability) {
        scan.ranges[i] = config_.range_max;
        scan.hit_human[i] = -1;
        continue;
      }
      if (noise && scan.ranges[i] < config_.range_max) {
        const double noisy = scan.ranges[i] + rng.normal(0.0, config_.range_noise_stddev);
        scan.ranges[i] = std::clamp(noisy, 0.0, config_.range_max);
      }
    }
  }
  return scan;
}

int nearestRay(const Scan& scan, double angle) {
  const int n = static_cast<int>(scan.ranges.size());
  if (n == 0 || !std::isfinite(angle)) return -1;
  if (scan.angle_increment <= 0.0) return std::abs(sim::wrapAngle(angle - scan.angle_min)) < 1e-12 ? 0 : -1;
  const double span = scan.angle_increment * n;
  const bool full_circle = span >= 2.0 * sim::kPi - 1e-9;
  double offset = sim::wrapAngle(angle - scan.angle_min);  // in [-pi, pi)
  if (offset < -0.5 * scan.angle_increment) offset += 2.0 * sim::kPi;
  const long k = std::lround(offset / scan.angle_increment);
  if (full_circle) return static_cast<int>(((k % n) + n) % n);
  return k >= 0 && k < n ? static_cast<int>(k) : -1;
}

double bearingInScan(const Scan& scan, const Vec2& p) {
  const Vec2 rel = p - scan.sensor_pose.position();
  return sim::wrapAngle(std::atan2(rel.y(), rel.x()) - scan.sensor_pose.yaw);
}

}  // namespace lookout::perception
