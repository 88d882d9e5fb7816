#pragma once
// The one explicit registry of planner profiles, the names `--planner` takes.
// Adding a profile touches this file and profiles.cpp only.

#include <memory>
#include <string>
#include <vector>

#include "planner/global_planner.hpp"
#include "planner/local_planner.hpp"
#include "planner/simple_follower.hpp"
#include "planner/teb_config.hpp"
#include "sim/robot_description.hpp"

namespace lookout::planner {

// Everything a scenario says about planning: which local planner, the
// parameters of each, and those of the global path. `teb` serves the three
// optimizing profiles (smb, cohan, cohan-invisible), which share its weights
// and differ only in the terms they switch on (planner/teb_profile.hpp).
struct PlannerParams {
  std::string profile = "simple";
  SimpleFollowerConfig simple;
  GlobalPlannerConfig global;
  TebConfig teb;
};

// The known profile names, in the order `lookout --help` lists them.
std::vector<std::string> plannerProfileNames();

bool isPlannerProfile(const std::string& name);

// What is said of a name isPlannerProfile refuses: "unknown planner profile
// 'x' (known: simple, smb, ...)".
std::string unknownPlannerProfileRule(const std::string& name);

// The profile's local planner for this robot. Throws std::invalid_argument
// naming the known profiles when params.profile is not one of them (and
// whatever the profile's constructor throws on bad parameters).
std::unique_ptr<LocalPlanner> makeLocalPlanner(const PlannerParams& params, const sim::RobotDescription& robot);

}  // namespace lookout::planner
