// The per-evaluation cache of the band's shared quantities.

#include "lookout/planner/band/band_cache.hpp"

#include <cmath>

namespace lookout::planner {

void BandCache::reset(const PlanningScene& scene, const Band& band) {
  band_ = &band;
  humans_ = &scene.humans;
  const int n = band.size();
  poses_ = static_cast<std::size_t>(n);
  cos_yaw_.resize(poses_);
  sin_yaw_.resize(poses_);
  for (int k = 0; k < n; ++k) {
    const double yaw = band.poses[k].yaw;  // one load, so that both become one sincos
    cos_yaw_[k] = std::cos(yaw);
    sin_yaw_[k] = std::sin(yaw);
  }
  segments_.resize(n > 0 ? poses_ - 1 : 0);
  for (int k = 0; k + 1 < n; ++k) segments_[k] = segmentVelocity(band, k);
  robot_velocity_.assign(poses_, Vec2::Zero());
  robot_speed_.assign(poses_, 0.0);
  robot_vx_.assign(poses_, 0.0);
  robot_vy_.assign(poses_, 0.0);
  if (n >= 2) {
    for (int k = 1; k < n; ++k) {
      const int j = k + 1 < n ? k : k - 1;  // the interval giving the velocity
      robot_velocity_[k] = (band.poses[j + 1].position() - band.poses[j].position()) / band.dts[j];
      robot_speed_[k] = robot_velocity_[k].norm();
      robot_vx_[k] = robot_velocity_[k].x();
      robot_vy_[k] = robot_velocity_[k].y();
    }
  }
  reach_ = n > 0 ? bandReach(band) : BandReach{};
  const std::size_t humans = scene.humans.size();
  samples_.resize(humans * poses_);
  sampled_.assign(humans, 0);
  offset_x_.resize(humans * poses_);
  offset_y_.resize(humans * poses_);
  offset_squared_.resize(humans * poses_);
  human_vx_.resize(humans * poses_);
  human_vy_.resize(humans * poses_);
  motions_.resize(poses_);
  has_motion_.assign(poses_, 0);
  extents_.resize(humans);
  has_extent_.assign(humans, 0);
}

void BandCache::sampleHuman(int h) const {
  const HumanMotion& human = (*humans_)[h];
  HumanMotion::Sample* out = &samples_[static_cast<std::size_t>(h) * poses_];
  human.sampleAll(band_->times.data(), static_cast<int>(poses_), out);
  const std::size_t at = static_cast<std::size_t>(h) * poses_;
  double* const ox = &offset_x_[at];
  double* const oy = &offset_y_[at];
  double* const squared = &offset_squared_[at];
  double* const vx = &human_vx_[at];
  double* const vy = &human_vy_[at];
  const Pose2* const poses = band_->poses.data();
  for (std::size_t k = 0; k < poses_; ++k) {
    // offset.x(), offset.y() and offset.squaredNorm() of the Vec2 offset
    // out[k].position - poses[k].position(), written out
    const double x = out[k].position.x() - poses[k].x;
    const double y = out[k].position.y() - poses[k].y;
    ox[k] = x;
    oy[k] = y;
    squared[k] = x * x + y * y;
    vx[k] = out[k].velocity.x();
    vy[k] = out[k].velocity.y();
  }
  sampled_[h] = 1;
}

}  // namespace lookout::planner
