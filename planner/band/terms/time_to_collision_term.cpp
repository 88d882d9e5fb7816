// Time to collision with the visible humans, by AutoDiff.

#include "lookout/planner/band/terms/time_to_collision_term.hpp"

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
#include "lookout/planner/band/terms/index_marks.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<TimeToCollisionTermConfig>& timeToCollisionTermFields() {
  static const sim::FieldListOf<TimeToCollisionTermConfig> list = [] {
    FieldListOf<TimeToCollisionTermConfig> l("CoHAN: time to collision with each visible human.");
    l.number("threshold", &TimeToCollisionTermConfig::threshold, aboveUpTo(0.0, 60.0)).unitIs("s")
        .means("penalised below this time to collision").from(FieldSource::Paper);
    l.number("margin", &TimeToCollisionTermConfig::margin, between(0.0, 10.0)).unitIs("m")
        .means("added to the sum of the radii");
    weightField(l, "of the time-to-collision penalty");
    return l;
  }();
  return list;
}

namespace {

// Plain doubles first: touching now, or closing in on a course that hits
// within the threshold? (The AutoDiff pass below only runs then.) In two
// passes over the poses: mayHit marks, two poses at a time with SSE2, every
// pose that can pass; then onCollisionCourse decides the marked ones, from
// the same values. The arrays are BandCache's, indexed by pose: from the
// pose to the human (x, y and squared), the human's and the robot's
// velocities. (Both passes round alike as long as the compiler does not fuse
// the scalar code's multiplies and adds, which the default x86-64 target,
// without FMA, cannot.)
bool onCollisionCourse(const BandCache::Offsets& o, const double* robot_vx, const double* robot_vy, int k,
                       double R, double threshold) {
  const double cc = o.squared[k];
  if (cc <= R * R) return true;
  const double vx = robot_vx[k] - o.velocity_x[k];
  const double vy = robot_vy[k] - o.velocity_y[k];
  const double cv = o.x[k] * vx + o.y[k] * vy, vv = vx * vx + vy * vy;
  if (vv < 1e-9 || cv <= 0.0) return false;
  const double disc = cv * cv - vv * (cc - R * R);
  return disc > 0.0 && (cv - std::sqrt(disc)) / vv < threshold;
}

void mayHit(const BandCache::Offsets& o, const double* robot_vx, const double* robot_vy, int poses, double R,
            double threshold, IndexMarks& marks) {
  const double R2 = R * R;
  // Pose 0 too (its values are there), so that the pairs of poses never
  // straddle two words; it is unmarked at the end.
  for (int w = 0; w * 64 < poses; ++w) {
    const int end = std::min(poses, w * 64 + 64);
    std::uint64_t bits = 0;
    int k = w * 64;
#ifdef __SSE2__
    // The same operations on two poses at once, each lane rounding as the
    // scalar code does.
    const __m128d r2 = _mm_set1_pd(R2), slow = _mm_set1_pd(1e-9), zero = _mm_setzero_pd();
    for (; k + 1 < end; k += 2) {
      const __m128d cc = _mm_loadu_pd(o.squared + k);
      const __m128d vx = _mm_sub_pd(_mm_loadu_pd(robot_vx + k), _mm_loadu_pd(o.velocity_x + k));
      const __m128d vy = _mm_sub_pd(_mm_loadu_pd(robot_vy + k), _mm_loadu_pd(o.velocity_y + k));
      const __m128d cv = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(o.x + k), vx), _mm_mul_pd(_mm_loadu_pd(o.y + k), vy));
      const __m128d vv = _mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy));
      const __m128d disc = _mm_sub_pd(_mm_mul_pd(cv, cv), _mm_mul_pd(vv, _mm_sub_pd(cc, r2)));
      // !(vv < 1e-9) and !(cv <= 0) and disc > 0, or cc <= R^2
      const __m128d closing = _mm_and_pd(_mm_and_pd(_mm_cmpnlt_pd(vv, slow), _mm_cmpnle_pd(cv, zero)),
                                         _mm_cmpgt_pd(disc, zero));
      const int two = _mm_movemask_pd(_mm_or_pd(_mm_cmple_pd(cc, r2), closing));
      bits |= static_cast<std::uint64_t>(two) << (k & 63);
    }
#endif
    // The poses left over (or all of them without SSE2), by the exact test:
    // it passes no pose the screen above would not.
    for (; k < end; ++k) {
      bits |= static_cast<std::uint64_t>(onCollisionCourse(o, robot_vx, robot_vy, k, R, threshold)) << (k & 63);
    }
    marks.setWord(w, bits);
  }
  marks.clear(0);
}

}  // namespace

double TimeToCollisionTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                                    BandGradient& grad) const {
  if (band.size() < 2) return 0.0;
  const BandReach& reach = cache.reach();
  double cost = 0.0;
  for (int h = 0; h < static_cast<int>(scene.humans.size()); ++h) {
    const HumanMotion& human = scene.humans[h];
    const double R = scene.robot_radius + human.radius() + config_.margin;
    // A collision within the threshold needs |C| < R + |V| threshold, and
    // |V| <= |v_r| + |v_h|: humans that stay beyond that are skipped.
    const HumanMotion::Extent& e = cache.humanExtent(h);
    if (staysBeyond(reach, e, R + (reach.max_speed + e.max_speed) * config_.threshold)) continue;
    const HumanMotion::Sample* samples = cache.humanSamples(h);
    const BandCache::Offsets offsets = cache.humanOffsets(h);
    const int poses = band.size();
    IndexMarks marks(poses);
    mayHit(offsets, cache.robotVelocityX(), cache.robotVelocityY(), poses, R, config_.threshold, marks);
    marks.forEach([&](int k) {
      if (!onCollisionCourse(offsets, cache.robotVelocityX(), cache.robotVelocityY(), k, R, config_.threshold)) {
        return;
      }
      const HumanMotion::Sample& s = samples[k];
      const RobotMotionAd& m = cache.robotMotion(k);
      const Vec2& vh = s.velocity;
      // C from the robot to the human, V the robot's velocity relative to the human.
      const AdVec2 C = humanPositionAd(s, m.t) - m.position;
      const AdVec2 V(m.velocity.x() - vh.x(), m.velocity.y() - vh.y());
      const Ad cc = C.dot(C);
      const Ad cv = C.dot(V);
      const Ad vv = V.dot(V);
      Ad error;
      if (cc.value() <= R * R) {
        error = Ad(config_.threshold);  // touching now: the largest cost, left to the safety term to undo
      } else {
        if (vv.value() < 1e-9 || cv.value() <= 0.0) return;  // not closing in
        const Ad disc = cv * cv - vv * (cc - R * R);
        if (disc.value() <= 0.0) return;  // the course misses
        const Ad tau = (cv - sqrt(disc)) / vv;
        if (tau.value() >= config_.threshold) return;
        error = (config_.threshold - tau) * (disc / (vv * R * R));  // disc / (vv R^2) = 1 - b^2 / R^2
      }
      cost += config_.weight * error.value() * error.value();
      addAdGradient(m, error.derivatives(), 2.0 * config_.weight * error.value(), grad);
    });
  }
  return cost;
}

}  // namespace lookout::planner
