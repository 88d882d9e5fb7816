// The `planner:` block: the profile and the parameters of each planner.

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readPlanner(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "planner");
  PlannerSpec& spec = scenario.planner;
  if (f.has("profile")) {
    std::string profile;
    f.text("profile", profile);
    if (!planner::isPlannerProfile(profile)) f.fail("profile", planner::unknownPlannerProfileRule(profile));
    spec.params.profile = profile;
  }
  f.positive("replan_period", spec.replan_period);
  if (f.has("global")) readBlock(f.node("global"), file, "planner.global", planner::globalPlannerFields(), spec.params.global);
  if (f.has("simple")) readBlock(f.node("simple"), file, "planner.simple", planner::simpleFollowerFields(), spec.params.simple);
  if (f.has("teb")) readBlock(f.node("teb"), file, "planner.teb", planner::tebConfigFields(), spec.params.teb);
  f.finish();
}

}  // namespace lookout::scenarios
