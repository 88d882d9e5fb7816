// `lookout detect`: reads the poses first (a malformed pose or CSV line is an
// InputError naming the file and line, before anything is printed), then
// answers pose by pose. A pose off the map or inside a wall gets an error
// object of its own and the others go on; the exit code is then 2.

#include "lookout/apps/detect_command.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lookout/perception/perception.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/pose_file.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::apps {

namespace {

using json = nlohmann::ordered_json;
using perception::PerceptionResult;
using sim::Pose2;

struct DetectOptions {
  std::string map;
  std::string pose;
  std::string poses_file;
  bool json = false;
  bool scan = false;
};

// Why the detector cannot run at this pose, or "" when it can.
std::string poseProblem(const sim::OccupancyGrid& grid, const Pose2& pose) {
  if (!grid.contains(pose.position())) return "pose is outside the map";
  if (grid.blockedAt(pose.position())) return "pose is inside a wall (an occupied or unknown cell)";
  return "";
}

json point(const sim::Vec2& p) { return json::array({p.x(), p.y()}); }

json toJson(const Pose2& pose, const PerceptionResult& r, bool with_scan) {
  json out;
  out["pose"] = json::array({pose.x, pose.y, pose.yaw});
  out["corners"] = json::array();
  for (const auto& c : r.corners) out["corners"].push_back(json::array({c.v1.x(), c.v1.y(), c.v2.x(), c.v2.y()}));
  out["invisible_humans"] = json::array();
  for (const auto& h : r.invisible_humans) {
    out["invisible_humans"].push_back({{"x", h.position.x()}, {"y", h.position.y()}, {"yaw", h.yaw}, {"corner", h.corner}});
  }
  json passage{{"type", perception::passageName(r.passage.kind)}};
  if (r.passage.kind != perception::PassageKind::None) {
    passage["apex"] = point(r.passage.apex);
    passage["base"] = json::array({point(r.passage.base_a), point(r.passage.base_b)});
    passage["width"] = r.passage.width;
    passage["humans"] = r.passage.humans;
  }
  out["passage"] = passage;
  if (with_scan) {
    out["scan"] = {{"angle_min", r.map_scan.angle_min},
                   {"angle_increment", r.map_scan.angle_increment},
                   {"range_max", r.map_scan.range_max},
                   {"ranges", r.map_scan.ranges}};
  }
  return out;
}

void printText(const Pose2& pose, const PerceptionResult& r, bool with_scan) {
  std::printf("pose %.3f %.3f %.3f\n", pose.x, pose.y, pose.yaw);
  std::printf("  corners: %zu\n", r.corners.size());
  for (const auto& c : r.corners) {
    std::printf("    V1 (%.3f, %.3f)  V2 (%.3f, %.3f)\n", c.v1.x(), c.v1.y(), c.v2.x(), c.v2.y());
  }
  std::printf("  invisible humans: %zu\n", r.invisible_humans.size());
  for (const auto& h : r.invisible_humans) {
    std::printf("    (%.3f, %.3f) facing %.3f rad, from corner %d\n", h.position.x(), h.position.y(), h.yaw, h.corner);
  }
  const auto& p = r.passage;
  if (p.kind == perception::PassageKind::None) {
    std::printf("  passage: none\n");
  } else {
    std::printf("  passage: %s, %.3f m between (%.3f, %.3f) and (%.3f, %.3f)\n", perception::passageName(p.kind),
                p.width, p.base_a.x(), p.base_a.y(), p.base_b.x(), p.base_b.y());
  }
  if (with_scan) {
    const auto& s = r.map_scan;
    std::printf("  map scan: %zu rays from %.2f deg every %.2f deg, range %.1f m\n", s.ranges.size(),
                s.angle_min * 180.0 / sim::kPi, s.angle_increment * 180.0 / sim::kPi, s.range_max);
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      std::printf("%s%.3f", i % 10 == 0 ? "    " : " ", s.ranges[i]);
      if (i % 10 == 9 || i + 1 == s.ranges.size()) std::printf("\n");
    }
  }
}

int runDetect(const DetectOptions& options) {
  // The poses, then the map: both fail as input errors before any output.
  std::vector<Pose2> poses;
  if (!options.poses_file.empty()) {
    poses = sim::readPoseFile(options.poses_file);
  } else if (!options.pose.empty()) {
    Pose2 pose;
    if (!sim::parsePose(options.pose, pose)) {
      throw sim::InputError("", 0, "--pose", "expects X,Y,YAW (three numbers), got '" + options.pose + "'");
    }
    poses.push_back(pose);
  } else {
    throw sim::InputError("", 0, "--pose", "give --pose X,Y,YAW or --poses FILE.csv");
  }
  const sim::OccupancyGrid grid = sim::loadRosMap(options.map);
  const sim::DistanceField field(grid);
  const perception::Perception perception(perception::PerceptionConfig{}, field);

  int rejected = 0;
  for (const Pose2& pose : poses) {
    const std::string problem = poseProblem(grid, pose);
    if (!problem.empty()) {
      ++rejected;
      if (options.json) {
        std::printf("%s\n", json{{"pose", json::array({pose.x, pose.y, pose.yaw})}, {"error", problem}}.dump().c_str());
      } else {
        std::printf("pose %.3f %.3f %.3f\n  error: %s\n", pose.x, pose.y, pose.yaw, problem.c_str());
      }
      continue;
    }
    const PerceptionResult result = perception.detect(pose);
    if (options.json) {
      std::printf("%s\n", toJson(pose, result, options.scan).dump().c_str());
    } else {
      printText(pose, result, options.scan);
    }
  }
  std::fflush(stdout);
  return rejected == 0 ? 0 : 2;
}

}  // namespace

void addDetectCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<DetectOptions>();
  CLI::App* command = app.add_subcommand(
      "detect",
      "Invisible humans and passages at robot poses on a map (map scan, Algorithm 1, passage test). "
      "Exit code 2 when a pose is off the map or inside a wall (reported on its own line).");
  command->add_option("map", options->map, "ROS map_server YAML file")->required();
  CLI::Option* pose = command->add_option("--pose", options->pose, "Robot pose X,Y,YAW (m, m, rad)");
  command->add_option("--poses", options->poses_file, "CSV file of poses, x,y,yaw per line")->excludes(pose);
  command->add_flag("--json", options->json, "One JSON object per pose, one per line");
  command->add_flag("--scan", options->scan, "Add the map scan's ranges");
  command->callback([options, &action] { action = [options] { return runDetect(*options); }; });
}

}  // namespace lookout::apps
