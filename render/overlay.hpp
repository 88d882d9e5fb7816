#pragma once
// The text overlay of a frame: time, speed, mode, planner (and what was
// perceived), on a translucent panel in the top-left corner, blended into the
// read-back image.

#include <string>
#include <vector>

#include "render/scene_style.hpp"
#include "render/text.hpp"
#include "scenarios/step_record.hpp"

namespace lookout::render {

// The overlay's lines for one step, e.g. "t = 12.3 s".
std::vector<std::string> overlayLines(const scenarios::StepRecord& record, const std::string& planner);

void drawOverlay(Image& image, Font& font, const std::vector<std::string>& lines, const SceneStyle& style);

}  // namespace lookout::render
