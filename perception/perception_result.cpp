// The few behaviours of the perception result: where a ray ends, a passage's
// name for logs and JSON, and how many humans are in sight.

#include "lookout/perception/perception_result.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::perception {

Vec2 Scan::endPoint(int i) const {
  const double a = sensor_pose.yaw + angle(i);
  return sensor_pose.position() + ranges[i] * Vec2(std::cos(a), std::sin(a));
}

const char* passageName(PassageKind kind) {
  switch (kind) {
    case PassageKind::None: return "none";
    case PassageKind::Door: return "door";
    case PassageKind::Pillar: return "pillar";
    case PassageKind::Wall: return "wall";
  }
  return "none";
}

int PerceptionResult::visibleCount() const {
  return static_cast<int>(std::count_if(humans.begin(), humans.end(),
                                        [](const TrackedHuman& h) { return h.visible; }));
}

}  // namespace lookout::perception
