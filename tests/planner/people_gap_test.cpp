// The people's admissible speed (planner/people_gap.hpp) on a robot driving
// along +x from the origin, radius 0.34, with the default base's 0.3 m/s^2,
// integrated every 0.02 s (0.006 m/s a step).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lookout/planner/people_gap.hpp"

namespace lookout::planner {
namespace {

constexpr double kRadius = 0.34;

PlannedHuman personAt(double x, double y, Vec2 velocity = Vec2::Zero()) {
  PlannedHuman h;
  h.id = 1;
  h.position = Vec2(x, y);
  h.velocity = velocity;
  h.radius = 0.3;
  return h;
}

TEST(PeopleGap, BrakingDistanceIsWorkedOutStepByStep) {
  const sim::DiffDriveLimits limits;
  ASSERT_DOUBLE_EQ(limits.max_linear_accel, 0.3);
  const Pose2 pose{0.0, 0.0, 0.0};
  const std::vector<PlannedHuman> ahead = {personAt(2.0, 0.0)};
  // At rest, standing still: the gap is the distance less the radii, 2 - 0.64.
  EXPECT_NEAR(brakingGapToPeople(pose, {}, {}, limits, 0.1, kRadius, ahead, 0.5), 1.36, 1e-12);
  // At 0.5 m/s, braking at once: 0.02 * sum_{k=1..83} (0.5 - 0.006 k) =
  // 0.02 * (41.5 - 20.916) = 0.41168 m, so the gap is 2 - 0.41168 - 0.64.
  const Twist moving{0.5, 0.0};
  EXPECT_NEAR(brakingGapToPeople(pose, moving, {0.0, 0.0}, limits, 0.1, kRadius, ahead, 0.5), 0.94832, 1e-9);
  // Holding 0.5 m/s for the 0.1 s period first adds 5 steps of 0.01 m.
  EXPECT_NEAR(brakingGapToPeople(pose, moving, moving, limits, 0.1, kRadius, ahead, 0.5), 0.89832, 1e-9);
  // Someone walking up at 1 m/s for 0.5 s of prediction, then standing, is
  // 0.5 m nearer by the end of the 1.68 s of braking: 1.5 - 0.41168 - 0.64.
  const std::vector<PlannedHuman> walking = {personAt(2.0, 0.0, Vec2(-1.0, 0.0))};
  EXPECT_NEAR(brakingGapToPeople(pose, moving, {0.0, 0.0}, limits, 0.1, kRadius, walking, 0.5), 0.44832, 1e-9);
  // Beside the way, 1 m off it, the nearest is straight across: 1 - 0.64
  // (to within the steps' spacing, 0.01 m along the way: sqrt(1 + 0.01^2) -
  // 1 = 5e-5).
  const std::vector<PlannedHuman> beside = {personAt(0.3, 1.0)};
  EXPECT_NEAR(brakingGapToPeople(pose, moving, moving, limits, 0.1, kRadius, beside, 0.5), 0.36, 1e-4);
  // Nobody: infinity; a bad pose: minus infinity (nothing is admissible).
  EXPECT_EQ(brakingGapToPeople(pose, moving, moving, limits, 0.1, kRadius, {}, 0.5),
            std::numeric_limits<double>::infinity());
  EXPECT_LT(brakingGapToPeople({std::nan(""), 0.0, 0.0}, moving, moving, limits, 0.1, kRadius, ahead, 0.5), 0.0);
}

TEST(PeopleGap, TheSpeedIsLoweredOnlyWhereHoldingItWouldTouch) {
  const sim::DiffDriveLimits limits;
  const Pose2 pose{0.0, 0.0, 0.0};
  const Twist moving{0.5, 0.0};
  // A person standing 1.08 m ahead: holding 0.5 m/s ends 1.08 - 0.46168 -
  // 0.64 = -0.022 m from her (a touch), braking at once 0.028 m, under the
  // 0.05 m margin, so that is the floor. Any command up to 0.47 m/s brakes
  // exactly as braking at once does in the held period (0.494, 0.488, ...,
  // 0.470), while 0.48 holds 0.48 for the last step and ends nearer. So the
  // admissible speed is in [0.47, 0.48), found by halving fractions of 0.5 to
  // 1/128: within [0.47 - 0.004, 0.48).
  const std::vector<PlannedHuman> ahead = {personAt(1.08, 0.0)};
  const double v = peopleAdmissibleSpeed(pose, moving, moving, limits, 0.1, kRadius, ahead, 0.5, 0.05);
  EXPECT_GE(v, 0.466);
  EXPECT_LT(v, 0.48);
  // Far enough that holding the speed keeps more than the margin: unchanged.
  const std::vector<PlannedHuman> far = {personAt(1.3, 0.0)};
  EXPECT_EQ(peopleAdmissibleSpeed(pose, moving, moving, limits, 0.1, kRadius, far, 0.5, 0.05), 0.5);
  // Nobody, or backing away from her: unchanged.
  EXPECT_EQ(peopleAdmissibleSpeed(pose, moving, moving, limits, 0.1, kRadius, {}, 0.5, 0.05), 0.5);
  const Twist backing{-0.3, 0.0};
  EXPECT_EQ(peopleAdmissibleSpeed(pose, {}, backing, limits, 0.1, kRadius, ahead, 0.5, 0.05), -0.3);
}

}  // namespace
}  // namespace lookout::planner
