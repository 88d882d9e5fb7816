// Time to collision with the visible humans, by AutoDiff.

#include "lookout/planner/band/terms/time_to_collision_term.hpp"

#include <cmath>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/robot_motion_ad.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"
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
// within the threshold? (The AutoDiff pass below only runs then.)
// p and v_robot are the pose's position and the robot's velocity there
// (BandCache::robotVelocity).
bool onCollisionCourse(const Vec2& p, const Vec2& v_robot, const HumanMotion::Sample& human, double R,
                       double threshold) {
  const Vec2 C = human.position - p;
  const Vec2 V = v_robot - human.velocity;
  const double cc = C.squaredNorm(), cv = C.dot(V), vv = V.squaredNorm();
  if (cc <= R * R) return true;
  if (vv < 1e-9 || cv <= 0.0) return false;
  const double disc = cv * cv - vv * (cc - R * R);
  return disc > 0.0 && (cv - std::sqrt(disc)) / vv < threshold;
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
    for (int k = 1; k < band.size(); ++k) {
      const HumanMotion::Sample& s = samples[k];
      if (!onCollisionCourse(band.poses[k].position(), cache.robotVelocity(k), s, R, config_.threshold)) continue;
      const RobotMotionAd m = robotMotionAt(band, k);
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
        if (vv.value() < 1e-9 || cv.value() <= 0.0) continue;  // not closing in
        const Ad disc = cv * cv - vv * (cc - R * R);
        if (disc.value() <= 0.0) continue;  // the course misses
        const Ad tau = (cv - sqrt(disc)) / vv;
        if (tau.value() >= config_.threshold) continue;
        error = (config_.threshold - tau) * (disc / (vv * R * R));  // disc / (vv R^2) = 1 - b^2 / R^2
      }
      cost += config_.weight * error.value() * error.value();
      addAdGradient(m, error.derivatives(), 2.0 * config_.weight * error.value(), grad);
    }
  }
  return cost;
}

}  // namespace lookout::planner
