// The field lists of the scenario's own blocks: the clock, the render
// settings, the variation drawn from the seed, the robot's and the map's
// scalar keys. The readers in *_fields.cpp read the rest (lists, unions).

#include "lookout/scenarios/scenario_field_lists.hpp"

namespace lookout::scenarios {

using sim::FieldListOf;
using sim::FieldSource;
using sim::aboveUpTo;
using sim::between;
using sim::nonNegative;
using sim::positive;

const sim::NameTable<CollisionRule>& collisionRuleNames() {
  static const sim::NameTable<CollisionRule> table = {{CollisionRule::Never, "never"},
                                                      {CollisionRule::Human, "human"},
                                                      {CollisionRule::Static, "static"},
                                                      {CollisionRule::Any, "any"}};
  return table;
}

const sim::NameTable<CameraMode>& cameraModeNames() {
  static const sim::NameTable<CameraMode> table = {{CameraMode::Fit, "fit"}, {CameraMode::Follow, "follow"}};
  return table;
}

const char* collisionRuleName(CollisionRule rule) { return collisionRuleNames().name(rule); }
const char* cameraModeName(CameraMode mode) { return cameraModeNames().name(mode); }

const FieldListOf<SimulationSpec>& simulationFields() {
  using S = SimulationSpec;
  static const FieldListOf<S> list = [] {
    FieldListOf<S> l("The clock, the seed, and when an episode ends.");
    l.number("time_step", &S::time_step, between(1e-4, 0.1)).unitIs("s").means("physics time step");
    l.number("control_rate", &S::control_rate, between(0.5, 100.0)).unitIs("Hz")
        .means("sensing, planning and recording").from(FieldSource::Paper, "8 to 10 Hz");
    l.number("time_limit", &S::time_limit, between(0.1, 86400.0)).unitIs("s")
        .means("simulated time after which the episode ends");
    l.seed("seed", &S::seed).means("the episode's one random generator (--seed overrides it)");
    l.choice("end_on_collision", &S::end_on_collision, collisionRuleNames())
        .means("which contact ends the episode");
    l.relation("control_rate", "the control period must be at least one physics time step",
               [](const S& s) { return s.control_rate * s.time_step <= 1.0; });
    // 10^7 physics steps run in about an hour; a day at the finest step would not end.
    l.relation("time_limit", "must be at most 10000000 physics steps (time_limit / time_step)",
               [](const S& s) { return s.time_limit / s.time_step <= 1e7; });
    return l;
  }();
  return list;
}

const FieldListOf<RenderSettings>& renderFields() {
  using R = RenderSettings;
  static const FieldListOf<R> list = [] {
    FieldListOf<R> l("How a run is drawn to frames and video.");
    l.integer("width", &R::width, between(16, 8192)).unitIs("px").means("image width, even");
    l.integer("height", &R::height, between(16, 8192)).unitIs("px").means("image height, even");
    l.number("fps", &R::fps, between(0.5, 240.0)).unitIs("1/s").means("frames per simulated second");
    l.choice("camera", &R::camera, cameraModeNames()).means("fit: the whole map; follow: centred on the robot");
    l.number("follow_extent", &R::follow_extent, aboveUpTo(0.0, 1000.0)).unitIs("m").means("shown across the image when following");
    l.integer("samples", &R::samples, between(1, 8)).means("multisampling factor (supersampling without MSAA)");
    l.relation("width", "must be even (H.264 in yuv420p needs even sizes)", [](const R& r) { return r.width % 2 == 0; });
    l.relation("height", "must be even (H.264 in yuv420p needs even sizes)",
               [](const R& r) { return r.height % 2 == 0; });
    return l;
  }();
  return list;
}

const FieldListOf<RobotVariation>& robotVariationFields() {
  using V = RobotVariation;
  static const FieldListOf<V> list = [] {
    FieldListOf<V> l("How the robot's start varies with the seed.");
    l.number("start_radius", &V::start_radius, between(0.0, 5.0)).unitIs("m").means("a disc around robot.start");
    l.angle("start_yaw_deg", &V::start_yaw, between(0.0, 180.0)).unitIs("deg")
        .means("half-width around robot.start's yaw");
    return l;
  }();
  return list;
}

const FieldListOf<HumanVariation>& humanVariationFields() {
  using V = HumanVariation;
  static const FieldListOf<V> list = [] {
    FieldListOf<V> l("How each human varies with the seed (half-widths of uniform draws).");
    l.number("start_radius", &V::start_radius, between(0.0, 5.0)).unitIs("m")
        .means("a disc around each human's start, redrawn until clear of walls (a recorded person's track is "
               "not moved)");
    l.number("speed", &V::speed, between(0.0, 2.0)).unitIs("m/s").means("around each human's speed");
    l.number("trigger_distance", &V::trigger_distance, between(0.0, 10.0)).unitIs("m")
        .means("robot_within's distance, and robot_crosses's line moved along its normal");
    l.number("trigger_time", &V::trigger_time, between(0.0, 600.0)).unitIs("s")
        .means("at_time's time; a recorded person's track is also played that much later");
    l.number("relaxation_time", &V::relaxation_time, between(0.0, 5.0)).unitIs("s").means("the social force's tau");
    l.number("robot_strength", &V::robot_strength, between(0.0, 50.0)).unitIs("m/s^2")
        .means("the robot's repulsion A");
    l.angle("field_of_view_deg", &V::field_of_view, between(0.0, 180.0)).unitIs("deg")
        .means("the full field-of-view angle");
    return l;
  }();
  return list;
}

const FieldListOf<SensorVariation>& sensorVariationFields() {
  using V = SensorVariation;
  static const FieldListOf<V> list = [] {
    FieldListOf<V> l("Sensor noise drawn for the run (unset: the scenario's own value).");
    l.optionalNumber("lidar_range_noise_stddev", &V::lidar_range_noise_stddev, between(0.0, 1.0)).unitIs("m")
        .means("the lidar's range noise, drawn from 0 to this");
    l.optionalNumber("lidar_dropout_probability", &V::lidar_dropout_probability, between(0.0, 1.0))
        .means("the lidar's dropout, drawn from 0 to this");
    l.optionalNumber("tracker_position_noise_stddev", &V::tracker_position_noise_stddev, between(0.0, 1.0))
        .unitIs("m").means("the tracker's position noise, drawn from 0 to this");
    return l;
  }();
  return list;
}

const FieldListOf<Variation>& variationFields() {
  static const FieldListOf<Variation> list = [] {
    FieldListOf<Variation> l("How the runs vary with the seed, or `variation: none`.");
    l.block("robot", &Variation::robot, robotVariationFields());
    l.block("humans", &Variation::humans, humanVariationFields());
    l.block("sensors", &Variation::sensors, sensorVariationFields());
    return l;
  }();
  return list;
}

const FieldListOf<RobotSpec>& robotFields() {
  using R = RobotSpec;
  static const FieldListOf<R> list = [] {
    FieldListOf<R> l("The robot: start, goal, footprint, limits; its sensors under `sensors:`.");
    l.pose("start", &R::start, true).unitIs("m, rad").means("start pose, required");
    l.pose("goal", &R::goal, true).unitIs("m, rad").means("goal pose, required");
    l.number("goal_tolerance", &R::goal_tolerance, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("the episode ends with success when the centre is this close to the goal");
    l.number("radius", &R::radius, between(0.05, 5.0)).unitIs("m").means("circular footprint")
        .from(FieldSource::Paper, "the PR2's 0.34 m");
    l.block("limits", &R::limits, sim::diffDriveLimitsFields());
    return l;
  }();
  return list;
}

const FieldListOf<MapSpec>& mapFields() {
  using M = MapSpec;
  static const FieldListOf<M> list = [] {
    FieldListOf<M> l("The static map: a ROS map file, walls written in the scenario, or both.");
    l.number("resolution", &M::resolution, between(1e-4, 10.0)).unitIs("m")
        .means("cell size of the grid the walls are drawn on (walls only)");
    l.number("margin", &M::margin, between(0.0, 100.0)).unitIs("m").means("free border around the walls (walls only)");
    return l;
  }();
  return list;
}

}  // namespace lookout::scenarios
