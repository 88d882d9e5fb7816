#pragma once
// The maps an evaluation runs over and the poses on them. Map files are each
// their own set (named by file stem); generated mazes (written under
// OUT/mazes/ so that a failure can be looked at) form one set per style,
// maze_<style>. Poses are drawn from the seed: uniform over the free cells
// where the robot's disc (0.34 m, the PR2) fits, yaw uniform.

#include <cstdint>
#include <string>
#include <vector>

#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::experiments {

// A box [x0, x1] x [y0, y1] (m) where a map's poses may be drawn.
struct PoseArea {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(const sim::Vec2& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
};

struct EvalMap {
  std::string set;   // the table's row
  std::string path;  // the map's YAML
  std::string name;  // as the tables name it: the path given, or mazes/STYLE_K.yaml (relative to the output)
  std::vector<PoseArea> areas;  // empty: anywhere the robot fits
};

// An areas file: one box per line, `MAP,x0,y0,x1,y1`, MAP a map's file stem
// (or maze_STYLE_K for maze K of a style); blank lines and lines starting
// with '#' skipped. Gives each named map its boxes; throws sim::InputError
// (the file, the line) for a malformed line, an empty box, or a MAP that is
// none of the maps.
void readPoseAreas(const std::string& path, std::vector<EvalMap>& maps);

struct MazeSet {
  int per_style = 0;  // mazes of each style
  int size = 6;       // cells a side (rectangular), rings or hexagon side
  std::uint64_t seed = 1;
};

// The map files, then per_style mazes of each style (maze k of a style has
// seed seed + k), written into out_dir/mazes/.
std::vector<EvalMap> evalMaps(const std::vector<std::string>& files, const MazeSet& mazes, const std::string& out_dir);

// `count` poses on the map, drawn from Rng(seed) after discarding nothing
// else; throws sim::InputError (the map, "--poses") when no free cell fits
// the robot.
// With areas, only cells whose centre lies in one of them are drawn from.
std::vector<sim::Pose2> samplePoses(const sim::DistanceField& field, int count, std::uint64_t seed,
                                    const std::string& map_path, double robot_radius = 0.34,
                                    const std::vector<PoseArea>& areas = {});

}  // namespace lookout::experiments
