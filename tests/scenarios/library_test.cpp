// The scenario library (scenarios/library/): every scene loads and places the
// robot and the people clear of the walls; each control (library/empty/) is
// its scene with nobody in it; and each emergence is sudden: a robot that
// does not anticipate (smb, the scene run as written) first sees the hidden
// person 1.5-3 m away.

#include <gtest/gtest.h>

#include <cstdint>

#include <filesystem>
#include <set>
#include <string>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kLibrary = fs::path(LOOKOUT_SOURCE_DIR) / "scenarios" / "library";

std::set<fs::path> libraryFiles() {
  std::set<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kLibrary)) {
    if (entry.path().extension() == ".yaml") files.insert(entry.path());
  }
  return files;
}

TEST(Library, EveryFileLoadsWithEveryoneClearOfTheWalls) {
  const std::set<fs::path> files = libraryFiles();
  // door, corridor and office; l_corner, t_junction, side_doors, pillars,
  // doorway, room_exit, overtaking, crowd and ward; seven controls.
  EXPECT_GE(files.size(), 19u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario scenario = loadScenario(file.string());
    const sim::DistanceField field(buildStaticMap(scenario).grid);
    EXPECT_NO_THROW(validatePlacement(scenario, field));
    EXPECT_FALSE(scenario.description.empty());
  }
}

TEST(Library, EachControlIsItsSceneWithNobodyInIt) {
  int controls = 0;
  for (const auto& entry : fs::directory_iterator(kLibrary / "empty")) {
    const std::string stem = entry.path().stem().string();
    ASSERT_EQ(stem.substr(stem.size() - 6), "_empty") << stem;
    SCOPED_TRACE(stem);
    const Scenario control = loadScenario(entry.path().string());
    const Scenario scene = loadScenario((kLibrary / (stem.substr(0, stem.size() - 6) + ".yaml")).string());
    EXPECT_TRUE(control.humans.empty());
    EXPECT_FALSE(scene.humans.empty());
    EXPECT_EQ(control.name, scene.name + "_empty");
    EXPECT_EQ(fs::path(control.map.file).filename(), fs::path(scene.map.file).filename());
    EXPECT_EQ(control.map.walls.segments.size(), scene.map.walls.segments.size());
    EXPECT_EQ(control.map.walls.boxes.size(), scene.map.walls.boxes.size());
    EXPECT_EQ(control.robot.start.position(), scene.robot.start.position());
    EXPECT_EQ(control.robot.goal.position(), scene.robot.goal.position());
    EXPECT_EQ(control.planner.params.profile, scene.planner.params.profile);
    EXPECT_EQ(control.simulation.time_limit, scene.simulation.time_limit);
    ++controls;
  }
  EXPECT_EQ(controls, 7);
}

struct Emergence {
  const char* scene;
  const char* person;
};

class SuddenEmergence : public ::testing::TestWithParam<Emergence> {};

// The scenes' triggers were set so that the canonical smb run first sees
// each hidden person at 2.5-2.9 m (l_corner 2.59, t_junction 2.64,
// side_doors 2.82 and 2.78, pillars 2.48, doorway 2.76, room_exit 2.47,
// ward 2.55 and 2.87, corridor 2.51 when this was written; the
// ward visitor's trigger moved from x = 9.8 to 10.0 when the global path
// stopped being replanned every second: 2.42 and 2.83 since); the test holds
// them to the 1.5-3 m, so a change that lets the robot see round a
// corner earlier, or a scene edit that gives a person away, fails here.
TEST_P(SuddenEmergence, TheRobotFirstSeesTheHiddenPersonOneAndAHalfToThreeMetresAway) {
  EpisodeOptions options;
  options.canonical = true;
  options.planner = "smb";
  Episode episode(loadScenario((kLibrary / (std::string(GetParam().scene) + ".yaml")).string()), options);
  const Summary s = episode.run();
  EXPECT_TRUE(s.reached_goal);
  bool found = false;
  for (const HumanMetrics& h : s.humans) {
    if (h.name != GetParam().person) continue;
    found = true;
    EXPECT_TRUE(h.robot_saw.happened);
    EXPECT_GE(h.robot_saw.distance_m, 1.5);
    EXPECT_LE(h.robot_saw.distance_m, 3.0);
  }
  EXPECT_TRUE(found);
}

INSTANTIATE_TEST_SUITE_P(
    Library, SuddenEmergence,
    ::testing::Values(Emergence{"l_corner", "oncoming"}, Emergence{"t_junction", "merging"},
                      Emergence{"side_doors", "crossing"}, Emergence{"side_doors", "oncoming"},
                      Emergence{"pillars", "behind_pillar"}, Emergence{"doorway", "oncoming"},
                      Emergence{"room_exit", "leaving"}, Emergence{"ward", "nurse"},
                      Emergence{"ward", "visitor"}, Emergence{"corridor", "emerging"}),
    [](const ::testing::TestParamInfo<Emergence>& info) {
      return std::string(info.param.scene) + "_" + info.param.person;
    });

// The head-on doorway with `simple`: the person comes through the door at
// 1.2 m/s, the robot stops for them in it, and the person's social force
// holds them in front of it. Waiting for good (yield_after 0, the profile
// before giving way) the two stand there until the 120 s limit; giving way
// (the default: back away 0.4 m after 2 s held) the person gets through and
// the robot reaches the goal, canonically and at the first seeds.
TEST(Library, TheSimpleProfileGivesWayInTheHeadOnDoorway) {
  for (const std::uint64_t seed : {0ull, 1ull, 2ull}) {
    for (const bool gives_way : {true, false}) {
      Scenario scenario = loadScenario((kLibrary / "doorway.yaml").string());
      if (!gives_way) scenario.planner.params.simple.yield_after = 0.0;
      EpisodeOptions options;
      options.planner = "simple";
      options.canonical = seed == 0;
      options.seed = seed == 0 ? 1 : seed;
      const Summary s = Episode(scenario, options).run();
      EXPECT_EQ(s.reached_goal, gives_way) << "seed " << seed << " gives way " << gives_way;
      if (gives_way) {
        EXPECT_LT(s.time_to_goal_s, 60.0) << "seed " << seed;
      }
    }
  }
}

// Patience (planner/band/patience.hpp) against the two freezes the library
// showed: `cohan` in the ward at seed 10 (the visitor stands at the end of
// her route, before the door the robot must enter, nearer the way than the
// safety distance allows), and `smb` in the head-on doorway at seed 18 (the
// person wants through the door the robot stands in; each waits for the
// other). Without patience both wait to the time limit (120 s, 60 s); with
// it the robot backs away after 10 s without progress, then (cohan) plans
// people's discs smaller, and both reach the goal. Pulling over and the
// re-seeding of a creeping band came later and end both freezes on their
// own (below), so they are off here: this is patience alone.
TEST(Library, PatienceEndsTheBandPlannersFreezes) {
  struct Freeze {
    const char* scene;
    const char* planner;
    std::uint64_t seed;
  };
  for (const Freeze& freeze : {Freeze{"ward", "cohan", 10}, Freeze{"doorway", "smb", 18}}) {
    for (const bool patient : {true, false}) {
      Scenario scenario = loadScenario((kLibrary / (std::string(freeze.scene) + ".yaml")).string());
      scenario.planner.params.teb.patience.enabled = patient;
      scenario.planner.params.teb.pull_over.enabled = false;
      scenario.planner.params.teb.band.fresh_band_slowness = 0.0;
      // Both freezes were found with straight predictions of people; with
      // predictions that turn along walls the ward's visitor is predicted
      // where she stops and cohan no longer waits there (the runs differ).
      scenario.robot.perception.tracker.predict_along_walls = false;
      EpisodeOptions options;
      options.planner = freeze.planner;
      options.seed = freeze.seed;
      const Summary s = Episode(scenario, options).run();
      EXPECT_EQ(s.reached_goal, patient) << freeze.scene << " " << freeze.planner << " patient " << patient;
      if (patient) {
        EXPECT_EQ(s.contacts.robot_wall, 0) << freeze.scene;
      }
    }
  }
}

// A band stuck creeping (planner/band/band.hpp, fresh_band_slowness):
// `cohan` in the ward at seed 10, patience and pulling over off, as in the
// freeze above. Held by the visitor who stands by the last door, the warm
// band's poses bunch at dt_max (60 poses, 29 s for its 3 m: 0.1 m/s) and the
// optimizer never leaves that minimum, so the robot dithers to the time
// limit. A band slower than twice its path at the speed in force is solved
// from the path as well, kept if cheaper and no worse for the people: the
// robot reaches the goal (59.7 s; 72.5 s since the people's admissible speed
// slows it squeezing past her, planner/people_gap.hpp), without touching
// anyone or a wall.
TEST(Library, ACreepingBandIsReseededAndTheWardsFreezeEnds) {
  for (const double slowness : {2.0, 0.0}) {
    Scenario scenario = loadScenario((kLibrary / "ward.yaml").string());
    scenario.planner.params.teb.patience.enabled = false;
    scenario.planner.params.teb.pull_over.enabled = false;
    scenario.planner.params.teb.band.fresh_band_slowness = slowness;
    scenario.robot.perception.tracker.predict_along_walls = false;
    EpisodeOptions options;
    options.planner = "cohan";
    options.seed = 10;
    SCOPED_TRACE("fresh_band_slowness " + std::to_string(slowness));
    const Summary s = Episode(scenario, options).run();
    EXPECT_EQ(s.reached_goal, slowness > 0.0);
    if (slowness > 0.0) {
      EXPECT_LT(s.time_to_goal_s, 80.0);
      EXPECT_EQ(s.contacts.robot_wall, 0);
      EXPECT_EQ(s.contacts.robot_human, 0);
    }
  }
}

// `simple` where a person stands in its way (issue 11: no time-out, no
// wall): in the ward the visitor stands at the end of their route, by the
// door the robot turns into. Held 2 s by a standing person, the robot goes
// round them on the side with room (the detour, clear of the walls); without
// that (pass_still_speed 0) and without pulling over (pull_over false: back
// away and wait again) the runs below stood in each other's way until the
// time limit. (Pulling over alone gets three of the four through too.) (The rule was made on the
// L-corner as it was then, its person held against the inner wall by a leg
// through it; since her route rounds the corner she no longer stands there.)
TEST(Library, TheSimpleProfileGoesRoundAStandingPersonInTheWard) {
  struct Case {
    const char* scene;
    double time_limit;  // what the runs took, with room to spare
  };
  for (const Case& c : {Case{"ward", 90.0}}) {
    for (const std::uint64_t seed : {0ull, 1ull, 6ull, 7ull}) {
      for (const bool goes_round : {true, false}) {
        Scenario scenario = loadScenario((kLibrary / (std::string(c.scene) + ".yaml")).string());
        if (!goes_round) {
          scenario.planner.params.simple.pass_still_speed = 0.0;
          scenario.planner.params.simple.pull_over = false;
        }
        EpisodeOptions options;
        options.planner = "simple";
        options.canonical = seed == 0;
        options.seed = seed == 0 ? 1 : seed;
        SCOPED_TRACE(std::string(c.scene) + " seed " + std::to_string(seed) + (goes_round ? "" : " no going round"));
        const Summary s = Episode(scenario, options).run();
        EXPECT_EQ(s.reached_goal, goes_round);
        EXPECT_EQ(s.contacts.robot_wall, 0);
        if (goes_round) {
          EXPECT_LT(s.time_to_goal_s, c.time_limit);
          EXPECT_EQ(s.contacts.robot_human, 0);
        }
      }
    }
  }
}

// `simple` at the blind L-corner (issue 11: no time-out). The person comes
// down the upper leg and round the corner into the lower one; the robot,
// held by her, used to back straight away down the lower corridor, on its
// centre line, where it leaves her no room to pass (1.8 m between the walls,
// 0.56 m beside a PR2 there, she is 0.6 m wide): she followed it, pushing,
// for up to 30 s, and at seeds 11 and 17 the robot ran out of the 60 s
// limit (giving way after a 2 s hold, as it then did). Giving way after 1 s,
// backing straight still leads her on: at seed 17 she touches the robot, at
// seed 33 it runs out of time (seeds 1-40: 25 runs touching her and that
// time-out, against 6 and none pulling over). Pulling over (backing to a
// spot behind it and aside, away from her, and waiting there for her to
// pass) it reaches the goal at both without touching her.
TEST(Library, TheSimpleProfilePullsOverForThePersonRoundTheLCorner) {
  for (const std::uint64_t seed : {17ull, 33ull}) {
    for (const bool pulls_over : {true, false}) {
      Scenario scenario = loadScenario((kLibrary / "l_corner.yaml").string());
      scenario.planner.params.simple.pull_over = pulls_over;
      EpisodeOptions options;
      options.planner = "simple";
      options.seed = seed;
      SCOPED_TRACE("seed " + std::to_string(seed) + (pulls_over ? "" : " backing straight"));
      const Summary s = Episode(scenario, options).run();
      EXPECT_EQ(s.contacts.robot_wall, 0);
      if (pulls_over) {
        EXPECT_TRUE(s.reached_goal);
        EXPECT_LT(s.time_to_goal_s, 45.0);
        EXPECT_EQ(s.contacts.robot_human, 0);
      } else {
        EXPECT_TRUE(s.contacts.robot_human > 0 || !s.reached_goal);
      }
    }
  }
}

// The people's admissible speed (planner/people_gap.hpp): cohan at the
// L-corner, seeds 2 and 4, drove into the person as its band squeezed past
// her (robot on person, 210 and 124 contact steps); with the command's speed
// lowered until braking from it keeps 0.2 m from her (or as much as braking
// at once does) it gets by untouched.
TEST(Library, ThePeoplesAdmissibleSpeedKeepsCohanFromDrivingIntoTheLCornersPerson) {
  for (const std::uint64_t seed : {2ull, 4ull}) {
    for (const double margin : {0.2, 0.0}) {
      Scenario scenario = loadScenario((kLibrary / "l_corner.yaml").string());
      scenario.planner.params.teb.fallback.people_margin = margin;
      EpisodeOptions options;
      options.planner = "cohan";
      options.seed = seed;
      SCOPED_TRACE("seed " + std::to_string(seed) + " margin " + std::to_string(margin));
      const Summary s = Episode(scenario, options).run();
      EXPECT_TRUE(s.reached_goal);
      EXPECT_EQ(s.contacts.robot_wall, 0);
      if (margin > 0.0) {
        EXPECT_EQ(s.contacts.robot_human, 0);
      } else {
        EXPECT_GT(s.contacts.robot_human, 0);
      }
    }
  }
}

// The band planner pulling over (planner/band/band_pull_over.hpp, off by
// default): cohan at the L-corner, seeds 12 and 14, backed away from the
// person down the lower corridor and was walked into (14 and 12 contact
// steps); pulling over to the outer corner's side it lets her by untouched.
TEST(Library, PullingOverKeepsCohanOffTheLCornersPerson) {
  for (const std::uint64_t seed : {12ull, 14ull}) {
    for (const bool pulls_over : {true, false}) {
      Scenario scenario = loadScenario((kLibrary / "l_corner.yaml").string());
      scenario.planner.params.teb.pull_over.enabled = pulls_over;
      EpisodeOptions options;
      options.planner = "cohan";
      options.seed = seed;
      SCOPED_TRACE("seed " + std::to_string(seed) + (pulls_over ? "" : " backing straight"));
      const Summary s = Episode(scenario, options).run();
      EXPECT_TRUE(s.reached_goal);
      EXPECT_EQ(s.contacts.robot_wall, 0);
      if (pulls_over) {
        EXPECT_EQ(s.contacts.robot_human, 0);
        // 0.696 and 0.681 m (0.745 and 0.738 before a creeping band was
        // re-seeded: the robot comes round sooner)
        EXPECT_GT(s.min_human_distance_m, 0.65);
      } else {
        EXPECT_GT(s.contacts.robot_human, 0);
      }
    }
  }
}

// `simple` in the office: pure pursuit on the PR2's slowly turning base
// swings wide out of the first room's door and touched its jamb at seeds 3,
// 6 and 7 of 1-10; the admissible speed (braking from the command must keep
// the robot off the walls) keeps it clear. Without it (admissible_speed
// false) those seeds touch the wall again.
TEST(Library, TheSimpleProfileKeepsOffTheOfficeWalls) {
  for (const std::uint64_t seed : {3ull, 6ull, 7ull}) {
    for (const bool admissible : {true, false}) {
      Scenario scenario = loadScenario((kLibrary / "office.yaml").string());
      scenario.planner.params.simple.admissible_speed = admissible;
      EpisodeOptions options;
      options.planner = "simple";
      options.seed = seed;
      SCOPED_TRACE("seed " + std::to_string(seed) + (admissible ? "" : " without the admissible speed"));
      const Summary s = Episode(scenario, options).run();
      EXPECT_TRUE(s.reached_goal);
      if (admissible) {
        EXPECT_EQ(s.contacts.robot_wall, 0);
      } else {
        EXPECT_GT(s.contacts.robot_wall, 0);
      }
    }
  }
}

// The orderings the library's table shows with room to spare, over seeds
// 1-5 (issue 11's goals where they hold): cohan-invisible keeps people at
// least 0.15 m farther than cohan where Pass Through fires (T-junction: 3.58
// against 1.79 m, pillars 1.08 against 0.80 m in the 20-seed sweep's seeds
// 1-5), cohan at least 0.05 m farther than smb (doorway 0.85 against 0.66 m,
// crowd 1.08 against 0.74 m), and the band profiles reach the goal there
// without touching anyone or anything.
TEST(Library, TheProfilesOrderAsTheTableSaysWhereItHoldsWithRoomToSpare) {
  struct Order {
    const char* scene;
    const char* farther;
    const char* nearer;
    double by;  // m, between the two profiles' means
  };
  for (const Order& order : {Order{"t_junction", "cohan-invisible", "cohan", 0.15},
                             Order{"pillars", "cohan-invisible", "cohan", 0.15},
                             Order{"doorway", "cohan", "smb", 0.05}, Order{"crowd", "cohan", "smb", 0.05}}) {
    const Scenario scenario = loadScenario((kLibrary / (std::string(order.scene) + ".yaml")).string());
    auto mean = [&](const char* planner) {
      double sum = 0.0;
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        EpisodeOptions options;
        options.planner = planner;
        options.seed = seed;
        const Summary s = Episode(scenario, options).run();
        SCOPED_TRACE(std::string(order.scene) + " " + planner + " seed " + std::to_string(seed));
        if (std::string(planner) != "smb") {
          EXPECT_TRUE(s.reached_goal);
          EXPECT_EQ(s.contacts.robot_human + s.contacts.robot_wall, 0);
        }
        sum += s.min_human_distance_m;
      }
      return sum / 5.0;
    };
    const double farther = mean(order.farther);
    const double nearer = mean(order.nearer);
    EXPECT_GE(farther, nearer + order.by) << order.scene << ": " << order.farther << " " << farther << " m, "
                                          << order.nearer << " " << nearer << " m";
  }
}

// Predictions that turn along walls (perception/wall_prediction.hpp) in the
// side-door corridor: the oncoming person steps out of the last lower door,
// heading up across the corridor, and turns along it towards the robot. A
// straight prediction puts her in the upper wall; the robot stops beside the
// line she then walks and she brushes it (cohan-invisible, seeds 1-5: 2 runs
// touching her, mean 0.672 m). Turned along the wall, the prediction shows
// where she goes: no contact, mean 0.915 m, every run above 0.86 m (the
// library sweep, seeds 1-20: 6 of 20 runs touching against 0 of 20).
TEST(Library, PredictionsAlongWallsKeepTheSideDoorsOncomingPersonOff) {
  auto run = [](bool along_walls, std::uint64_t seed) {
    Scenario scenario = loadScenario((kLibrary / "side_doors.yaml").string());
    scenario.robot.perception.tracker.predict_along_walls = along_walls;
    EpisodeOptions options;
    options.planner = "cohan-invisible";
    options.seed = seed;
    return Episode(scenario, options).run();
  };
  double along = 0.0;
  double straight = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Summary turned = run(true, seed);
    EXPECT_TRUE(turned.reached_goal) << "seed " << seed;
    EXPECT_EQ(turned.contacts.robot_human + turned.contacts.robot_wall, 0) << "seed " << seed;
    EXPECT_GT(turned.min_human_distance_m, 0.75) << "seed " << seed;
    along += turned.min_human_distance_m / 5.0;
    straight += run(false, seed).min_human_distance_m / 5.0;
  }
  EXPECT_GE(along, straight + 0.15) << "along walls " << along << " m, straight " << straight << " m";
}

}  // namespace
}  // namespace lookout::scenarios
