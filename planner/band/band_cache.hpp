#pragma once
// What several cost terms compute from the same band in one cost evaluation,
// computed once: each pose's heading cosine and sine (the kinematics term),
// each interval's twist (the velocity and acceleration terms), the robot's
// velocity at each pose (the human-aware terms), the band's reach box, and
// each visible human's predicted sample at every pose time and extent over
// the band (the four human-aware terms). Each value is the expression the
// terms evaluated themselves, so a term reading it gives the same cost and
// gradient bit for bit; it only saves the repeats (bench/RESULTS.md: the
// crowd's cycle is 77 evaluations x poses x people, four terms each).
//
// The human parts are filled on first use, per human: a human every term
// skips for the whole band is never sampled.

#include <vector>

#include "lookout/planner/band/human_motion.hpp"
#include "lookout/planner/band/segment_velocity.hpp"
#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"

namespace lookout::planner {

class BandCache {
 public:
  BandCache() = default;
  BandCache(const PlanningScene& scene, const Band& band) { reset(scene, band); }

  // Recomputes everything for this band (the buffers are reused). The scene
  // and band must outlive the cache's use.
  void reset(const PlanningScene& scene, const Band& band);

  double cosYaw(int k) const { return cos_yaw_[k]; }
  double sinYaw(int k) const { return sin_yaw_[k]; }
  // Interval k's twist, segmentVelocity(band, k).
  const SegmentVelocity& segment(int k) const { return segments_[k]; }
  // The robot's velocity at pose k >= 1: the chord of its own interval over
  // its dt, the last pose that of the interval before.
  const Vec2& robotVelocity(int k) const { return robot_velocity_[k]; }
  double robotSpeed(int k) const { return robot_speed_[k]; }  // robotVelocity(k).norm()
  const BandReach& reach() const { return reach_; }

  // Visible human h (scene.humans[h]) at pose k's time: sample(times[k]).
  const HumanMotion::Sample& humanAt(int h, int k) const { return humanSamples(h)[k]; }
  // All of them, indexed by pose.
  const HumanMotion::Sample* humanSamples(int h) const {
    if (!sampled_[h]) sampleHuman(h);
    return &samples_[static_cast<std::size_t>(h) * poses_];
  }
  // Visible human h's extent over the band's time: extent(reach().t_end).
  const HumanMotion::Extent& humanExtent(int h) const {
    if (!has_extent_[h]) {
      extents_[h] = (*humans_)[h].extent(reach_.t_end);
      has_extent_[h] = 1;
    }
    return extents_[h];
  }

 private:
  void sampleHuman(int h) const;

  const Band* band_ = nullptr;
  const std::vector<HumanMotion>* humans_ = nullptr;
  std::size_t poses_ = 0;
  std::vector<double> cos_yaw_, sin_yaw_;
  std::vector<SegmentVelocity> segments_;
  std::vector<Vec2> robot_velocity_;
  std::vector<double> robot_speed_;
  BandReach reach_;
  mutable std::vector<HumanMotion::Sample> samples_;  // human-major, poses_ per human
  mutable std::vector<char> sampled_;
  mutable std::vector<HumanMotion::Extent> extents_;
  mutable std::vector<char> has_extent_;
};

}  // namespace lookout::planner
