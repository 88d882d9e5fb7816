#pragma once
// The three optimizing profiles of the paper's comparison (section IV-D): one
// band planner, one set of weights, and what each profile knows about the
// world, which decides the cost terms it optimizes (each term of the registry,
// cost_term_registry.hpp, needs one kind of knowledge).
//   smb:             visible humans are obstacles at their current position,
//                    as a lidar costmap shows them (Simple Move Base).
//   cohan:           the human-aware terms on the visible humans' predictions.
//   cohan-invisible: cohan plus the invisible-human cost and the modes.

#include <string>
#include <vector>

namespace lookout::planner {

// What a cost term needs to know, and so what a profile must know to optimize it.
enum class Knowledge {
  Band,             // the band itself, the robot's limits, the static map, the global path: every profile
  HumanObstacles,   // visible humans as plain obstacles where they stand now
  HumanAware,       // visible humans' predicted motion (CoHAN's safety, time to collision, directional, visibility)
  InvisibleHumans,  // the places a human may step out from unseen
};

struct TebProfile {
  std::string name;
  std::vector<Knowledge> knowledge;  // besides Band, which every profile has
  bool modes = false;                // Pass Through and Approaching Goal

  bool knows(Knowledge k) const;
};

// The optimizing profiles, one line each (teb_profile.cpp): what each knows.
// The planner-profile table (profiles.cpp) names and describes them.
const std::vector<TebProfile>& tebProfiles();

// The optimizing profile of that name; a name not in tebProfiles() is a
// programmer's error (sim::ProgrammerError): the two tables disagree.
TebProfile tebProfile(const std::string& name);

}  // namespace lookout::planner
