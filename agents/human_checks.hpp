#pragma once
// Checks of a human's configuration, a last guard behind the scenario loader
// (which reports the file and line): a value the model cannot use, or a start
// or waypoint where the human's disc would overlap a wall.

#include "lookout/agents/human.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::agents {

// Throws sim::ConfigError (field "humans[index].KEY", KEY as the file writes
// it: "radius", "reaction.field_of_view_deg", "trigger.at_time") for a value
// that humanFields() or the trigger kind's list refuses; sim::InputError (no
// file or line; key "humans[index].FIELD") for a route or route-following
// value the model cannot use, or when
// the start or a waypoint has a clearance under the human's radius in `field`.
void checkHuman(const HumanConfig& human, int index, const sim::DistanceField& field);

}  // namespace lookout::agents
