#pragma once
// What several cost terms compute from the same band in one cost evaluation,
// computed once: each pose's heading cosine and sine (the kinematics term),
// each interval's twist (the velocity and acceleration terms), the robot's
// velocity at each pose (the human-aware terms), the band's reach box, and
// each visible human's predicted sample at every pose time and extent over
// the band, the offset from each pose to the human's sample at its time (the
// four human-aware terms), and the robot's motion at each pose as AutoDiff
// scalars (robotMotionAt, for every pair a human-aware term counts). Each
// value is the expression the terms evaluated themselves, so a term reading
// it gives the same cost and gradient bit for bit; it only saves the repeats
// (bench/RESULTS.md: the crowd's cycle is 77 evaluations x poses x people,
// four terms each).
//
// The human parts are filled on first use, per human: a human every term
// skips for the whole band is never sampled.

#include <cstddef>
#include <memory>
#include <vector>

#include "lookout/planner/band/human_motion.hpp"
#include "lookout/planner/band/robot_motion_ad.hpp"
#include "lookout/planner/band/segment_velocity.hpp"
#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"

namespace lookout::planner {

// A buffer that grows without filling: every element is written before it
// is read (the cache fills what it hands out), so a new cache (the optimizer
// makes several a cycle) does not first clear kilobytes. Plain data only.
template <class T>
class ScratchBuffer {
 public:
  void resize(std::size_t n) {
    if (n > capacity_) {
      data_.reset(new T[n]);  // default-initialised: doubles and Eigen values are left as they are
      capacity_ = n;
    }
  }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0;
};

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
  const double* robotSpeeds() const { return robot_speed_.data(); }  // by pose
  // robotVelocity(k)'s components by pose, for loops that run two poses at a time.
  const double* robotVelocityX() const { return robot_vx_.data(); }
  const double* robotVelocityY() const { return robot_vy_.data(); }
  const BandReach& reach() const { return reach_; }

  // Visible human h (scene.humans[h]) at pose k's time: sample(times[k]).
  const HumanMotion::Sample& humanAt(int h, int k) const { return humanSamples(h)[k]; }
  // All of them, indexed by pose.
  const HumanMotion::Sample* humanSamples(int h) const {
    if (!sampled_[h]) sampleHuman(h);
    return &samples_[static_cast<std::size_t>(h) * poses_];
  }
  // From pose k to visible human h's sample at its time, by component and
  // squared, for every k: offset = humanAt(h, k).position - poses[k].position(),
  // its squaredNorm() (the same bits as the negated offset's). Indexed by pose.
  // Also the sample's velocity by component.
  struct Offsets {
    const double* x;
    const double* y;
    const double* squared;
    const double* velocity_x;
    const double* velocity_y;
  };
  Offsets humanOffsets(int h) const {
    if (!sampled_[h]) sampleHuman(h);
    const std::size_t at = static_cast<std::size_t>(h) * poses_;
    return {&offset_x_[at], &offset_y_[at], &offset_squared_[at], &human_vx_[at], &human_vy_[at]};
  }
  // robotMotionAt(band, k) for 0 <= k < size, worked out on first use.
  const RobotMotionAd& robotMotion(int k) const {
    if (!has_motion_[k]) {
      motions_[k] = robotMotionAt(*band_, k);
      has_motion_[k] = 1;
    }
    return motions_[k];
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
  std::vector<double> robot_vx_, robot_vy_;
  BandReach reach_;
  mutable ScratchBuffer<HumanMotion::Sample> samples_;  // human-major, poses_ per human
  mutable std::vector<char> sampled_;
  mutable ScratchBuffer<double> offset_x_, offset_y_, offset_squared_, human_vx_, human_vy_;  // like samples_
  mutable ScratchBuffer<RobotMotionAd> motions_;
  mutable std::vector<char> has_motion_;
  mutable std::vector<HumanMotion::Extent> extents_;
  mutable std::vector<char> has_extent_;
};

}  // namespace lookout::planner
