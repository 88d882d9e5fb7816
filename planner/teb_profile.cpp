// The optimizing profiles: what each one knows.

#include "planner/teb_profile.hpp"

#include <algorithm>
#include <stdexcept>

namespace lookout::planner {

bool TebProfile::knows(Knowledge k) const {
  return k == Knowledge::Band || std::find(knowledge.begin(), knowledge.end(), k) != knowledge.end();
}

const std::vector<TebProfile>& tebProfiles() {
  static const std::vector<TebProfile> profiles = {
      {"smb", {Knowledge::HumanObstacles}, false},
      {"cohan", {Knowledge::HumanAware}, false},
      {"cohan-invisible", {Knowledge::HumanAware, Knowledge::InvisibleHumans}, true},
  };
  return profiles;
}

std::vector<std::string> tebProfileNames() {
  std::vector<std::string> names;
  for (const TebProfile& profile : tebProfiles()) names.push_back(profile.name);
  return names;
}

TebProfile tebProfile(const std::string& name) {
  for (const TebProfile& profile : tebProfiles()) {
    if (profile.name == name) return profile;
  }
  throw std::invalid_argument("unknown optimizing profile '" + name + "'");
}

}  // namespace lookout::planner
