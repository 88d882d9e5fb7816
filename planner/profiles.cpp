// The planner-profile table: name -> local planner.

#include "lookout/planner/profiles.hpp"

#include <mutex>
#include <stdexcept>

#include "lookout/planner/band/teb_planner.hpp"
#include "lookout/planner/band/teb_profile.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::planner {

namespace {

std::unique_ptr<LocalPlanner> simpleFollower(const PlannerParams& params, const sim::RobotDescription& robot) {
  return std::make_unique<SimpleFollower>(params.simple, robot);
}

// The band planner with what the optimizing profile `name` knows (teb_profile.cpp).
PlannerFactory bandPlanner(const std::string& name) {
  return [name](const PlannerParams& params, const sim::RobotDescription& robot) -> std::unique_ptr<LocalPlanner> {
    return std::make_unique<TebPlanner>(params.teb, tebProfile(name), robot);
  };
}

// The built-in profiles, one line each.
std::vector<PlannerProfile> builtIns() {
  return {
      {"simple", "pure pursuit on the global path; slows, then stops, for a visible human ahead", simpleFollower},
      {"smb", "the band optimizer; visible humans are obstacles where they stand (Simple Move Base)",
       bandPlanner("smb")},
      {"cohan", "the band optimizer with CoHAN's human-aware costs on the visible humans' predicted motion",
       bandPlanner("cohan")},
      {"cohan-invisible",
       "cohan, plus the invisible-human cost and the Pass Through and Approaching Goal modes (the paper's)",
       bandPlanner("cohan-invisible")},
  };
}

struct Registry {
  std::mutex mutex;
  std::vector<PlannerProfile> profiles = builtIns();
};

Registry& registry() {
  static Registry r;
  return r;
}

// The profile of that name, or null; the caller holds the registry's lock.
const PlannerProfile* findLocked(const Registry& r, const std::string& name) {
  for (const PlannerProfile& profile : r.profiles) {
    if (profile.name == name) return &profile;
  }
  return nullptr;
}

}  // namespace

std::vector<PlannerProfile> plannerProfiles() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.profiles;
}

std::vector<std::string> plannerProfileNames() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const PlannerProfile& profile : r.profiles) names.push_back(profile.name);
  return names;
}

std::vector<std::string> builtInPlannerProfileNames() {
  std::vector<std::string> names;
  for (const PlannerProfile& profile : builtIns()) names.push_back(profile.name);
  return names;
}

bool isPlannerProfile(const std::string& name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return findLocked(r, name) != nullptr;
}

std::string unknownPlannerProfileRule(const std::string& name) {
  std::string known;
  for (const std::string& n : plannerProfileNames()) known += (known.empty() ? "" : ", ") + n;
  return "unknown planner profile '" + name + "' (known: " + known + ")";
}

void registerPlannerProfile(const std::string& name, const std::string& description, PlannerFactory make) {
  LOOKOUT_CHECK(!name.empty(), "a planner profile needs a name");
  LOOKOUT_CHECK(description.find('\n') == std::string::npos,
                "the description of planner profile '" + name + "' must be one line");
  LOOKOUT_CHECK(make != nullptr, "planner profile '" + name + "' has no factory");
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  LOOKOUT_CHECK(findLocked(r, name) == nullptr, "a planner profile named '" + name + "' is already known");
  r.profiles.push_back({name, description, std::move(make)});
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const PlannerParams& params, const sim::RobotDescription& robot) {
  PlannerFactory make;
  {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (const PlannerProfile* profile = findLocked(r, params.profile)) make = profile->make;
  }
  if (!make) throw std::invalid_argument(unknownPlannerProfileRule(params.profile));
  return make(params, robot);
}

}  // namespace lookout::planner
