#pragma once
// Following the global path: weight * (distance from the pose to the local
// path)^2, pulling each free pose back to the route the global planner chose.
// The gradient is 2 weight (p - q), q the pose's projection on the path.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class PathTerm : public CostTerm {
 public:
  explicit PathTerm(const PathTermConfig& config) : config_(config) {}
  const char* name() const override { return "path"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  PathTermConfig config_;
};

}  // namespace lookout::planner
