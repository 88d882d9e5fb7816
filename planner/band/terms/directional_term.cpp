// CoHAN's directional cost, by AutoDiff (only where it is active).

#include "lookout/planner/band/terms/directional_term.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

// Marks, per pose k >= 1, whether the pair with `human` can cost at all: not when the
// bound (2 |v_r| + |v_h| + 1) on the cost's value over |d| stays below the
// threshold (threshold_squared carries a relative slack far above the
// rounding, so the exact test would skip such a pair too). Two poses at a
// time where SSE2 is there: each lane rounds as the scalar code does. The
// marks are bits: pose k's people in who[k * groups + human / 64], bit
// human % 64.
void mayCost(const double* robot_speed, const double* distance_squared, double human_speed, int poses,
             double min_squared, double threshold_squared, int human, int groups, std::uint64_t* who) {
  const std::uint64_t bit = std::uint64_t{1} << (human & 63);
  std::uint64_t* word = who + (human >> 6);  // pose k's word for this human: word[k * groups]
  auto mark = [&](int k, int on) {
    if (on != 0) word[static_cast<std::size_t>(k) * static_cast<std::size_t>(groups)] |= bit;
  };
  int k = 1;
#ifdef __SSE2__
  const __m128d two = _mm_set1_pd(2.0), one = _mm_set1_pd(1.0), hs = _mm_set1_pd(human_speed),
                lowest = _mm_set1_pd(min_squared), t2 = _mm_set1_pd(threshold_squared);
  for (; k + 1 < poses; k += 2) {
    const __m128d bound = _mm_add_pd(_mm_add_pd(_mm_mul_pd(two, _mm_loadu_pd(robot_speed + k)), hs), one);
    // max(d^2, min^2): the two agree but for equal values, which are the same number
    const __m128d d2 = _mm_max_pd(_mm_loadu_pd(distance_squared + k), lowest);
    const int bits = _mm_movemask_pd(_mm_cmpnlt_pd(_mm_mul_pd(bound, bound), _mm_mul_pd(t2, d2)));
    mark(k, bits & 1);
    mark(k + 1, bits >> 1);
  }
#endif
  for (; k < poses; ++k) {
    const double bound = 2.0 * robot_speed[k] + human_speed + 1.0;
    const double d2 = std::max(distance_squared[k], min_squared);
    mark(k, static_cast<int>(!(bound * bound < threshold_squared * d2)));
  }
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
    const double* distance_squared;  // BandCache::humanOffsets(h).squared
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
    const Near entry{cache.humanSamples(h), cache.humanOffsets(h).squared, e.max_speed};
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
  // Which pairs can cost at all (mayCost), by pose: all of them when nothing
  // is skipped.
  const int poses = band.size();
  const int groups = (near_count + 63) / 64;
  const std::size_t word_count = static_cast<std::size_t>(poses) * static_cast<std::size_t>(groups);
  constexpr std::size_t kStackWords = 512;
  std::uint64_t who_stack[kStackWords];
  std::vector<std::uint64_t> who_heap;
  if (word_count > kStackWords) who_heap.resize(word_count);
  std::uint64_t* const who = word_count > kStackWords ? who_heap.data() : who_stack;
  std::fill(who, who + word_count, std::uint64_t{0});
  for (int i = 0; i < near_count; ++i) {
    if (skip_out_of_reach_) {
      mayCost(cache.robotSpeeds(), near[i].distance_squared, near[i].max_speed, poses, min_squared,
              threshold_squared, i, groups, who);
    } else {
      for (int k = 1; k < poses; ++k) who[k * groups + (i >> 6)] |= std::uint64_t{1} << (i & 63);
    }
  }
  double cost = 0.0;
  for (int k = 1; k < poses; ++k) {
    const Vec2& v_robot = cache.robotVelocity(k);
    const Vec2 p = band.poses[k].position();
    Ad speed(0.0);  // |v_r| at pose k, the same for every person there: set at the first who costs
    bool has_speed = false;
    // Person i at pose k, in the order of i.
    auto pair = [&](int i) {
      const HumanMotion::Sample& s = near[i].samples[k];
      const Vec2& vh = s.velocity;
      if (directionalValue(s.position - p, v_robot, vh, config_.min_distance) <= config_.threshold) return;
      const RobotMotionAd& m = cache.robotMotion(k);
      const AdVec2 d = humanPositionAd(s, m.t) - m.position;  // robot to human
      Ad distance = sqrt(d.dot(d));
      if (distance.value() < config_.min_distance) distance = Ad(config_.min_distance);
      const AdVec2 relative(m.velocity.x() - vh.x(), m.velocity.y() - vh.y());
      Ad closing = relative.dot(d) / distance;
      if (closing.value() < 0.0) closing = Ad(0.0);
      if (!has_speed) {
        const Ad vv = m.velocity.dot(m.velocity);
        speed = vv.value() > 1e-12 ? Ad(sqrt(vv)) : Ad(0.0);
        has_speed = true;
      }
      const Ad over = (closing + speed + 1.0) / distance - config_.threshold;
      cost += config_.weight * over.value() * over.value();
      addAdGradient(m, over.derivatives(), 2.0 * config_.weight * over.value(), grad);
    };
    for (int g = 0; g < groups; ++g) {
      for (std::uint64_t bits = who[k * groups + g]; bits != 0; bits &= bits - 1) {
        pair(g * 64 + __builtin_ctzll(bits));
      }
    }
  }
  return cost;
}

}  // namespace lookout::planner
