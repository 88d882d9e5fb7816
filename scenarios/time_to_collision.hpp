#pragma once
// Time to collision of two discs under constant-velocity prediction: each
// centre keeps its velocity, and the collision is the first moment the
// centres are the sum of the radii apart. The convention of the social
// navigation literature (SocNavBench, CoHAN's time-to-collision cost), with
// the radii of both bodies (SocNavBench's code subtracts only the robot's).

#include "lookout/scenarios/step_record.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::scenarios {

// Seconds until the discs (a, radius ra, velocity va) and (b, rb, vb) touch;
// 0 when they overlap or touch already; infinity when they never will (apart
// and not closing, or closing along a line that misses).
double timeToCollision(const sim::Vec2& a, const sim::Vec2& va, double ra, const sim::Vec2& b,
                       const sim::Vec2& vb, double rb);

// The robot's time to collision with human i of a recorded step: the robot's
// velocity is its measured speed along its heading.
double timeToCollision(const StepRecord& record, size_t human);
// The least over the humans of the step; infinity without humans.
double minTimeToCollision(const StepRecord& record);

}  // namespace lookout::scenarios
