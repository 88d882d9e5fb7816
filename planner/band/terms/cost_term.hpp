#pragma once
// One cost term of the band optimization: a soft penalty with its exact
// gradient. Terms are small classes, one per file, listed in one place
// (cost_term_registry.cpp); the optimizer sums them and can report each one's
// share.
//
// A term reads the band and the scene (what the planner knows this cycle)
// and adds d cost / d variable into a BandGradient. Terms that depend on a
// pose's time (moving humans, the invisible-human cost) add d cost / d t_k;
// the optimizer folds those into the intervals (t_k = dt_0 + ... + dt_{k-1}).
// Gradients of fixed quantities (the first pose, the last position) may be
// written; the optimizer ignores them. What several terms compute from the
// same band (headings' sines, interval twists, humans' predicted samples)
// they read from a BandCache the optimizer fills once per evaluation
// (band_cache.hpp).

#include <memory>
#include <vector>

#include "lookout/planner/band/band.hpp"
#include "lookout/planner/band/human_motion.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/nearest_square_cache.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

// Everything the terms know in one cycle.
struct PlanningScene {
  double robot_radius = sim::RobotDescription{}.radius;  // the planner's robot's
  Twist start_twist;         // the robot's twist at the first pose
  bool end_at_rest = false;  // the band ends at the goal itself: arrive standing
  sim::DiffDriveLimits limits;  // in force: the robot's, the mode may lower the speeds
  const sim::DistanceField* field = nullptr;  // none: no static obstacles
  // field's look-ups with each cell's candidates kept (the planner's, across
  // cycles); none: the field's own. Same answers either way.
  sim::NearestSquareCache* walls = nullptr;
  std::vector<Vec2> local_path;               // the global path up to the local goal
  std::vector<HumanMotion> humans;            // visible
  std::vector<InvisibleHuman> invisible_humans;
  bool invisible_humans_active = true;  // false in Pass Through and Approaching Goal
};

struct BandGradient {
  std::vector<double> x, y, yaw;  // per pose
  std::vector<double> dt;         // per interval
  std::vector<double> t;          // per pose: d cost / d (time of the pose)

  void reset(int poses);
};

class BandCache;

class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual const char* name() const = 0;
  // The term's cost; its gradient is added into grad (sized for the band).
  // `cache` holds this band's shared quantities (BandCache::reset(scene, band));
  // without it one is made for the call.
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const;
  double evaluate(const PlanningScene& scene, const Band& band, const BandCache& cache,
                  BandGradient& grad) const {
    return compute(scene, band, cache, grad);
  }

 private:
  virtual double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                         BandGradient& grad) const = 0;
};

using CostTerms = std::vector<std::unique_ptr<CostTerm>>;

// max(value - bound, 0): the violation of "value <= bound".
inline double excessAbove(double value, double bound) { return value > bound ? value - bound : 0.0; }

}  // namespace lookout::planner
