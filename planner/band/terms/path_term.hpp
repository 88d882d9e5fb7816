#pragma once
// Following the global path: weight * (distance from the pose to the local
// path)^2, pulling each free pose back to the route the global planner chose.
// The gradient is 2 weight (p - q), q the pose's projection on the path.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

struct PathTermConfig {
  double weight = 0.5;  // per pose, squared metres from the global path
};

// The `planner.teb.path` keys.
const sim::FieldListOf<PathTermConfig>& pathTermFields();

class PathTerm : public CostTerm {
 public:
  explicit PathTerm(const PathTermConfig& config) : config_(config) {}
  const char* name() const override { return "path"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  PathTermConfig config_;
};

}  // namespace lookout::planner
