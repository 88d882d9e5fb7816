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
    cos_yaw_[k] = std::cos(band.poses[k].yaw);
    sin_yaw_[k] = std::sin(band.poses[k].yaw);
  }
  segments_.resize(n > 0 ? poses_ - 1 : 0);
  for (int k = 0; k + 1 < n; ++k) segments_[k] = segmentVelocity(band, k);
  robot_velocity_.assign(poses_, Vec2::Zero());
  if (n >= 2) {
    for (int k = 1; k < n; ++k) {
      const int j = k + 1 < n ? k : k - 1;  // the interval giving the velocity
      robot_velocity_[k] = (band.poses[j + 1].position() - band.poses[j].position()) / band.dts[j];
    }
  }
  reach_ = n > 0 ? bandReach(band) : BandReach{};
  const std::size_t humans = scene.humans.size();
  samples_.resize(humans * poses_);
  sampled_.assign(humans, 0);
  extents_.resize(humans);
  has_extent_.assign(humans, 0);
}

void BandCache::sampleHuman(int h) const {
  const HumanMotion& human = (*humans_)[h];
  HumanMotion::Sample* out = &samples_[static_cast<std::size_t>(h) * poses_];
  for (std::size_t k = 0; k < poses_; ++k) out[k] = human.sample(band_->times[k]);
  sampled_[h] = 1;
}

}  // namespace lookout::planner
