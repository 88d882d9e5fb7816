// Robustness of the band planner: a solve that turns non-finite falls back to
// the last good plan shifted in time, then to a stop within the acceleration
// limits, always with ok = false and never a NaN; bad inputs are survived.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lookout/planner/band/cost_term_registry.hpp"
#include "lookout/planner/band/teb_fallback.hpp"
#include "lookout/planner/band/teb_planner.hpp"
#include "lookout/sim/config_error.hpp"
#include "lookout/sim/programmer_error.hpp"
#include "planner_test_maps.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A term that poisons the cost once `armed` is set.
class PoisonTerm : public CostTerm {
 public:
  explicit PoisonTerm(const bool* armed) : armed_(armed) {}
  const char* name() const override { return "poison"; }

 private:
  double compute(const PlanningScene&, const Band&, const BandCache&, BandGradient&) const override {
    return *armed_ ? kNaN : 0.0;
  }
  const bool* armed_;
};

struct Straight {
  std::vector<Vec2> path = testing::straightPath({0.0, 0.0}, {10.0, 0.0});
  LocalPlannerInput at(double t, double x, double v) const {
    LocalPlannerInput input;
    input.time = t;
    input.robot.pose = {x, 0.0, 0.0};
    input.robot.twist = {v, 0.0};
    input.goal = {10.0, 0.0, 0.0};
    input.global_path = &path;
    return input;
  }
};

TEST(TebFallbackTest, ANonFiniteSolveSendsTheLastPlanShiftedThenAStop) {
  bool armed = false;
  const TebConfig config;
  CostTerms terms = makeCostTerms(config, tebProfile("cohan"));
  terms.push_back(std::make_unique<PoisonTerm>(&armed));
  TebPlanner planner(config, tebProfile("cohan"), testing::kPr2, std::move(terms));
  const Straight s;

  // A good plan at t = 0, robot at 0.5 m/s.
  const LocalPlannerOutput good = planner.plan(s.at(0.0, 0.0, 0.5));
  ASSERT_TRUE(good.ok);
  ASSERT_GE(good.trajectory.size(), 3u);

  // At t = 0.4 the solve fails: the command is the good plan's twist on the
  // interval under way at 0.4 s, its poses moved 0.4 s earlier.
  armed = true;
  const LocalPlannerOutput shifted = planner.plan(s.at(0.4, 0.2, 0.5));
  EXPECT_FALSE(shifted.ok);
  EXPECT_EQ(planner.lastResult().status, "non-finite cost");
  std::size_t k = 0;
  while (good.trajectory[k + 1].t <= 0.4) ++k;
  const TimedPose& a = good.trajectory[k];
  const TimedPose& b = good.trajectory[k + 1];
  EXPECT_NEAR(shifted.command.v, (b.pose.x - a.pose.x) / (b.t - a.t), 1e-9);
  ASSERT_FALSE(shifted.trajectory.empty());
  EXPECT_NEAR(shifted.trajectory.front().t, b.t - 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(shifted.trajectory.front().pose.x, b.pose.x);

  // At t = 1.5 the good plan is older than max_age (1 s): a stop. From
  // 0.5 m/s, one control period (0.1 s) at 0.3 m/s^2 takes 0.03 off.
  const LocalPlannerOutput stop = planner.plan(s.at(1.5, 0.7, 0.5));
  EXPECT_FALSE(stop.ok);
  EXPECT_NEAR(stop.command.v, 0.47, 1e-12);
  EXPECT_DOUBLE_EQ(stop.command.w, 0.0);
  // The braking trajectory reaches rest: 0.5 / 0.03 = 16.7, so 17 periods.
  EXPECT_EQ(stop.trajectory.size(), 18u);

  // Healthy again: ok.
  armed = false;
  EXPECT_TRUE(planner.plan(s.at(1.6, 0.7, 0.47)).ok);
}

TEST(TebFallbackTest, BadInputsGiveAFiniteStopNotANaN) {
  TebPlanner planner(TebConfig{}, tebProfile("cohan-invisible"), testing::kPr2);
  const Straight s;
  // No path at all.
  LocalPlannerInput no_path = s.at(0.0, 0.0, 0.2);
  no_path.global_path = nullptr;
  LocalPlannerOutput out = planner.plan(no_path);
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.w));
  // A NaN pose.
  LocalPlannerInput nan_pose = s.at(0.1, kNaN, 0.2);
  out = planner.plan(nan_pose);
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.w));
  // A NaN twist and a NaN human are ignored; the plan is still good.
  LocalPlannerInput nan_twist = s.at(0.2, 0.0, kNaN);
  PlannedHuman ghost;
  ghost.position = {kNaN, 1.0};
  nan_twist.humans.push_back(ghost);
  InvisibleHuman hidden;
  hidden.position = {2.0, kNaN};
  nan_twist.invisible_humans.push_back(hidden);
  out = planner.plan(nan_twist);
  EXPECT_TRUE(out.ok);
  EXPECT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.w));
  for (const TimedPose& p : out.trajectory) EXPECT_TRUE(std::isfinite(p.pose.x) && std::isfinite(p.t));
}

TEST(TebFallbackTest, SafeStopBrakesWithinTheLimits) {
  // 0.7 m/s and 1.0 rad/s: one period takes 0.03 m/s and 0.04 rad/s off.
  const LocalPlannerOutput out = safeStop({0.0, 0.0, 0.0}, {0.7, -1.0}, sim::DiffDriveLimits{}, 0.1);
  EXPECT_NEAR(out.command.v, 0.67, 1e-12);
  EXPECT_NEAR(out.command.w, -0.96, 1e-12);
  EXPECT_TRUE(out.ok);  // the caller decides
  const LocalPlannerOutput nan = safeStop({0.0, 0.0, 0.0}, {kNaN, kNaN}, sim::DiffDriveLimits{}, 0.1);
  EXPECT_DOUBLE_EQ(nan.command.v, 0.0);
  EXPECT_DOUBLE_EQ(nan.command.w, 0.0);
}

TEST(TebFallbackTest, AReplayThatWouldBrakeIntoAWallIsRefused) {
  // A 4 x 2 m room, 0.05 m cells, with a wall from x = 2 on (cells 40 ..).
  sim::OccupancyGrid grid = testing::freeGrid(80, 40, 0.05);
  testing::occupy(grid, 40, 0, 79, 39);
  const sim::DistanceField field(grid);
  const sim::DiffDriveLimits limits;  // 0.3 m/s^2: 0.03 m/s less each 0.1 s period
  // 0.6 m/s held one period (0.06 m), then braked: 0.1 (0.57 + 0.54 + ... +
  // 0.03) = 0.1 * 0.03 * (19 * 20 / 2) = 0.57 m, 0.63 m in all, straight on.
  const Twist command{0.6, 0.0};
  const double clearance = 0.39;  // radius 0.34 and the 0.05 m margin
  // From x = 0.5 the robot stops at x = 1.13, 0.87 m from the wall.
  EXPECT_TRUE(commandKeepsClear({0.5, 1.0, 0.0}, command, limits, 0.1, field, clearance));
  // From x = 1.2 (0.8 m clear) it would stop at x = 1.83, 0.17 m from it.
  EXPECT_FALSE(commandKeepsClear({1.2, 1.0, 0.0}, command, limits, 0.1, field, clearance));
  // The same speed facing away from the wall is fine.
  EXPECT_TRUE(commandKeepsClear({1.2, 1.0, M_PI}, command, limits, 0.1, field, clearance));
  // Standing 0.3 m from the wall already: standing still keeps what it has,
  // creeping on does not.
  EXPECT_TRUE(commandKeepsClear({1.7, 1.0, 0.0}, {0.0, 0.0}, limits, 0.1, field, clearance));
  EXPECT_FALSE(commandKeepsClear({1.7, 1.0, 0.0}, {0.1, 0.0}, limits, 0.1, field, clearance));
  EXPECT_FALSE(commandKeepsClear({kNaN, 1.0, 0.0}, command, limits, 0.1, field, clearance));
}

TEST(TebFallbackTest, TheAdmissibleSpeedStopsShortOfTheWall) {
  // The room of the test above. From x = 1.2 facing the wall the robot must
  // stop by x = 1.61 (0.39 m from x = 2), 0.41 m on. Braking from v takes
  // 0.1 v + 0.1 * 0.03 * (n (n + 1) / 2) for v = 0.03 (n + 1): 0.408 m at
  // 0.48 m/s, 0.459 m at 0.51 m/s, so the speed lies between the two.
  sim::OccupancyGrid grid = testing::freeGrid(80, 40, 0.05);
  testing::occupy(grid, 40, 0, 79, 39);
  const sim::DistanceField field(grid);
  const sim::DiffDriveLimits limits;
  const Pose2 pose{1.2, 1.0, 0.0};
  const double v = admissibleSpeed(pose, {0.6, 0.0}, limits, 0.1, field, 0.39);
  EXPECT_GT(v, 0.45);
  EXPECT_LT(v, 0.52);
  EXPECT_TRUE(commandKeepsClear(pose, {v, 0.0}, limits, 0.1, field, 0.39));
  EXPECT_FALSE(commandKeepsClear(pose, {v + 0.03, 0.0}, limits, 0.1, field, 0.39));
  // Far from the wall the command is kept as it is; facing away too.
  EXPECT_DOUBLE_EQ(admissibleSpeed({0.5, 1.0, 0.0}, {0.6, 0.0}, limits, 0.1, field, 0.39), 0.6);
  EXPECT_DOUBLE_EQ(admissibleSpeed({1.2, 1.0, M_PI}, {0.6, 0.0}, limits, 0.1, field, 0.39), 0.6);
  // Backing into it: the same bound, negative.
  const double back = admissibleSpeed({1.2, 1.0, M_PI}, {-0.6, 0.0}, limits, 0.1, field, 0.39);
  EXPECT_NEAR(back, -v, 0.01);
}

TEST(TebFallbackTest, AtTheGoalItStops) {
  TebPlanner planner(TebConfig{}, tebProfile("smb"), testing::kPr2);
  const Straight s;
  const LocalPlannerOutput out = planner.plan(s.at(0.0, 9.97, 0.0));  // 3 cm < goal_tolerance 5 cm
  EXPECT_TRUE(out.ok);
  EXPECT_DOUBLE_EQ(out.command.v, 0.0);
}

TEST(TebFallbackTest, BadParametersAreRejected) {
  TebConfig config;
  config.band.min_poses = 2;
  EXPECT_THROW(TebPlanner(config, tebProfile("smb"), testing::kPr2), std::invalid_argument);
  config = TebConfig{};
  config.optimizer.algorithm = "newton";
  EXPECT_THROW(TebPlanner(config, tebProfile("smb"), testing::kPr2), std::invalid_argument);
  EXPECT_THROW(tebProfile("teb"), sim::ProgrammerError);
}

// The robot is checked once, when the planner is built: a NaN radius or limit
// fails loudly there, naming the key, instead of being replaced in the plan.
TEST(TebFallbackTest, ABadRobotIsRejectedNamingItsKey) {
  auto refusal = [](const sim::RobotDescription& robot) -> std::string {
    try {
      TebPlanner planner(TebConfig{}, tebProfile("smb"), robot);
    } catch (const sim::ConfigError& e) {
      return e.field();
    }
    return "accepted";
  };
  sim::RobotDescription robot = testing::kPr2;
  robot.radius = kNaN;
  EXPECT_EQ(refusal(robot), "robot.radius");
  robot.radius = 0.0;
  EXPECT_EQ(refusal(robot), "robot.radius");
  robot = testing::kPr2;
  robot.limits.max_forward = kNaN;
  EXPECT_EQ(refusal(robot), "robot.limits.max_forward");
  EXPECT_EQ(refusal(testing::kPr2), "accepted");
}

}  // namespace
}  // namespace lookout::planner
