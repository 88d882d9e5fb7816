// The optimizing profiles' switches.

#include "planner/teb_profile.hpp"

#include <stdexcept>

namespace lookout::planner {

std::vector<std::string> tebProfileNames() { return {"smb", "cohan", "cohan-invisible"}; }

TebProfile tebProfile(const std::string& name) {
  TebProfile profile;
  profile.name = name;
  if (name == "smb") {
    profile.human_obstacles = true;
  } else if (name == "cohan") {
    profile.human_aware = true;
  } else if (name == "cohan-invisible") {
    profile.human_aware = true;
    profile.invisible_humans = true;
    profile.modes = true;
  } else {
    throw std::invalid_argument("unknown optimizing profile '" + name + "'");
  }
  return profile;
}

}  // namespace lookout::planner
