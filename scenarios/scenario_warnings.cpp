#include "lookout/scenarios/scenario_warnings.hpp"

#include <cstdio>

#include "lookout/agents/line_of_sight.hpp"
#include "lookout/planner/global/global_planner.hpp"

namespace lookout::scenarios {

std::string ScenarioWarning::message() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  return out + ": " + key + ": " + text;
}

namespace {

std::string point(const sim::Vec2& p) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%g, %g)", p.x(), p.y());
  return text;
}

void routeWarnings(const Scenario& s, const sim::OccupancyGrid& grid, std::vector<ScenarioWarning>& out) {
  for (size_t i = 0; i < s.humans.size(); ++i) {
    const agents::HumanConfig& h = s.humans[i];
    const std::string key = "humans[" + std::to_string(i) + "].route";
    std::vector<sim::Vec2> points{h.start};
    for (const auto& w : h.route) points.push_back(w.position);
    if (h.loop && h.route.size() >= 2) points.push_back(h.route.front().position);
    for (size_t k = 1; k < points.size(); ++k) {
      if (agents::lineOfSight(grid, points[k - 1], points[k])) continue;
      // The waypoint the leg ends at (the first again for a loop's last leg).
      const size_t waypoint = (k - 1) % h.route.size();
      const std::vector<int>& lines = s.lines.human_route.size() > i ? s.lines.human_route[i] : std::vector<int>{};
      const int line = waypoint < lines.size() ? lines[waypoint] : 0;
      out.push_back({s.path, line, key + "[" + std::to_string(waypoint) + "]",
                     h.name + "'s leg from " + point(points[k - 1]) + " to " + point(points[k]) +
                         " crosses a wall: a person walks straight between waypoints and would be held there"});
    }
  }
}

// A recorded person walks where the recording says, walls or not: a row
// whose disc overlaps a wall (or lies off the map) holds the body against
// the wall while the track moves on, usually a track not yet moved into the
// scene's frame. And a speed no one walks, usually frames taken for seconds.
constexpr double kTrackSpeedWarning = 3.0;  // m/s, a run is about 3-5 m/s

void trackWarnings(const Scenario& s, const sim::DistanceField& field, std::vector<ScenarioWarning>& out) {
  for (size_t i = 0; i < s.humans.size(); ++i) {
    const agents::HumanConfig& h = s.humans[i];
    const std::vector<agents::TrackPoint>& points = h.track.points;
    const std::string key = "humans[" + std::to_string(i) + "].track";
    int blocked = 0;
    const agents::TrackPoint* first_blocked = nullptr;
    for (const agents::TrackPoint& p : points) {
      if (field.grid().contains(p.position) && field.clearance(p.position) >= h.radius) continue;
      if (blocked++ == 0) first_blocked = &p;
    }
    if (first_blocked != nullptr) {
      out.push_back({h.track.file, first_blocked->line, key,
                     h.name + "'s track at " + point(first_blocked->position) + " (and " + std::to_string(blocked - 1) +
                         " rows more) is off the map or closer to a wall than the radius: the body is held there"});
    }
    for (size_t k = 1; k < points.size(); ++k) {
      const double speed = (points[k].position - points[k - 1].position).norm() / (points[k].time - points[k - 1].time);
      if (speed <= kTrackSpeedWarning) continue;
      out.push_back({h.track.file, points[k].line, key,
                     h.name + "'s track moves at " + std::to_string(speed) +
                         " m/s here: are the times in seconds and the positions in metres?"});
      break;
    }
  }
}

}  // namespace

std::vector<ScenarioWarning> scenarioWarnings(const Scenario& s, const sim::DistanceField& field) {
  std::vector<ScenarioWarning> out;
  if (!s.lines.robot_start_has_yaw) {
    out.push_back({s.path, s.lines.robot_start, "robot.start",
                   "no yaw given ([x, y]): the robot starts facing +x (yaw 0); write [x, y, yaw] to say so"});
  }
  const planner::GlobalPlanner global(field, s.planner.params.global, s.robot.description());
  if (!global.plan(s.robot.start.position(), s.robot.goal.position()).found) {
    out.push_back({s.path, s.lines.robot_goal, "robot.goal",
                   "cannot be reached from the start: no collision-free path for the robot's footprint "
                   "(the run would end at once with no_path)"});
  }
  routeWarnings(s, field.grid(), out);
  trackWarnings(s, field, out);
  return out;
}

}  // namespace lookout::scenarios
