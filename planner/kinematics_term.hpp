#pragma once
// Non-holonomic kinematics (TEB's edge): consecutive poses lie on a common
// arc when (cos a + cos b) dy - (sin a + sin b) dx = 0 (a, b their headings,
// (dx, dy) the step); the squared residual is penalised, and so is driving
// backwards, max(-(dx cos a + dy sin a), 0)^2, more lightly.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class KinematicsTerm : public CostTerm {
 public:
  explicit KinematicsTerm(const KinematicsTermConfig& config) : config_(config) {}
  const char* name() const override { return "kinematics"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  KinematicsTermConfig config_;
};

}  // namespace lookout::planner
