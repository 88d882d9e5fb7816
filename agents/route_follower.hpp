#pragma once
// Route following: which waypoint a human heads for, when it has reached it,
// how long it waits there, and the velocity it would like to walk at (the
// "desired velocity" of the social force model), before any avoidance.

#include "lookout/agents/human.hpp"

namespace lookout::agents {

// Begins the route once the trigger has fired at `time`: the first leg starts
// where the human stands. A human with an empty route is finished at once.
void startRoute(const HumanConfig& human, double time, HumanState& state);
// The route's first leg from where the person stands, without touching the
// start time (startRoute, and a recorded person's hand-over to its route).
void beginRoute(const HumanConfig& human, HumanState& state);

// This step's progress along the route from the human's position: arrival
// (within arrival_radius, or passing the waypoint within pass_radius), the wait
// counting down by dt, departure once the wait is over (on arrival when there
// is no wait), then the next waypoint, the first again when looping, or the end.
void advanceRoute(const HumanConfig& human, double dt, HumanState& state);

// The velocity the human would like: towards its next waypoint at its
// preferred speed, braking to a stop at a waypoint with a wait or at the end of
// the route, and holding its place while it waits or once it has finished.
// Zero before the start.
Vec2 desiredVelocity(const HumanConfig& human, const HumanState& state);

}  // namespace lookout::agents
