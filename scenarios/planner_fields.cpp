// The `planner:` block: the profile and the parameters of each planner.

#include <stdexcept>

#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

void readGlobal(FieldReader& parent, const std::string& file, planner::GlobalPlannerConfig& g) {
  if (!parent.has("global")) return;
  FieldReader f(parent.node("global"), file, "planner.global");
  f.nonNegative("cost_distance", g.cost_distance);
  f.nonNegative("cost_weight", g.cost_weight);
  f.nonNegative("snap_radius", g.snap_radius);
  f.boolean("shortcut", g.shortcut);
  f.number("resample_step", g.resample_step, 0.0, 10.0);
  f.finish();
}

void readSimple(FieldReader& parent, const std::string& file, planner::SimpleFollowerConfig& s) {
  if (!parent.has("simple")) return;
  FieldReader f(parent.node("simple"), file, "planner.simple");
  f.positive("lookahead", s.lookahead);
  f.positive("min_lookahead", s.min_lookahead);
  f.nonNegative("clearance_margin", s.clearance_margin);
  f.angleDegrees("turn_in_place_angle_deg", s.turn_in_place_angle, 1.0, 180.0);
  f.positive("turn_gain", s.turn_gain);
  f.positive("goal_tolerance", s.goal_tolerance);
  f.positive("goal_decel", s.goal_decel);
  f.positive("slow_distance", s.slow_distance);
  f.nonNegative("stop_distance", s.stop_distance);
  f.nonNegative("corridor_margin", s.corridor_margin);
  f.positive("plan_horizon", s.plan_horizon);
  f.positive("plan_dt", s.plan_dt);
  f.finish();
  if (s.stop_distance >= s.slow_distance) f.fail("stop_distance", "must be less than slow_distance");
}

}  // namespace

void readPlanner(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "planner");
  PlannerSpec& spec = scenario.planner;
  if (f.has("profile")) {
    std::string profile;
    f.text("profile", profile);
    if (!planner::isPlannerProfile(profile)) {
      std::string known;
      for (const auto& name : planner::plannerProfileNames()) known += (known.empty() ? "" : ", ") + name;
      f.fail("profile", "unknown planner profile '" + profile + "' (known: " + known + ")");
    }
    spec.params.profile = profile;
  }
  f.positive("replan_period", spec.replan_period);
  readGlobal(f, file, spec.params.global);
  readSimple(f, file, spec.params.simple);
  readTeb(f, file, spec.params.teb);
  f.finish();
  try {
    planner::validateTebConfig(spec.params.teb);
  } catch (const planner::TebConfigError& e) {
    // At the key's own line when the file sets it ("band.dt_min" under
    // teb:), else at the line of the teb: block.
    YAML::Node at = node["teb"];
    std::string field = e.field();
    for (std::size_t start = 0; at.IsMap();) {
      const std::size_t dot = field.find('.', start);
      const YAML::Node child = at[field.substr(start, dot - start)];
      if (!child.IsDefined()) break;
      at = child;
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    f.failAt(at, "teb." + field, e.rule());
  }
}

}  // namespace lookout::scenarios
