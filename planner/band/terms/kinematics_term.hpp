#pragma once
// Non-holonomic kinematics (TEB's edge): consecutive poses lie on a common
// arc when (cos a + cos b) dy - (sin a + sin b) dx = 0 (a, b their headings,
// (dx, dy) the step); the squared residual is penalised, and so is driving
// backwards, max(-(dx cos a + dy sin a), 0)^2, more lightly.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// Non-holonomic kinematics: consecutive poses on a common arc, driving forwards.
struct KinematicsTermConfig {
  double weight = 1000.0;             // the arc condition (TEB's weight_kinematics_nh)
  double forward_drive_weight = 1.0;  // against driving backwards (TEB's weight_kinematics_forward_drive)
};

// The `planner.teb.kinematics` keys.
const sim::FieldListOf<KinematicsTermConfig>& kinematicsTermFields();

class KinematicsTerm : public CostTerm {
 public:
  explicit KinematicsTerm(const KinematicsTermConfig& config) : config_(config) {}
  const char* name() const override { return "kinematics"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  KinematicsTermConfig config_;
};

}  // namespace lookout::planner
