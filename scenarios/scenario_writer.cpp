#include "lookout/scenarios/scenario_writer.hpp"

#include "lookout/agents/triggers/trigger_registry.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/sim/field_text.hpp"

namespace lookout::scenarios {

namespace {

std::string point(const sim::Vec2& p) { return "[" + sim::yamlNumber(p.x()) + ", " + sim::yamlNumber(p.y()) + "]"; }

template <class T>
std::string fields(const sim::FieldListOf<T>& list, const T& value, int indent) {
  return sim::writeFieldsYaml(list, &value, indent);
}

std::string walls(const sim::Walls& w) {
  std::string out;
  for (const auto& s : w.segments) {
    out += "    - segment: {from: " + point(s.a) + ", to: " + point(s.b) + ", thickness: " + sim::yamlNumber(s.thickness) + "}\n";
  }
  for (const auto& b : w.boxes) {
    out += "    - box: {center: " + point(b.center) + ", size: " + point(b.size) + ", yaw: " + sim::yamlNumber(b.yaw) + "}\n";
  }
  for (const auto& p : w.polygons) {
    std::string points;
    for (const auto& v : p.points) points += (points.empty() ? "" : ", ") + point(v);
    out += "    - polygon: [" + points + "]\n";
  }
  return out;
}

std::string map(const MapSpec& m) {
  std::string out = "map:\n";
  if (!m.file.empty()) out += "  file: " + sim::yamlQuoted(m.file) + "\n";
  out += fields(mapFields(), m, 2);
  if (!m.walls.empty()) out += "  walls:\n" + walls(m.walls);
  return out;
}

// The kind's name alone, or `{name: value}` from the kind's field list: the
// form the reader reads back (trigger_fields.cpp).
std::string trigger(const agents::StartTrigger& t) {
  const agents::Trigger& kind = t.kind();
  if (kind.fields().fields().empty()) return t.name();
  return sim::writeFieldsFlow(kind.fields(), kind.parameters());
}

// One `humans:` item: the listed keys (name, start, radius, speed, loop,
// reaction), then the route or the track, and the trigger.
std::string human(const agents::HumanConfig& h) {
  std::string out = fields(agents::humanFields(), h, 4);
  out.replace(0, 4, "  - ");
  if (!h.track.empty()) out += "    track:\n" + fields(agents::trackFields(), h.track, 6);
  if (!h.route.empty()) {
    out += "    route:\n";
    for (const auto& w : h.route) out += "      - {at: " + point(w.position) + ", wait: " + sim::yamlNumber(w.wait_s) + "}\n";
  }
  out += "    trigger: " + trigger(h.trigger) + "\n";
  return out;
}

std::string planner(const PlannerSpec& p) {
  std::string out = "planner:\n";
  out += "  profile: " + p.params.profile + "\n";
  out += "  replan_period: " + sim::yamlNumber(p.replan_period) + "\n";
  out += "  global:\n" + fields(planner::globalPlannerFields(), p.params.global, 4);
  out += "  simple:\n" + fields(planner::simpleFollowerFields(), p.params.simple, 4);
  out += "  teb:\n" + fields(planner::tebConfigFields(), p.params.teb, 4);
  return out;
}

}  // namespace

std::string writeScenarioYaml(const Scenario& s) {
  std::string out;
  out += "name: " + sim::yamlQuoted(s.name) + "\n";
  if (!s.description.empty()) out += "description: " + sim::yamlQuoted(s.description) + "\n";
  out += map(s.map);
  out += "robot:\n" + fields(robotFields(), s.robot, 2);
  out += "  sensors:\n" + fields(perception::sensorFields(), s.robot.perception, 4);
  out += "perception:\n" + fields(perception::perceptionFields(), s.robot.perception, 2);
  if (!s.humans.empty()) {
    out += "humans:\n";
    for (const auto& h : s.humans) out += human(h);
  }
  out += planner(s.planner);
  out += "simulation:\n" + fields(simulationFields(), s.simulation, 2);
  out += s.variation.enabled ? "variation:\n" + fields(variationFields(), s.variation, 2) : "variation: none\n";
  out += "render:\n" + fields(renderFields(), s.render, 2);
  return out;
}

namespace {

template <class T>
std::string section(const std::string& title, const std::string& prefix, const sim::FieldListOf<T>& list) {
  return "## `" + title + "`\n\n" + list.meaning() + "\n\n" + sim::referenceHeader() +
         sim::writeFieldsReference(list, prefix) + "\n";
}

// Every registered kind with its meaning, then the parameters of those that
// take one, from their field lists.
std::string triggerSection(const std::string& prefix) {
  std::string kinds = "| kind | meaning |\n| --- | --- |\n";
  std::string parameters;
  for (const agents::TriggerEntry& entry : agents::triggerRegistry()) {
    kinds += "| `" + entry.name + "` | " + entry.meaning + " |\n";
    const agents::StartTrigger made = entry.make();
    parameters += sim::writeFieldsReference(made.kind().fields(), prefix);
  }
  return "## `humans[].trigger`\n\n"
         "When the human sets off, one of the kinds below. A kind that takes no value is written alone "
         "(`trigger: immediately`, the default), any other as a mapping of the kind to its value "
         "(`trigger: {at_time: 2}`). A file must give the value, by the rule of the kind's row in the second "
         "table (whose default is the trigger registry's, for code).\n\n" +
         kinds + "\n" + sim::referenceHeader() + parameters + "\n";
}

// The keys read by hand (lists and alternatives), with the same columns as
// the generated tables; the defaults are read from the structs.
std::string handReadSection() {
  std::string profiles;
  // Lookout's own profiles, not those a host registered (planner/profiles.hpp).
  for (const auto& name : planner::builtInPlannerProfileNames()) profiles += (profiles.empty() ? "" : ", ") + name;
  const PlannerSpec planner_defaults;
  auto row = [](const std::string& key, const std::string& type, const std::string& value,
                const std::string& rule, const std::string& unit, const std::string& meaning) {
    return "| `" + key + "` | " + type + " | " + value + " | " + rule + " | " + unit + " | Lookout | " + meaning + " |\n";
  };
  return "## Keys read by hand\n\n"
         "Lists and alternatives, read by the loader itself rather than from a field list; checked by the same "
         "loader on a file, on `--set` and on a sweep grid.\n\n" +
         sim::referenceHeader() +
         row("name", "text", "the file's name without .yaml", "text", "", "the scenario's name in summaries and tables") +
         row("description", "text", "empty", "text", "", "free text") +
         row("map.file", "text", "unset", "a ROS map_server YAML that exists, relative to the scenario file", "",
             "the static map as an image; with `walls` too, the walls are drawn onto it") +
         row("map.walls", "list", "empty",
             "items `segment: {from: [x, y], to: [x, y], thickness: t}`, `box: {center: [x, y], size: [w, h], yaw: a}` "
             "or `polygon: [[x, y], ...]` (at least 3 points, enclosing an area); none smaller than 1 cm",
             "m, rad", "walls written in the scenario; a map needs `file` or `walls` or both") +
         row("humans", "list", "empty", "at most 200 items, names unique", "", "the people of the scene") +
         row("humans[].route", "list", "empty",
             "items `[x, y]` or `{at: [x, y], wait: s}` with wait >= 0; a looping route needs 2 or more; no waypoint "
             "overlapping a wall",
             "m, s", "the waypoints walked in order after the start (not with `track`)") +
         row("planner.profile", "choice", planner_defaults.params.profile, "one of: " + profiles + ", or one a host program registered", "",
             "the local planner and its cost terms (`--planner` overrides it)") +
         row("planner.replan_period", "number", sim::yamlNumber(planner_defaults.replan_period), "> 0", "s",
             "time between global re-plans from the robot's pose") +
         row("variation", "block or `none`", "none (no block: nothing varies)",
             "`none`, or the block of the variation table below", "",
             "how a run varies with its seed; `--canonical` runs the file as written") +
         "\n";
}

}  // namespace

std::string writeScenarioReference() {
  std::string out =
      "# Scenario file reference\n\n"
      "Generated from the field lists (`lookout config --reference`); do not edit by hand: "
      "`tests/scenarios/scenario_writer_test.cpp` fails when this file and the lists differ. "
      "Every key is optional unless its meaning says required. A rule names what a file may write; "
      "`--set KEY=VALUE` and sweep grids are checked by the same rules. Angles are written in degrees "
      "(keys ending in `_deg`), poses as `[x, y, yaw]` with yaw in radians.\n\n"
      "Types: number (a decimal), angle (a number of degrees), integer, boolean, seed (a whole number, "
      "0 or more), text, choice (one of the names listed), point `[x, y]`, pose `[x, y]` or `[x, y, yaw]`, "
      "segment `[[x1, y1], [x2, y2]]`. A source is where the default comes from: the paper, its reference "
      "code, other literature, a measurement here, or a choice of Lookout's.\n\n";
  out += handReadSection();
  out += section("map", "map.", mapFields());
  out += section("robot", "robot.", robotFields());
  out += section("robot.sensors", "robot.sensors.", perception::sensorFields());
  out += section("perception", "perception.", perception::perceptionFields());
  out += section("humans[]", "humans[].", agents::humanFields());
  out += section("humans[].track", "humans[].track.", agents::trackFields());
  out += triggerSection("humans[].trigger.");
  out += section("planner.global", "planner.global.", planner::globalPlannerFields());
  out += section("planner.simple", "planner.simple.", planner::simpleFollowerFields());
  out += section("planner.teb", "planner.teb.", planner::tebConfigFields());
  out += section("simulation", "simulation.", simulationFields());
  out += section("variation", "variation.", variationFields());
  out += section("render", "render.", renderFields());
  return out;
}

}  // namespace lookout::scenarios
