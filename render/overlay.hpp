#pragma once
// The lines of a frame's HUD (hud_panel.hpp draws them): time, speed, mode,
// planner, and what was perceived.

#include <string>
#include <vector>

#include "lookout/render/scene_style.hpp"
#include "lookout/scenarios/step_record.hpp"

namespace lookout::render {

// The overlay's lines for one step, e.g. "t = 12.3 s".
std::vector<std::string> overlayLines(const scenarios::StepRecord& record, const std::string& planner);

}  // namespace lookout::render
