#pragma once
// The three optimizing profiles of the paper's comparison (section IV-D) as
// switches over one set of cost terms: they share every weight and differ only
// in what they know about humans.
//   smb:             visible humans are obstacles at their current position,
//                    as a lidar costmap shows them (Simple Move Base).
//   cohan:           the human-aware terms on the visible humans' predictions.
//   cohan-invisible: cohan plus the invisible-human cost and the modes.

#include <string>
#include <vector>

namespace lookout::planner {

struct TebProfile {
  std::string name = "cohan-invisible";
  bool human_obstacles = false;   // visible humans as plain obstacles
  bool human_aware = false;       // safety, time to collision, directional, visibility
  bool invisible_humans = false;  // the invisible-human cost
  bool modes = false;             // Pass Through and Approaching Goal
};

// The names tebProfile() knows, in the order the help lists them.
std::vector<std::string> tebProfileNames();

// Throws std::invalid_argument for a name not in tebProfileNames().
TebProfile tebProfile(const std::string& name);

}  // namespace lookout::planner
