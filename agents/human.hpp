#pragma once
// A scripted human: a route of waypoints walked at a preferred speed, waits at
// waypoints, a route that ends or loops, and a start trigger; or a recorded
// person replaying a track (track.hpp) until the robot comes close.

#include <string>
#include <vector>

#include "lookout/agents/track.hpp"
#include "lookout/agents/triggers/start_trigger.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::agents {

using sim::Vec2;

struct Waypoint {
  Vec2 position = Vec2::Zero();
  double wait_s = 0.0;  // pause on arrival
};

// Helbing and Molnar's social force model; defaults from Helbing and Molnar
// (1995) and Moussaid et al. (2009), scaled for 0.3 m discs. Each field's
// rule, unit, source and meaning are in socialForceFields().
struct SocialForceParams {
  double relaxation_time = 0.5;   // s, tau
  double human_strength = 2.1;    // m/s^2, A for other humans
  double human_range = 0.3;       // m, B for other humans
  double robot_strength = 3.0;    // m/s^2, A for the robot
  double robot_range = 0.4;       // m, B for the robot
  double wall_strength = 25.0;    // m/s^2, A for walls
  double wall_range = 0.08;       // m, B for walls
  double anisotropy = 0.5;        // lambda, in [0, 1]
  double step_time = 1.0;         // s, Delta t
  double evasion = 0.5;           // sideways share of a disc's repulsion
  double max_speed_factor = 1.3;  // times the preferred speed
  double human_cutoff = 5.0;      // m: other humans farther than this push not at all (0: all push)
  double wall_cutoff = 1.5;       // m: walls farther than this push not at all (0: always push)
};

// The social-force keys (written flat in a human's `reaction:` block).
const sim::FieldListOf<SocialForceParams>& socialForceFields();

// How a human follows its route.
struct RouteParams {
  double arrival_radius = 0.1;     // m, a waypoint this close is reached
  double pass_radius = 0.5;        // m, passing a waypoint (crossing the line through it,
                                   // square to the leg) this close also reaches it
  double stop_deceleration = 1.0;  // m/s^2, braking before a waypoint where the human stops
};

// The scalar fields and the reaction are in humanFields() with their rules,
// units and meanings, the trigger's in its kind's list (agents/triggers/);
// the route is read by hand, the track by trackFields().
struct HumanConfig {
  std::string name;
  Vec2 start = Vec2::Zero();     // for a track, its first point
  double radius = 0.3;           // m
  double preferred_speed = 1.3;  // m/s
  std::vector<Waypoint> route;   // walked in order after the start
  bool loop = false;             // after the last waypoint, back to the first
  StartTrigger trigger;          // `immediately` unless set
  double field_of_view = sim::kPi;  // rad, full angle
  double sight_range = 20.0;        // m
  SocialForceParams social;
  RouteParams route_params;
  TrackConfig track;             // empty: the route; else replayed from the trigger on
};

// The keys of `reaction:`: field_of_view_deg, sight_range and the social
// force's keys, flat.
const sim::FieldListOf<HumanConfig>& humanReactionFields();
// The keys of one `humans:` item that the list describes: name, start,
// radius, speed, loop and the reaction block (not route or trigger).
const sim::FieldListOf<HumanConfig>& humanFields();

struct HumanState {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double yaw = 0.0;          // heading, along the last non-zero velocity
  bool started = false;      // the trigger has fired
  bool active = false;       // started, and walking or waiting on its route (not finished),
                             // or replaying a track between its first and last rows
  bool replaying = false;    // started on a track and not yet switched to the social force
  bool finished = false;     // reached the end of a non-looping route
  bool sees_robot = false;   // line of sight and field of view, this step
  double start_time = -1.0;  // s, when the trigger fired
  int next_waypoint = 0;     // the waypoint walked to, or waited at
  double wait_left = 0.0;    // s, > 0 while waiting at next_waypoint
  Vec2 leg_start = Vec2::Zero();  // where the current leg began (the start, or the last waypoint left)
};

}  // namespace lookout::agents
