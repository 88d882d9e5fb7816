// The `humans:` list: each human's body, route or track, start trigger and
// reaction. The body and the reaction are read from agents::humanFields(),
// the track's keys from agents::trackFields() (its file by
// agents::readTrackFile), the trigger by readTrigger (trigger_fields.cpp);
// the route by hand.

#include <filesystem>

#include "lookout/agents/track_file.hpp"
#include "lookout/agents/track_player.hpp"
#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

// A building's crowd: the band planner is measured with 20 people in view
// (bench/), and every person is a body stepped at each physics step.
constexpr size_t kMaxHumans = 200;

void readRoute(const YAML::Node& node, const std::string& file, const std::string& key,
               agents::HumanConfig& human, std::vector<int>& lines) {
  if (!node.IsSequence()) throw sim::InputError(file, lineOf(node), key, "expected a list of waypoints");
  for (size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    const std::string item_key = key + "[" + std::to_string(k) + "]";
    agents::Waypoint waypoint;
    if (item.IsSequence()) {
      waypoint.position = readPoint(item, file, item_key);
    } else {
      FieldReader w(item, file, item_key);
      w.require("at");
      w.point("at", waypoint.position);
      w.nonNegative("wait", waypoint.wait_s);
      w.finish();
    }
    human.route.push_back(waypoint);
    lines.push_back(lineOf(item));
  }
}

// `track:`, its file resolved relative to the scenario file (as a map file)
// and read: its rows' errors name the CSV file and line.
void readTrack(const YAML::Node& node, const std::string& file, const std::string& key,
               agents::HumanConfig& human) {
  agents::TrackConfig& track = human.track;
  FieldReader t(node, file, key);
  t.require("file");
  readFields(t, agents::trackFields(), track);
  t.finish();
  checkRelations(t, agents::trackFields(), track);
  std::filesystem::path resolved(track.file);
  if (resolved.is_relative()) resolved = std::filesystem::path(file).parent_path() / resolved;
  if (!std::filesystem::is_regular_file(resolved)) t.fail("file", "no such track file: " + resolved.string());
  track.file = resolved.lexically_normal().string();
  track.points = agents::readTrackFile(track.file, track.id);
  const double gap = (track.points.back().position - track.points.front().position).norm();
  if (track.loop && gap > agents::kTrackLoopGap) {
    t.fail("loop", "a looping track must end within " + sim::numberText(agents::kTrackLoopGap) +
                       " m of its first point (" + track.file + " ends " + sim::numberText(gap) + " m from it)");
  }
}

// A recorded person starts on its track, where it starts playing (its first
// point unless time_offset is later); a `start` written beside the track
// (`lookout config --print` writes one) must be that point.
void placeTracked(FieldReader& f, agents::HumanConfig& human) {
  const sim::Vec2 first = agents::trackStart(human.track);
  if (f.has("start") && (human.start - first).norm() > 1e-9) {
    f.fail("start", "a recorded person starts on its track, at (" + sim::numberText(first.x()) + ", " +
                        sim::numberText(first.y()) + "): leave start out");
  }
  if (f.has("route")) f.fail("route", "a recorded person follows its track: give a route or a track, not both");
  if (human.loop) f.fail("loop", "a recorded person loops with track.loop");
  human.start = first;
}

}  // namespace

void readHumans(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) throw sim::InputError(file, lineOf(node), "humans", "expected a list of humans");
  if (node.size() > kMaxHumans) {
    throw sim::InputError(file, lineOf(node[kMaxHumans]), "humans[" + std::to_string(kMaxHumans) + "]",
                          "at most " + std::to_string(kMaxHumans) + " humans in one scenario");
  }
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string key = "humans[" + std::to_string(i) + "]";
    FieldReader f(node[i], file, key);
    agents::HumanConfig human;
    human.name = "h" + std::to_string(i);
    const bool tracked = f.has("track");
    if (!tracked) f.require("start");
    // name, start, radius, speed, loop and the reaction block.
    readFields(f, agents::humanFields(), human);
    std::vector<int> route_lines;
    if (tracked) {
      readTrack(f.node("track"), file, key + ".track", human);
      placeTracked(f, human);
    }
    if (f.has("route") && !tracked) readRoute(f.node("route"), file, key + ".route", human, route_lines);
    if (f.has("trigger")) readTrigger(f.node("trigger"), file, key + ".trigger", human.trigger);
    f.finish();
    checkRelations(f, agents::humanFields(), human);
    if (human.loop && human.route.size() < 2) f.fail("loop", "a looping route needs at least 2 waypoints");
    for (const auto& other : scenario.humans) {
      if (other.name == human.name) f.fail("name", "two humans are named '" + human.name + "'");
    }
    scenario.humans.push_back(human);
    scenario.lines.human_start.push_back(lineOf(f.node(tracked ? "track" : "start")));
    scenario.lines.human_route.push_back(route_lines);
  }
}

}  // namespace lookout::scenarios
