// Building, shifting and resizing the band.

#include "lookout/planner/band/band.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/polyline.hpp"

namespace lookout::planner {

namespace {

double headingBetween(const Vec2& a, const Vec2& b, double fallback) {
  const Vec2 d = b - a;
  return d.squaredNorm() > 1e-12 ? std::atan2(d.y(), d.x()) : fallback;
}

// The speed a trapezoidal profile allows s metres into a way of `length`.
double profileSpeed(double s, double length, const BandMotion& m) {
  double v = std::min(m.max_forward, std::sqrt(std::max(m.start_speed, 0.0) * std::max(m.start_speed, 0.0) +
                                               2.0 * m.max_accel * s));
  if (m.end_at_rest) v = std::min(v, std::sqrt(2.0 * m.max_accel * std::max(length - s, 0.0)));
  return v;
}

Pose2 midpoint(const Pose2& a, const Pose2& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), a.yaw + 0.5 * sim::wrapAngle(b.yaw - a.yaw)};
}

}  // namespace

double Band::duration() const {
  double total = 0.0;
  for (double dt : dts) total += dt;
  return total;
}

void Band::refreshTimes() {
  times.assign(poses.size(), 0.0);
  for (std::size_t k = 1; k < poses.size(); ++k) times[k] = times[k - 1] + dts[k - 1];
}

TimedTrajectory Band::trajectory() const {
  TimedTrajectory out;
  out.reserve(poses.size());
  double t = 0.0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Pose2 pose = poses[k];
    pose.yaw = sim::wrapAngle(pose.yaw);
    out.push_back({pose, t});
    if (k < dts.size()) t += dts[k];
  }
  return out;
}

bool Band::finite() const {
  for (const Pose2& p : poses) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return false;
  }
  return std::all_of(dts.begin(), dts.end(), [](double dt) { return std::isfinite(dt) && dt > 0.0; });
}

Band initialBand(const Pose2& start, const std::vector<Vec2>& path, const Vec2& goal,
                 const BandConfig& config, const BandMotion& motion) {
  // Positions: the start, then points every `step` metres along the path, then the goal.
  const double step = std::max(motion.max_forward * config.dt_ref, 0.05);
  std::vector<Vec2> points{start.position()};
  if (path.size() >= 2) {
    const double length = polylineLength(path);
    const double begin = projectOntoPath(path, start.position()).arc_length;
    for (double s = begin + step; s < length - 0.5 * step; s += step) {
      points.push_back(pointAtArcLength(path, s));
    }
  }
  if ((goal - points.back()).norm() < 0.5 * step && points.size() > 1) points.pop_back();
  points.push_back(goal);
  while (static_cast<int>(points.size()) < std::max(config.min_poses, 2)) {
    // Too short a way for min_poses: split the longest gap.
    std::size_t widest = 0;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      if ((points[i + 1] - points[i]).norm() > (points[widest + 1] - points[widest]).norm()) widest = i;
    }
    points.insert(points.begin() + static_cast<long>(widest) + 1,
                  0.5 * (points[widest] + points[widest + 1]));
  }

  // Headings along the way; the first is the robot's.
  Band band;
  band.poses.push_back(start);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double previous = band.poses.back().yaw;
    const double yaw = i + 1 < points.size() ? headingBetween(points[i], points[i + 1], previous)
                                             : headingBetween(points[i - 1], points[i], previous);
    // Unwrapped next to its neighbour, so that differences stay small.
    band.poses.push_back({points[i].x(), points[i].y(), previous + sim::wrapAngle(yaw - previous)});
  }
  // Timing: the mean of the profile's speeds at both ends of each step, and the turn limit.
  std::vector<double> along{0.0};
  for (std::size_t k = 1; k < band.poses.size(); ++k) {
    along.push_back(along.back() + (band.poses[k].position() - band.poses[k - 1].position()).norm());
  }
  for (std::size_t k = 0; k + 1 < band.poses.size(); ++k) {
    const double mean_speed = 0.5 * (profileSpeed(along[k], along.back(), motion) +
                                     profileSpeed(along[k + 1], along.back(), motion));
    const double distance = along[k + 1] - along[k];
    const double turn = std::abs(sim::wrapAngle(band.poses[k + 1].yaw - band.poses[k].yaw));
    const double by_distance = distance > 0.0 ? distance / std::max(mean_speed, 0.05) : 0.0;
    band.dts.push_back(std::max({by_distance, turn / motion.max_turn, config.dt_min}));
  }
  band.refreshTimes();
  return band;
}

bool warmStartBand(Band& band, const Pose2& start, const Vec2& goal, const BandConfig& config) {
  if (band.size() < 2 || !band.finite()) return false;
  if ((band.poses.back().position() - goal).norm() > config.reinit_distance) return false;

  // The nearest of the first few poses becomes the start; those before it are passed.
  const int look = std::min(band.size() - 1, 10);
  int nearest = 0;
  double best = (band.poses[0].position() - start.position()).squaredNorm();
  for (int k = 1; k < look; ++k) {
    const double d = (band.poses[k].position() - start.position()).squaredNorm();
    if (d < best) {
      best = d;
      nearest = k;
    }
  }
  band.poses.erase(band.poses.begin(), band.poses.begin() + nearest);
  band.dts.erase(band.dts.begin(), band.dts.begin() + nearest);
  if (band.size() < 2) return false;

  // The first interval shrinks with the part of its segment already driven.
  const double old_length = (band.poses[1].position() - band.poses[0].position()).norm();
  const double new_length = (band.poses[1].position() - start.position()).norm();
  if (old_length > 1e-6) {
    band.dts[0] = std::max(band.dts[0] * std::min(new_length / old_length, 1.0), config.dt_min);
  }
  const double yaw = band.poses[0].yaw;
  band.poses[0] = start;
  band.poses[0].yaw = yaw + sim::wrapAngle(start.yaw - yaw);
  band.poses.back().x = goal.x();
  band.poses.back().y = goal.y();
  band.refreshTimes();
  return true;
}

void resizeBand(Band& band, const BandConfig& config) {
  const double high = config.dt_ref + config.dt_hysteresis;
  const double low = config.dt_ref - config.dt_hysteresis;
  for (int pass = 0; pass < 20; ++pass) {
    bool changed = false;
    for (int k = 0; k < static_cast<int>(band.dts.size()); ++k) {
      const double dt = band.dts[k];
      if (dt > high && band.size() < config.max_poses) {
        // Too long: a pose half way, the interval halved.
        band.poses.insert(band.poses.begin() + k + 1, midpoint(band.poses[k], band.poses[k + 1]));
        band.dts[k] = 0.5 * dt;
        band.dts.insert(band.dts.begin() + k + 1, 0.5 * dt);
        changed = true;
        ++k;
      } else if (dt < low && band.size() > config.min_poses) {
        // Too short: merged with a neighbour, never removing the first or last pose.
        if (k + 1 < band.size() - 1) {
          band.dts[k] += band.dts[k + 1];
          band.poses.erase(band.poses.begin() + k + 1);
          band.dts.erase(band.dts.begin() + k + 1);
        } else if (k > 0) {
          band.dts[k - 1] += band.dts[k];
          band.poses.erase(band.poses.begin() + k);
          band.dts.erase(band.dts.begin() + k);
        } else {
          continue;
        }
        changed = true;
      }
    }
    if (!changed) break;
  }
  band.refreshTimes();
}

}  // namespace lookout::planner
