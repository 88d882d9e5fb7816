// The pair push worked out once for a pair: the closeness is the same bits
// from either end, and the push made from it is discRepulsion's, bit for bit.

#include "lookout/agents/disc_push.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/agents/social_force.hpp"

namespace lookout::agents {
namespace {

// Head-on, 3 m apart, closing at 1.3 m/s each, 0.3 m radii, B = 0.3 m,
// step_time 1 s: d = self - other = (-3, 0), y = (-2.6, 0), |d - y| = 0.4,
// so 2b = sqrt(3.4^2 - 2.6^2) = sqrt(4.8), b = 1.095445, and the closeness is
// exp((0.6 - 1.095445) / 0.3) = exp(-1.651484) = 0.191765 (social_force_test
// has 2.1 times that, 0.402707).
TEST(DiscPush, ClosenessIsTheExpTermAndTheSameFromEitherEnd) {
  SocialForceParams p;
  const Disc a{{0.0, 0.0}, 0.3, {1.3, 0.0}};
  const Disc b{{3.0, 0.0}, 0.3, {-1.3, 0.0}};
  const DiscPush from_a(a, {1.0, 0.0}, 2.1, 0.3, p);
  const DiscPush from_b(b, {-1.0, 0.0}, 2.1, 0.3, p);
  EXPECT_NEAR(from_a.closeness(b), 0.191765, 1e-6);
  EXPECT_EQ(from_a.closeness(b), from_b.closeness(a));
}

// Off-axis, unequal radii and headings, values with long mantissas: both
// ends agree to the bit, and the push from a shared closeness is
// discRepulsion's. With another step_time on one end, b (and so the
// closeness) differs: the crowd shares only between equal B and step_time.
TEST(DiscPush, ASharedClosenessGivesDiscRepulsionsBits) {
  SocialForceParams p;
  const Disc a{{0.37, -1.21}, 0.3, {0.4, 1.1}};
  const Disc b{{2.93, 0.58}, 0.25, {-1.2, 0.3}};
  const Vec2 heading_a(0.3, 0.9);
  const Vec2 heading_b(-0.8, 0.1);
  const DiscPush from_a(a, heading_a, 2.1, 0.3, p);
  const DiscPush from_b(b, heading_b, 2.5, 0.3, p);
  const double shared = from_a.closeness(b);
  EXPECT_EQ(shared, from_b.closeness(a));
  const Vec2 on_a = from_a.from(b, shared);
  const Vec2 on_b = from_b.from(a, shared);
  const Vec2 expected_a = discRepulsion(a, heading_a, b, 2.1, 0.3, p);
  const Vec2 expected_b = discRepulsion(b, heading_b, a, 2.5, 0.3, p);
  EXPECT_EQ(on_a.x(), expected_a.x());
  EXPECT_EQ(on_a.y(), expected_a.y());
  EXPECT_EQ(on_b.x(), expected_b.x());
  EXPECT_EQ(on_b.y(), expected_b.y());

  SocialForceParams q = p;
  q.step_time = 0.8;
  EXPECT_NE(DiscPush(b, heading_b, 2.5, 0.3, q).closeness(a), shared);
}

}  // namespace
}  // namespace lookout::agents
