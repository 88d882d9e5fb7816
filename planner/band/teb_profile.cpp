// The optimizing profiles: what each one knows.

#include "lookout/planner/band/teb_profile.hpp"

#include <algorithm>

#include "lookout/sim/programmer_error.hpp"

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

TebProfile tebProfile(const std::string& name) {
  const std::vector<TebProfile>& profiles = tebProfiles();
  const auto found =
      std::find_if(profiles.begin(), profiles.end(), [&](const TebProfile& p) { return p.name == name; });
  LOOKOUT_CHECK(found != profiles.end(), "no optimizing profile is named '" + name + "' (teb_profile.cpp)");
  return *found;
}

}  // namespace lookout::planner
