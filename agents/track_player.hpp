#pragma once
// Replaying a recorded track in the crowd: the velocity that brings the body
// to the track's point at the end of the physics step (so that contacts with
// the robot and the others still happen in Box2D), and the switch to the
// social force model when the robot comes close.

#include "lookout/agents/human.hpp"

namespace lookout::agents {

// A person pushed off its track walks back to it at up to this speed (m/s)
// on top of the track's own velocity: a push by the robot is undone in a
// few tenths of a second, without a jump Box2D would turn into a blow.
constexpr double kTrackCatchUpSpeed = 1.0;

// Where the person stands until its trigger fires and starts playing from:
// the track at the file's time time_offset (its first point when the offset
// is at or before the first row).
Vec2 trackStart(const TrackConfig& track);

// Begins the replay once the trigger has fired at `time`.
void startTrack(double time, HumanState& state);

// Phase, active and finished from the track at episode time `time`.
void advanceTrack(const HumanConfig& human, double time, HumanState& state);

// The body's velocity for the step [time, time + dt]: the track's move over
// the step, plus the way back to the track (at most kTrackCatchUpSpeed).
Vec2 playbackVelocity(const HumanConfig& human, const HumanState& state, double time, double dt);

// Whether the replaying person hands over to the social force this step:
// switch_to_social_force.within > 0 and the robot's centre that close.
bool switchesToSocialForce(const HumanConfig& human, const HumanState& state, const Vec2& robot);

// Stops the replay at `time`: the rest of the track (its rows after the
// track time now, of this lap when looping) becomes the human's route, walked
// at its preferred speed and ending at the track's last point; `human` is
// the crowd's own copy of the config.
void switchToSocialForce(HumanConfig& human, double time, HumanState& state);

}  // namespace lookout::agents
