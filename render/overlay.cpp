// Text overlay (see overlay.hpp).

#include "lookout/render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookout::render {

std::vector<std::string> overlayLines(const scenarios::StepRecord& record, const std::string& planner) {
  char buffer[128];
  std::vector<std::string> lines;
  std::snprintf(buffer, sizeof buffer, "t = %.1f s", record.time);
  lines.emplace_back(buffer);
  std::snprintf(buffer, sizeof buffer, "v = %.2f m/s   \u03c9 = %.2f rad/s", record.twist.v, record.twist.w);
  lines.emplace_back(buffer);
  lines.push_back(std::string("mode: ") + planner::plannerModeName(record.mode) + (record.planner_ok ? "" : " (planner failed)"));
  lines.push_back("planner: " + planner);
  const auto& p = record.perception;
  if (!p.invisible_humans.empty() || p.passage.kind != perception::PassageKind::None) {
    std::snprintf(buffer, sizeof buffer, "invisible humans: %zu", p.invisible_humans.size());
    std::string line = buffer;
    switch (p.passage.kind) {
      case perception::PassageKind::Door: line += "   passage: door"; break;
      case perception::PassageKind::Pillar: line += "   passage: pillar"; break;
      case perception::PassageKind::Wall: line += "   passage: wall"; break;
      case perception::PassageKind::None: break;
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace lookout::render
