#pragma once
// The runs of a sweep, enumerated once and in one order: scenario, then grid
// point, then profile, then seed. A run's index in that order names it in
// every shard, so `--shard K/N` (the runs whose index is K - 1 modulo N) and
// `sweep merge` agree on which run is which without talking to each other.
//
// The plan is what sweep.json records in each output folder: the scenarios
// (with a hash of their files, so that an edited scenario is not mixed with
// old results), the grid, the seeds and the shard.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lookout::experiments {

struct PlannedScenario {
  std::string name;                   // the scenario's name, unique in the sweep
  std::string file;                   // as given (not compared between shards)
  std::string hash;                   // FNV-1a of the scenario file and its map file
  std::vector<std::string> profiles;  // the profiles it runs with
};

struct PlannedAxis {
  std::string key;
  std::vector<std::string> values;
};

// One combination of grid values, one per axis in the axes' order.
using GridPoint = std::vector<std::pair<std::string, std::string>>;

struct RunKey {
  int index = 0;     // in the whole sweep, not the shard
  int scenario = 0;  // into SweepPlan::scenarios
  int point = 0;     // into SweepPlan::points()
  std::string profile;
  std::uint64_t seed = 0;
};

struct Shard {
  int index = 1;  // 1-based, K of K/N
  int count = 1;
  bool contains(int run_index) const { return run_index % count == index - 1; }
};

// "K/N" with 1 <= K <= N.
Shard parseShard(const std::string& text);

struct SweepPlan {
  std::vector<PlannedScenario> scenarios;
  std::vector<PlannedAxis> grid;
  std::vector<std::uint64_t> seeds;
  bool canonical = false;

  // Every combination of the axes' values, the first axis slowest; one empty
  // point when there is no grid.
  std::vector<GridPoint> points() const;
  // points()[index] without building the others (the last axis fastest).
  GridPoint point(int index) const;
  std::vector<RunKey> runs() const;
};

// "weight=2" style label of a point ("" with no grid): the last part of each
// key, then the value.
std::string pointLabel(const GridPoint& point);
// The run's folder under a sweep's output folder:
// runs/SCENARIO/PROFILE[/POINT]/seed-N, with the point's label made safe for
// a file name.
std::string runFolder(const SweepPlan& plan, const RunKey& run);

// sweep.json: the plan and the shard. Plans compare equal, for resuming and
// merging, when their text without the shard is equal.
std::string planJson(const SweepPlan& plan, const Shard& shard);
// Reads sweep.json back; errors name the file.
std::pair<SweepPlan, Shard> readPlanJson(const std::string& path);
bool samePlan(const SweepPlan& a, const SweepPlan& b);

// FNV-1a (64 bits) of a file's bytes, as 16 hex digits; "" when unreadable.
std::string fileHash(const std::string& path);

}  // namespace lookout::experiments
