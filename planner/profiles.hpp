#pragma once
// The planner profiles, the names `--planner` and a scenario's
// `planner.profile` take: one table (profiles.cpp), one line per profile
// (name, one-line description, factory), the four built-ins first. A host
// program adds its own planner with registerPlannerProfile; from then on the
// scenario reader, `--planner` and makeLocalPlanner know it like a built-in.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lookout/planner/global/global_planner.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/planner/simple/simple_follower.hpp"
#include "lookout/planner/band/teb_config.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

// Everything a scenario says about planning: which local planner, the
// parameters of each, and those of the global path. `teb` serves the three
// optimizing profiles (smb, cohan, cohan-invisible), which share its weights
// and differ only in what they know, hence the terms they optimize
// (planner/band/teb_profile.hpp).
struct PlannerParams {
  std::string profile = "simple";
  SimpleFollowerConfig simple;
  GlobalPlannerConfig global;
  TebConfig teb;
};

// Builds a profile's local planner from the scenario's planning parameters
// for the robot it will drive. Throws what the planner's constructor throws
// for parameters it refuses.
using PlannerFactory =
    std::function<std::unique_ptr<LocalPlanner>(const PlannerParams& params, const sim::RobotDescription& robot)>;

struct PlannerProfile {
  std::string name;
  std::string description;  // one line, for the help and the reference
  PlannerFactory make;
};

// Every known profile: the built-ins (simple, smb, cohan, cohan-invisible),
// then the registered ones, in the order they were registered.
std::vector<PlannerProfile> plannerProfiles();

// Their names, in the same order (the order `lookout --help` lists them).
std::vector<std::string> plannerProfileNames();

// The built-ins' names alone (what Lookout's own reference lists, whatever a
// host program registered in the same process).
std::vector<std::string> builtInPlannerProfileNames();

bool isPlannerProfile(const std::string& name);

// What is said of a name isPlannerProfile refuses: "unknown planner profile
// 'x' (known: simple, smb, ...)".
std::string unknownPlannerProfileRule(const std::string& name);

// Adds a profile. An empty name, a description of more than one line, no
// factory, or a name already known is a programmer's error
// (sim::ProgrammerError). Safe to call from any thread, best called before
// the first episode.
void registerPlannerProfile(const std::string& name, const std::string& description, PlannerFactory make);

// The profile's local planner for this robot. Throws std::invalid_argument
// naming the known profiles when params.profile is not one of them (and
// whatever the profile's factory throws on bad parameters).
std::unique_ptr<LocalPlanner> makeLocalPlanner(const PlannerParams& params, const sim::RobotDescription& robot);

}  // namespace lookout::planner
