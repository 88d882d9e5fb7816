#pragma once
// A host's own local planner, written against the installed headers only:
// it steers at a carrot on the global path a fixed distance ahead, slows to a
// stop for a tracked person in a corridor ahead of the robot, and to half
// speed near an invisible human (a corner someone may step out of) ahead. It gets what Lookout's planners get
// (planner::LocalPlannerInput) and answers what they answer.

#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/robot_description.hpp"

namespace example {

struct CarrotConfig {
  double lookahead = 1.0;      // m along the global path
  double turn_gain = 1.5;      // rad/s per rad of heading error
  double caution_range = 2.0;  // m ahead where someone slows the robot
  double stop_range = 1.0;     // m ahead where someone stops it
  double corridor = 0.9;       // m either side of the heading that counts as ahead
  double hidden_factor = 0.5;  // speed factor near an invisible human ahead
};

class CarrotPlanner : public lookout::planner::LocalPlanner {
 public:
  CarrotPlanner(const CarrotConfig& config, const lookout::sim::RobotDescription& robot);
  lookout::planner::LocalPlannerOutput plan(const lookout::planner::LocalPlannerInput& input) override;
  std::string name() const override { return "carrot"; }

 private:
  // 0 (stop) .. 1 (full speed): the nearest body ahead in the corridor.
  double speedFactor(const lookout::planner::LocalPlannerInput& input) const;

  CarrotConfig config_;
  lookout::sim::RobotDescription robot_;
};

}  // namespace example
