// Planner profiles: name -> local planner.

#include "planner/profiles.hpp"

#include <algorithm>
#include <stdexcept>

#include "planner/teb_planner.hpp"
#include "planner/teb_profile.hpp"

namespace lookout::planner {

std::vector<std::string> plannerProfileNames() {
  std::vector<std::string> names{"simple"};
  for (const std::string& name : tebProfileNames()) names.push_back(name);
  return names;
}

bool isPlannerProfile(const std::string& name) {
  const std::vector<std::string> names = plannerProfileNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const PlannerParams& params, const sim::RobotDescription& robot) {
  if (params.profile == "simple") return std::make_unique<SimpleFollower>(params.simple, robot);
  for (const std::string& name : tebProfileNames()) {
    if (params.profile == name) return std::make_unique<TebPlanner>(params.teb, tebProfile(name), robot);
  }

  throw std::invalid_argument(unknownPlannerProfileRule(params.profile));
}

std::string unknownPlannerProfileRule(const std::string& name) {
  std::string known;
  for (const std::string& n : plannerProfileNames()) known += (known.empty() ? "" : ", ") + n;
  return "unknown planner profile '" + name + "' (known: " + known + ")";
}

}  // namespace lookout::planner
