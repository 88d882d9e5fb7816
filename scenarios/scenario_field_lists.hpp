#pragma once
// The field lists of the scenario's own blocks (sim/field_list.hpp). The
// blocks of lower layers have theirs beside their structs
// (planner::tebConfigFields, sim::diffDriveLimitsFields, ...).

#include "lookout/scenarios/scenario.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::scenarios {

const sim::NameTable<CollisionRule>& collisionRuleNames();
const sim::NameTable<CameraMode>& cameraModeNames();

const sim::FieldListOf<SimulationSpec>& simulationFields();
const sim::FieldListOf<RenderSettings>& renderFields();
const sim::FieldListOf<Variation>& variationFields();
// The robot's scalar keys and limits; `sensors:` is read beside it.
const sim::FieldListOf<RobotSpec>& robotFields();
// The map's scalar keys; `file:` and `walls:` are read beside them.
const sim::FieldListOf<MapSpec>& mapFields();

}  // namespace lookout::scenarios
