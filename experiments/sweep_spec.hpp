#pragma once
// What a sweep runs: scenarios x planner profiles x parameter grid points x
// seeds, given on the command line or in a sweep file:
//
//   # sweep.yaml (paths relative to this file)
//   scenarios: [../scenarios/library/corridor.yaml]
//   planners: [smb, cohan, cohan-invisible]   # absent: each scenario's own profile
//   seeds: 1-20                               # or [1, 2, 7], or "1-5,9"
//   grid:                                     # optional; every combination is a point
//     planner.teb.invisible_human.weight: [0, 2, 10]
//   canonical: false                          # true: no variation drawn from the seed
//
// Parsing checks the spec's own rules (seeds, names, grid syntax); the
// scenarios and the grid values are checked when the sweep loads them.

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::experiments {

// One swept key and its values (YAML text, set with scenarios::Override).
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
  std::string file;  // where it was written, for errors ("--grid" on the command line)
  int line = 0;
};

struct SweepSpec {
  std::vector<std::string> scenarios;   // scenario files
  std::vector<std::string> profiles;    // empty: each scenario's own
  std::vector<std::uint64_t> seeds;
  std::vector<GridAxis> grid;
  bool canonical = false;
};

// "1-20", "3", "1,2,5", "1-5,9": ascending or not, no repeats. Errors name `where`.
std::vector<std::uint64_t> parseSeeds(const std::string& text, const std::string& where);
// "KEY=V1,V2,..." (values split at top-level commas, so "k=[1,2],[3,4]" has two).
GridAxis parseGridAxis(const std::string& text);
// "a,b,c" into names; empty items are an error naming `where`.
std::vector<std::string> parseList(const std::string& text, const std::string& where);

// Reads a sweep file (errors name the file, line and key).
SweepSpec readSweepFile(const std::string& path);

// Checks what holds for any sweep: at least one scenario and seed, no
// repeated scenario, profile, seed or grid key, every profile known.
void checkSpec(const SweepSpec& spec, const std::string& where);

}  // namespace lookout::experiments
