#pragma once
// The timed-elastic-band local planner behind the smb, cohan and
// cohan-invisible profiles (a CoHAN-style planner, paper section III). Each
// control cycle: the mode (Pass Through, Approaching Goal) from the passage
// detector, a local goal on the global path, the last band moved to the new
// start and resized, a bounded NLopt solve, a feasibility check, and the
// command from the band's first interval. A failed, non-finite or infeasible
// solve sends the last good plan shifted in time, or a stop within the
// acceleration limits, with ok = false.

#include <optional>
#include <string>

#include "lookout/planner/band/band.hpp"
#include "lookout/planner/band/band_pull_over.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/planner/band/patience.hpp"
#include "lookout/planner/band/planner_modes.hpp"
#include "lookout/planner/band/teb_config.hpp"
#include "lookout/planner/band/teb_fallback.hpp"
#include "lookout/planner/band/teb_optimizer.hpp"
#include "lookout/planner/band/teb_profile.hpp"
#include "lookout/sim/nearest_square_cache.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

class TebPlanner : public LocalPlanner {
 public:
  // Plans for this robot: its footprint, and its limits as those in force
  // (Pass Through lowers the speeds). Throws sim::ConfigError (a
  // std::invalid_argument) for a config validateTebConfig rejects, or a
  // robot sim::checkRobotDescription rejects.
  TebPlanner(const TebConfig& config, const TebProfile& profile, const sim::RobotDescription& robot);
  // With a term list of one's own (tests).
  TebPlanner(const TebConfig& config, const TebProfile& profile, const sim::RobotDescription& robot,
             CostTerms terms);

  LocalPlannerOutput plan(const LocalPlannerInput& input) override;
  std::string name() const override { return profile_.name; }

  const TebConfig& config() const { return config_; }
  const TebProfile& profile() const { return profile_; }
  const sim::RobotDescription& robot() const { return robot_; }
  // The last cycle's solve and band (for tests and benchmarks).
  const OptimizerResult& lastResult() const { return last_result_; }
  int lastCycleEvaluations() const { return cycle_evaluations_; }  // all solves of the last cycle
  double lastRelief() const { return relief_; }  // m, patience.hpp: the last cycle's
  const Band& band() const { return band_; }

 private:
  LocalPlannerOutput fallback(const LocalPlannerInput& input, const Twist& twist, PlannerMode mode);
  // Patience's backing away: straight back at retreat_speed; nothing when no
  // visible person is near, one is behind the robot, or the way back (and
  // braking from it) comes within the wall margin of a wall.
  std::optional<LocalPlannerOutput> retreat(const LocalPlannerInput& input) const;
  bool solve(const PlanningScene& scene, Band& band, OptimizerResult& result, int outer);
  bool feasible(const sim::DistanceField* field) const;

  TebConfig config_;
  TebProfile profile_;
  sim::RobotDescription robot_;
  TebOptimizer optimizer_;
  ModeSwitcher modes_;
  Patience patience_;
  BandPullOver pull_over_;
  Band band_;
  sim::NearestSquareCache walls_;  // the obstacle term's look-ups, kept across cycles
  OptimizerResult last_result_;
  int cycle_evaluations_ = 0;
  double relief_ = 0.0;
  std::optional<StoredPlan> last_good_;
};

}  // namespace lookout::planner
