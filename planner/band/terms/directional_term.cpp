// CoHAN's directional cost, by AutoDiff (only where it is active).

#include "lookout/planner/band/terms/directional_term.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/robot_motion_ad.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<DirectionalTermConfig>& directionalTermFields() {
  static const sim::FieldListOf<DirectionalTermConfig> list = [] {
    FieldListOf<DirectionalTermConfig> l(
        "CoHAN: (max((v_r - v_h) . d_rh / |d_rh|, 0) + |v_r| + 1) / |d_rh|, penalised above the threshold.");
    l.number("threshold", &DirectionalTermConfig::threshold, between(0.0, 1000.0)).unitIs("1/s")
        .means("penalised above this").from(FieldSource::ReferenceCode);
    weightField(l, "of the directional penalty");
    l.number("min_distance", &DirectionalTermConfig::min_distance, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("|d_rh| clamped from below");
    return l;
  }();
  return list;
}

namespace {

// The cost's value in plain doubles, to skip the AutoDiff pass where it is zero.
double directionalValue(const Vec2& d, const Vec2& v_robot, const Vec2& v_human, double min_distance) {
  const double distance = std::max(d.norm(), min_distance);
  const double closing = std::max((v_robot - v_human).dot(d) / distance, 0.0);
  return (closing + v_robot.norm() + 1.0) / distance;
}

}  // namespace

double DirectionalTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                                BandGradient& grad) const {
  if (band.size() < 2) return 0.0;
  // The closing speed is at most |v_r| + |v_h|, so the cost is zero beyond
  // (2 |v_r| + |v_h| + 1) / threshold: humans that stay beyond it are skipped.
  const BandReach& reach = cache.reach();
  // At most a few dozen people: a fixed buffer, no allocation per evaluation.
  // Each near human's samples and largest speed.
  struct Near {
    const HumanMotion::Sample* samples;
    double max_speed;
  };
  constexpr int kStack = 64;
  Near near_stack[kStack];
  std::vector<Near> near_heap;
  int near_count = 0;
  for (int h = 0; h < static_cast<int>(scene.humans.size()); ++h) {
    const HumanMotion::Extent& e = cache.humanExtent(h);
    const double beyond = (2.0 * reach.max_speed + e.max_speed + 1.0) / config_.threshold;
    if (skip_out_of_reach_ && staysBeyond(reach, e, beyond)) continue;
    const Near entry{cache.humanSamples(h), e.max_speed};
    if (near_count < kStack) {
      near_stack[near_count] = entry;
    } else {
      if (near_heap.empty()) near_heap.assign(near_stack, near_stack + kStack);
      near_heap.push_back(entry);
    }
    ++near_count;
  }
  const Near* near = near_count <= kStack ? near_stack : near_heap.data();
  const double threshold_squared = config_.threshold * config_.threshold * (1.0 - 1e-9);
  const double min_squared = config_.min_distance * config_.min_distance;
  double cost = 0.0;
  for (int k = 1; k < band.size(); ++k) {
    const Vec2& v_robot = cache.robotVelocity(k);
    const Vec2 p = band.poses[k].position();
    for (int i = 0; i < near_count; ++i) {
      const HumanMotion::Sample& s = near[i].samples[k];
      const Vec2& vh = s.velocity;
      if (skip_out_of_reach_) {
        // The same bound per pose, without a square root or a division: the
        // cost's value is at most (2 |v_r| + |v_h| + 1) / |d|, so below the
        // threshold (with a relative slack far above the rounding) the exact
        // test below skips the pair too.
        const double bound = 2.0 * cache.robotSpeed(k) + near[i].max_speed + 1.0;
        const double distance_squared = std::max((s.position - p).squaredNorm(), min_squared);
        if (bound * bound < threshold_squared * distance_squared) continue;
      }
      if (directionalValue(s.position - p, v_robot, vh, config_.min_distance) <= config_.threshold) {
        continue;
      }
      const RobotMotionAd m = robotMotionAt(band, k);
      const AdVec2 d = humanPositionAd(s, m.t) - m.position;  // robot to human
      Ad distance = sqrt(d.dot(d));
      if (distance.value() < config_.min_distance) distance = Ad(config_.min_distance);
      const AdVec2 relative(m.velocity.x() - vh.x(), m.velocity.y() - vh.y());
      Ad closing = relative.dot(d) / distance;
      if (closing.value() < 0.0) closing = Ad(0.0);
      const Ad vv = m.velocity.dot(m.velocity);
      const Ad speed = vv.value() > 1e-12 ? Ad(sqrt(vv)) : Ad(0.0);
      const Ad over = (closing + speed + 1.0) / distance - config_.threshold;
      cost += config_.weight * over.value() * over.value();
      addAdGradient(m, over.derivatives(), 2.0 * config_.weight * over.value(), grad);
    }
  }
  return cost;
}

}  // namespace lookout::planner
