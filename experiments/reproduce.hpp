#pragma once
// `lookout reproduce`: the paper's three tables from one command, each figure
// beside the paper's, into OUT/REPORT.md.
//
// - Table I (invisible humans): eval detection on the repository's own
//   building maps (scenarios/maps/office, ward) and generated mazes of every
//   style, with the paper's placement (gap_line) and Lookout's
//   (nearest_hidden); the paper: 76.85 % accuracy, 89.16 % with overlaps.
// - Table II (passages): eval passages on the same maps, with the paper's
//   rule and the corners rule; the paper: 62.5 %.
// - Table III (the sudden emergence, the corridor sweep): mean minimum
//   human-robot distance of smb, cohan and cohan-invisible on
//   scenarios/library/corridor.yaml; the paper: 0.584, 0.922, 1.247 m.
//
// Each part writes its own folder (table1_gap_line/, table1_nearest_hidden/,
// table2_paper/, table2_corners/, table3/) exactly as the command the report
// names would, the failure pictures included; nothing outside the repository
// is read.

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::experiments {

struct ReproduceBudget {
  std::string name;
  int poses = 0;            // per map
  int mazes_per_style = 0;  // the paper: 100 random mazes (25 of each of the 4 styles)
  int maze_size = 6;
  std::string seeds;        // Table III's
  int pictures = 0;         // failure pictures per eval
};

// "small" (CI: a few poses, one maze a style, two seeds) or "full" (the
// paper's scale). Nothing for another name.
const ReproduceBudget* reproduceBudget(const std::string& name);

struct ReproduceOptions {
  std::string repo = ".";  // the checkout: holds scenarios/maps and scenarios/library
  std::string out;
  ReproduceBudget budget;
  std::uint64_t seed = 1;  // of the poses and the mazes
  int jobs = 1;
};

struct ReproduceFigure {
  std::string table;  // "I", "II", "III"
  std::string what;
  double paper = 0.0;
  double lookout = 0.0;
};

// Runs the three tables and writes OUT/REPORT.md; returns the figures in the
// report's order. Throws sim::InputError (naming the file and "--repo") when
// the repository's maps or corridor scenario are missing, before anything is
// written.
std::vector<ReproduceFigure> reproduce(const ReproduceOptions& options);

}  // namespace lookout::experiments
