// The scenario loader: defaults, and each class of bad input gives an
// InputError naming the file, the line and the key.

#include "lookout/scenarios/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario_file_fixture.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_text.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::validScenario;

// Replaces the first occurrence of `from` in the valid scenario by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = validScenario();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Loads `text` (and places it on its map) expecting an InputError.
sim::InputError loadError(const TempDir& dir, const std::string& text) {
  const std::string file = dir.write("bad.yaml", text);
  try {
    const Scenario scenario = loadScenario(file);
    const StaticMap map = buildStaticMap(scenario);
    validatePlacement(scenario, sim::DistanceField(map.grid));
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), file);
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return sim::InputError("", 0, "", "");
}

TEST(ScenarioLoader, ValidFileGetsDefaults) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("room.yaml", validScenario()));
  EXPECT_EQ(s.name, "room");
  EXPECT_EQ(s.map.walls.boxes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.robot.start.x, 0.8);
  EXPECT_DOUBLE_EQ(s.robot.goal.y, 1.5);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.34);          // the paper's PR2
  EXPECT_DOUBLE_EQ(s.robot.limits.max_forward, 0.7);
  ASSERT_EQ(s.humans.size(), 1u);
  EXPECT_DOUBLE_EQ(s.humans[0].radius, 0.3);       // default human radius
  EXPECT_DOUBLE_EQ(s.humans[0].preferred_speed, 1.3);
  EXPECT_EQ(s.humans[0].trigger.name(), "immediately");
  EXPECT_DOUBLE_EQ(s.simulation.control_rate, 10.0);
  EXPECT_EQ(s.planner.params.profile, "simple");
  // line numbers kept for placement errors: "  start: [0.8, 1.5, 0]" is line 10
  EXPECT_EQ(s.lines.robot_start, 10);
  EXPECT_EQ(s.lines.human_start[0], 14);
}

TEST(ScenarioLoader, UnknownKeyNamesLineAndKey) {
  TempDir dir;
  // "  radios: 0.3" is inserted as line 12, under robot: (the valid file: 1 name, 2-8 map,
  // 9 robot, 10 start, 11 goal, 12 humans, 13 name, 14 start, 15 route)
  const auto e = loadError(dir, edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  radios: 0.3\n"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "robot.radios");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
}

TEST(ScenarioLoader, CameraIsOneOfItsNames) {
  // The valid file has 15 lines; render: is line 16, its camera line 17.
  TempDir dir;
  const auto e = loadError(dir, validScenario() + "render:\n  camera: orbit\n");
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "render.camera");
  const Scenario follow = loadScenario(dir.write("follow.yaml", validScenario() + "render: {camera: follow}\n"));
  EXPECT_EQ(follow.render.camera, CameraMode::Follow);
  EXPECT_EQ(loadScenario(dir.write("fit.yaml", validScenario())).render.camera, CameraMode::Fit);
}

TEST(ScenarioLoader, WrongTypeNamesLineAndKey) {
  TempDir dir;
  const auto e = loadError(dir, edited("goal: [3.2, 1.5]", "goal: [3.2, north]"));
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.key(), "robot.goal");
  EXPECT_NE(e.rule().find("expected a number"), std::string::npos);
}

TEST(ScenarioLoader, ValueOutOfRangeNamesLineAndKey) {
  TempDir dir;
  std::string text = validScenario() + "simulation:\n  control_rate: 1000\n";
  const auto e = loadError(dir, text);
  EXPECT_EQ(e.line(), 17);  // the file has 15 lines, then "simulation:" and this one
  EXPECT_EQ(e.key(), "simulation.control_rate");
  EXPECT_NE(e.rule().find("between 0.5 and 100"), std::string::npos);
}

TEST(ScenarioLoader, NegativeRadiusIsRejected) {
  TempDir dir;
  const auto e = loadError(dir, edited("    start: [2.0, 0.6]\n", "    start: [2.0, 0.6]\n    radius: -1\n"));
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "humans[0].radius");
}

TEST(ScenarioLoader, MissingMapFileIsAnError) {
  TempDir dir;
  const auto e = loadError(dir, edited("  resolution: 0.05\n", "  file: nowhere.yaml\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "map.file");
  EXPECT_NE(e.rule().find("no such map file"), std::string::npos);
}

TEST(ScenarioLoader, MissingScenarioFileIsAnError) {
  try {
    loadScenario("/nonexistent/scenario.yaml");
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(e.rule().find("no such scenario file"), std::string::npos);
  }
}

TEST(ScenarioLoader, RobotStartInsideWallIsAnError) {
  TempDir dir;
  // (0.1, 1.5) is 0.1 m from the left wall's face at x = 0: less than the 0.34 m radius.
  const auto e = loadError(dir, edited("start: [0.8, 1.5, 0]", "start: [0.1, 1.5, 0]"));
  EXPECT_EQ(e.line(), 10);
  EXPECT_EQ(e.key(), "robot.start");
  EXPECT_NE(e.rule().find("inside a wall"), std::string::npos);
}

TEST(ScenarioLoader, HumanStartInsideWallIsAnError) {
  TempDir dir;
  // y = 3.0 lies inside the top wall (y from 3.0 to 3.2).
  const auto e = loadError(dir, edited("start: [2.0, 0.6]", "start: [2.0, 3.05]"));
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.key(), "humans[0].start");
}

TEST(ScenarioLoader, WaypointInsideWallIsAnError) {
  TempDir dir;
  const auto e = loadError(dir, edited("route: [[2.0, 2.4]]", "route: [[2.0, 2.4], [4.2, 1.0]]"));
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "humans[0].route[1]");
}

TEST(ScenarioLoader, BrokenYamlNamesTheLine) {
  TempDir dir;
  const auto e = loadError(dir, edited("  goal: [3.2, 1.5]", "  goal: [3.2, 1.5"));
  EXPECT_GE(e.line(), 11);
  EXPECT_NE(e.rule().find("not valid YAML"), std::string::npos);
}

TEST(ScenarioLoader, UnknownTriggerAndWallKinds) {
  TempDir dir;
  auto e = loadError(dir, edited("    route: [[2.0, 2.4]]\n", "    route: [[2.0, 2.4]]\n    trigger: {at_dawn: 1}\n"));
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "humans[0].trigger.at_dawn");
  e = loadError(dir, edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - circle: {center: [2, 1]}"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "map.walls[0].circle");
  // A 4 mm box: its corners are closer than the world's 1 cm, so it would
  // have no shape; refused at its own line.
  e = loadError(dir, edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}", "    - box: {center: [2, 1], size: [0.004, 0.004]}"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "map.walls[0].box");
  EXPECT_NE(e.rule().find("smaller than 1 cm"), std::string::npos) << e.what();
}

TEST(ScenarioLoader, PlannerAndPerceptionBlocksAreRead) {
  TempDir dir;
  const std::string text = validScenario() +
                           "planner:\n"                                      // line 16
                           "  profile: cohan-invisible\n"                    // 17
                           "  teb:\n"                                        // 18
                           "    invisible_human: {human_speed: 1.3}\n"       // 19
                           "    modes: {pass_through_speed: 0.2}\n"          // 20
                           "perception:\n"                                   // 21
                           "  passages: {wall_max_distance: 2.0}\n";         // 22
  const Scenario s = loadScenario(dir.write("planner.yaml", text));
  EXPECT_EQ(s.planner.params.profile, "cohan-invisible");
  EXPECT_DOUBLE_EQ(s.planner.params.teb.invisible_human.human_speed, 1.3);  // the paper's V
  EXPECT_DOUBLE_EQ(s.planner.params.teb.modes.pass_through_speed, 0.2);     // the code's cap
  EXPECT_DOUBLE_EQ(s.robot.perception.passage.wall_max_distance, 2.0);
  // An unknown term's key, on line 19.
  std::string bad = text;
  bad.replace(bad.find("human_speed"), 11, "human_sped");
  const auto e = loadError(dir, bad);
  EXPECT_EQ(e.line(), 19);
  EXPECT_EQ(e.key(), "planner.teb.invisible_human.human_sped");
  // An unknown profile.
  std::string unknown = text;
  unknown.replace(unknown.find("cohan-invisible"), 15, "teleport");
  const auto p = loadError(dir, unknown);
  EXPECT_EQ(p.line(), 17);
  EXPECT_NE(p.rule().find("known: simple, smb, cohan, cohan-invisible"), std::string::npos) << p.rule();
}

TEST(ScenarioLoader, BandRulesAcrossKeysPointAtTheKeysLine) {
  // dt_min must stay under dt_ref - dt_hysteresis (0.3 - 0.1 by default): a
  // rule between two keys, checked after reading, still reported at the line
  // of the key that sets it; an unknown algorithm at its own line too.
  TempDir dir;
  const std::string text = validScenario() +
                           "planner:\n"               // line 16
                           "  profile: cohan\n"       // 17
                           "  teb:\n"                 // 18
                           "    band:\n"              // 19
                           "      dt_ref: 0.3\n"      // 20
                           "      dt_min: 0.25\n"     // 21
                           "    optimizer:\n"         // 22
                           "      algorithm: lbfgs\n";  // 23
  const auto e = loadError(dir, text);
  EXPECT_EQ(e.line(), 21);
  EXPECT_EQ(e.key(), "planner.teb.band.dt_min");
  EXPECT_EQ(e.rule(), "must be less than dt_ref - dt_hysteresis");

  std::string bad = text;
  bad.replace(bad.find("0.25"), 4, "0.1");
  bad.replace(bad.find("algorithm: lbfgs"), 16, "algorithm: newton");
  const auto a = loadError(dir, bad);
  EXPECT_EQ(a.line(), 23);
  EXPECT_EQ(a.key(), "planner.teb.optimizer.algorithm");
  EXPECT_NE(a.rule().find("unknown 'newton' (known: lbfgs,"), std::string::npos) << a.rule();
}

TEST(ScenarioLoader, PerceptionValuesAreRefusedAtTheirLine) {
  // The sensors and perception blocks are read from the perception layer's
  // field lists: the file, the line and the dotted key, the list's rule.
  TempDir dir;
  auto e = loadError(dir, edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  sensors:\n    lidar: {rays: 0}\n"));
  EXPECT_EQ(e.line(), 13);
  EXPECT_EQ(e.key(), "robot.sensors.lidar.rays");
  EXPECT_EQ(e.rule(), "must be between 1 and 100000, got 0");
  e = loadError(dir, edited("  goal: [3.2, 1.5]\n",
                            "  goal: [3.2, 1.5]\n  sensors:\n    map_scan:\n      fov_deg: 400\n"));
  EXPECT_EQ(e.line(), 14);
  EXPECT_EQ(e.key(), "robot.sensors.map_scan.fov_deg");
  EXPECT_EQ(e.rule(), "must be in (0, 360], got 400");
  e = loadError(dir, validScenario() + "perception:\n  tracker:\n    velocity_smoothing: 0\n");
  EXPECT_EQ(e.line(), 18);  // the file has 15 lines, then perception: and tracker:
  EXPECT_EQ(e.key(), "perception.tracker.velocity_smoothing");
  EXPECT_EQ(e.rule(), "must be in (0, 1], got 0");
  // A rule between two keys, at the line of the key that sets it.
  e = loadError(dir, validScenario() + "perception:\n  passages:\n    max_base: 2.5\n    min_base: 2.6\n");
  EXPECT_EQ(e.line(), 19);
  EXPECT_EQ(e.key(), "perception.passages.min_base");
  EXPECT_EQ(e.rule(), "must not exceed max_base");
  e = loadError(dir, validScenario() + "perception:\n  invisible_humans: {front_half_angel_deg: 80}\n");
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "perception.invisible_humans.front_half_angel_deg");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos);

  // .inf is the default of wall_max_distance (no limit), so a file may write it.
  const Scenario s = loadScenario(dir.write("inf.yaml", validScenario() +
                                                            "perception:\n"
                                                            "  passages: {wall_max_distance: .inf}\n"
                                                            "  tracker: {forget_time: 0}\n"));
  EXPECT_TRUE(std::isinf(s.robot.perception.passage.wall_max_distance));
  EXPECT_EQ(s.robot.perception.tracker.forget_time, 0.0);
  e = loadError(dir, validScenario() + "perception:\n  passages: {wall_max_distance: 0}\n");
  EXPECT_EQ(e.key(), "perception.passages.wall_max_distance");
  EXPECT_EQ(e.rule(), "must be in (0, inf], got 0");
}

TEST(ScenarioLoader, ReactionValuesAreRefusedAtTheirLine) {
  // reaction: holds the human's field of view and sight range and, flat
  // beside them, the social force's keys: one field list for both.
  TempDir dir;
  const std::string route = "    route: [[2.0, 2.4]]\n";
  auto e = loadError(dir, edited(route, route + "    reaction:\n      sight_range: 8\n      anisotropy: 1.5\n"));
  EXPECT_EQ(e.line(), 18);
  EXPECT_EQ(e.key(), "humans[0].reaction.anisotropy");
  EXPECT_EQ(e.rule(), "must be between 0 and 1, got 1.5");
  e = loadError(dir, edited(route, route + "    reaction: {field_of_view_deg: 0}\n"));
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "humans[0].reaction.field_of_view_deg");
  EXPECT_EQ(e.rule(), "must be in (0, 360], got 0");
  e = loadError(dir, edited(route, route + "    reaction: {max_speed_factor: 0.9}\n"));
  EXPECT_EQ(e.key(), "humans[0].reaction.max_speed_factor");
  e = loadError(dir, edited(route, route + "    reaction: {wall_strenght: 20}\n"));
  EXPECT_EQ(e.key(), "humans[0].reaction.wall_strenght");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos);
  e = loadError(dir, edited(route, route + "    speed: 5.5\n"));
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "humans[0].speed");

  const Scenario s = loadScenario(dir.write(
      "reaction.yaml",
      edited(route, route + "    loop: false\n"
                            "    reaction: {field_of_view_deg: 90, step_time: 0, wall_range: 0.1}\n")));
  const agents::HumanConfig& h = s.humans[0];
  EXPECT_DOUBLE_EQ(h.field_of_view, 0.5 * sim::kPi);
  EXPECT_EQ(h.social.step_time, 0.0);
  EXPECT_EQ(h.social.wall_range, 0.1);
  EXPECT_EQ(h.social.human_range, agents::SocialForceParams{}.human_range);  // untouched
  EXPECT_EQ(h.sight_range, 20.0);
}

TEST(ScenarioLoader, PrintedPerceptionAndHumanDefaultsReadBack) {
  // What the lists' YAML writer prints for the defaults (infinity as .inf,
  // angles in degrees) reads back to the same values.
  const perception::PerceptionConfig p;
  const agents::HumanConfig h;
  const std::string route = "    route: [[2.0, 2.4]]\n";
  std::string text = edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  sensors:\n" +
                                                      sim::writeFieldsYaml(perception::sensorFields(), &p, 4));
  text.replace(text.find(route), route.size(),
               route + "    reaction:\n" + sim::writeFieldsYaml(agents::humanReactionFields(), &h, 6));
  text += "perception:\n" + sim::writeFieldsYaml(perception::perceptionFields(), &p, 2);
  TempDir dir;
  const Scenario s = loadScenario(dir.write("printed.yaml", text));
  const perception::PerceptionConfig& q = s.robot.perception;
  EXPECT_EQ(q.lidar.rays, p.lidar.rays);
  EXPECT_DOUBLE_EQ(q.lidar.fov, p.lidar.fov);
  EXPECT_EQ(q.map_scan.rays, 1081);
  EXPECT_EQ(q.map_scan.range_max, 7.0);
  EXPECT_EQ(q.tracker.velocity_smoothing, p.tracker.velocity_smoothing);
  EXPECT_DOUBLE_EQ(q.invisible.front_half_angle, p.invisible.front_half_angle);
  EXPECT_EQ(q.invisible.epsilon, p.invisible.epsilon);
  EXPECT_TRUE(std::isinf(q.passage.wall_max_distance));
  EXPECT_EQ(q.enable_invisible, p.enable_invisible);
  const agents::HumanConfig& r = s.humans[0];
  EXPECT_DOUBLE_EQ(r.field_of_view, h.field_of_view);
  EXPECT_EQ(r.social.wall_strength, h.social.wall_strength);
  EXPECT_EQ(r.social.max_speed_factor, h.social.max_speed_factor);
}

TEST(ScenarioLoader, AnyFiniteYawIsWrappedIntoPlusMinusPi) {
  // 7 rad is 7 - 2 pi = 0.7168 rad; 1e300 rad is some angle, but a finite one
  // (Box2D, in floats, would take it for infinity and abort).
  TempDir dir;
  Scenario s = loadScenario(dir.write("a.yaml", edited("start: [0.8, 1.5, 0]", "start: [0.8, 1.5, 7]")));
  EXPECT_NEAR(s.robot.start.yaw, 7.0 - 2.0 * sim::kPi, 1e-12);
  s = loadScenario(dir.write("b.yaml", edited("start: [0.8, 1.5, 0]", "start: [0.8, 1.5, 1e300]")));
  EXPECT_LE(std::abs(s.robot.start.yaw), sim::kPi);
}

TEST(ScenarioLoader, AResolutionTooFineForTheWallsNamesItsLine) {
  // The room's walls span x -0.2 .. 4.2 and y -0.2 .. 3.2, with the 0.5 m
  // margin 5.4 x 4.4 m: at 0.0005 m that is 10800 x 8800 = 95 million cells
  // (x gets one more, the origin floored to a whole cell), over the 2^26 =
  // 67.1 million a grid may have. resolution is on line 3.
  TempDir dir;
  const auto e = loadError(dir, edited("resolution: 0.05", "resolution: 0.0005"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "map.resolution");
  EXPECT_NE(e.rule().find(" x 8800 cells at 0.0005 m"), std::string::npos) << e.rule();
}

TEST(ScenarioLoader, NoMapAtAllIsAnError) {
  TempDir dir;
  const auto e = loadError(dir, "robot:\n  start: [0, 0, 0]\n  goal: [1, 0]\n");
  EXPECT_EQ(e.key(), "map");
  EXPECT_NE(e.rule().find("required"), std::string::npos);
}

}  // namespace
}  // namespace lookout::scenarios
