#pragma once
// A recorded control step as text for a person reading a run step by step
// (`lookout inspect`): the robot, its command and mode, the local plan and
// its cost per term, the people as the planner saw them and as they were,
// the invisible humans and the passage. And the same as CSV rows, one per
// step, a column per cost term.

#include <string>
#include <vector>

#include "lookout/scenarios/step_record.hpp"

namespace lookout::scenarios {

struct StepTextOptions {
  bool band = false;  // every pose of the local plan, one line each
};

// Several lines, each ending in '\n'. Numbers in fixed point: positions and
// speeds to 3 decimals, times and costs to 2.
std::string stepText(const StepRecord& record, const StepTextOptions& options = {});

// CSV: the header for steps whose planner reports these cost terms (in that
// order), and one step's row under it (a term the step does not report is
// left empty).
std::string stepCsvHeader(const std::vector<std::string>& cost_terms);
std::string stepCsvRow(const StepRecord& record, const std::vector<std::string>& cost_terms);

}  // namespace lookout::scenarios
