#pragma once
// The invisible-human cost, the paper's equation (6), one term per pose and
// per invisible human: c = V / d while the pose's time from the start of the
// plan dt_n <= reaction time, else max(V - a dt_n, 0) / d; d from the robot's
// footprint to the human's disc, clamped to min_distance. Penalised above the
// threshold, weight * (c - threshold)^2 (the reference code). Off when the
// scene says so (Pass Through, Approaching Goal). Depends on dt_n, so the
// optimizer can also lower the cost by arriving later: the robot slows down.

#include <memory>

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::planner {

// Which invisible-human cost: Paper, the paper's equation (6) (this file's
// InvisibleHumanTerm); Stopping, Lookout's clockless form
// V (reaction_time + v_n / braking) / d, which does not reward postponing
// (invisible_human_stopping_term.hpp).
enum class InvisibleHumanFormulation { Paper, Stopping };

// The one name table: "paper", "stopping" (the scenario key's values).
const sim::NameTable<InvisibleHumanFormulation>& formulationNames();

// Both formulations' parameters. The paper's equation (6): V / d within the
// reaction time, max(V - a dt_n, 0) / d after.
struct InvisibleHumanTermConfig {
  InvisibleHumanFormulation formulation = InvisibleHumanFormulation::Paper;
  double braking = 0.6;             // m/s^2, "stopping": tuned, not the base limit (0.3): with
                                    // threshold 1 it acts within 2.5 m at 0.7 m/s
  double stopping_threshold = 1.0;  // "stopping": penalised above (a ratio of distances)
  double human_speed = 1.5;     // V, m/s. Code: 1.5; paper: 1.3
  double deceleration = 0.68;   // a, m/s^2. Code: 0.68; paper: at most 2.94 (0.3 g)
  double reaction_time = 0.5;   // s
  double threshold = 0.8;       // penalised above (code)
  double weight = 2.0;          // (code)
  double min_distance = 0.05;   // m, d clamped from below
};

// The `planner.teb.invisible_human` keys.
const sim::FieldListOf<InvisibleHumanTermConfig>& invisibleHumanTermFields();

// The term of the config's formulation: InvisibleHumanTerm (paper) or
// InvisibleHumanStoppingTerm (stopping); both report as "invisible_human".
std::unique_ptr<CostTerm> makeInvisibleHumanTerm(const InvisibleHumanTermConfig& config);

class InvisibleHumanTerm : public CostTerm {
 public:
  // skip_out_of_reach false: every pose is evaluated, none skipped by the
  // reach bound (for the test that the bound changes nothing).
  explicit InvisibleHumanTerm(const InvisibleHumanTermConfig& config, bool skip_out_of_reach = true)
      : config_(config), skip_out_of_reach_(skip_out_of_reach) {}
  const char* name() const override { return "invisible_human"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  InvisibleHumanTermConfig config_;
  bool skip_out_of_reach_;
};

}  // namespace lookout::planner
