// Text overlay (see overlay.hpp).

#include "render/overlay.hpp"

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

void drawOverlay(Image& image, Font& font, const std::vector<std::string>& lines, const SceneStyle& style) {
  if (lines.empty()) return;
  const int size = std::max(style.min_text_px, static_cast<int>(std::lround(image.height * style.text_size_fraction)));
  const int line_height = static_cast<int>(std::lround(size * 1.3));
  const int pad = std::max(3, size / 2);
  int width = 0;
  for (const auto& line : lines) width = std::max(width, font.measure(line, size).width);
  const int height = line_height * static_cast<int>(lines.size());
  fillRect(image, 0, 0, width + 2 * pad, height + pad + pad / 2, style.panel);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double baseline = pad + size + static_cast<double>(i) * line_height - 0.15 * size;
    font.draw(image, pad, baseline, lines[i], size, style.text);
  }
}

}  // namespace lookout::render
