// The pair push worked out once for a pair: one end's look, mirrored, is the
// other end's to the bit, and the push made from it is discRepulsion's.

#include "lookout/agents/disc_push.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/agents/social_force.hpp"

namespace lookout::agents {
namespace {

void expectSameBits(const DiscPush::Look& a, const DiscPush::Look& b) {
  EXPECT_EQ(a.away.x(), b.away.x());
  EXPECT_EQ(a.away.y(), b.away.y());
  EXPECT_EQ(a.away_norm, b.away_norm);
  EXPECT_EQ(a.closeness, b.closeness);
}

// Head-on, 3 m apart, closing at 1.3 m/s each, 0.3 m radii, B = 0.3 m,
// step_time 1 s: d = self - other = (-3, 0), y = (-2.6, 0), |d - y| = 0.4,
// so 2b = sqrt(3.4^2 - 2.6^2) = sqrt(4.8), b = 1.095445, and the closeness is
// exp((0.6 - 1.095445) / 0.3) = exp(-1.651484) = 0.191765 (social_force_test
// has 2.1 times that, 0.402707). From a, the other is ahead: away = (-1, 0).
TEST(DiscPush, TheLookIsTheDirectionAndTheExpTermAndMirrorsToTheOtherEnd) {
  SocialForceParams p;
  const Disc a{{0.0, 0.0}, 0.3, {1.3, 0.0}};
  const Disc b{{3.0, 0.0}, 0.3, {-1.3, 0.0}};
  const DiscPush from_a(a, {1.0, 0.0}, 2.1, 0.3, p);
  const DiscPush from_b(b, {-1.0, 0.0}, 2.1, 0.3, p);
  const DiscPush::Look look = from_a.look(b);
  EXPECT_NEAR(look.closeness, 0.191765, 1e-6);
  EXPECT_EQ(look.away, Vec2(-1.0, 0.0));
  EXPECT_EQ(look.away_norm, 1.0);
  expectSameBits(look.mirrored(), from_b.look(a));
}

// Off-axis, unequal radii, strengths and headings, values with long
// mantissas: the mirrored look is the other end's to the bit, and the
// pushes made from the looks are discRepulsion's. With another step_time at
// one end, b (and so the closeness) differs: the crowd shares only between
// equal B and step_time.
TEST(DiscPush, AMirroredLookGivesDiscRepulsionsBits) {
  SocialForceParams p;
  const Disc a{{0.37, -1.21}, 0.3, {0.4, 1.1}};
  const Disc b{{2.93, 0.58}, 0.25, {-1.2, 0.3}};
  const Vec2 heading_a(0.3, 0.9);
  const Vec2 heading_b(-0.8, 0.1);
  const DiscPush from_a(a, heading_a, 2.1, 0.3, p);
  const DiscPush from_b(b, heading_b, 2.5, 0.3, p);
  const DiscPush::Look look = from_a.look(b);
  expectSameBits(look.mirrored(), from_b.look(a));
  const Vec2 on_a = from_a.from(look);
  const Vec2 on_b = from_b.from(look.mirrored());
  const Vec2 expected_a = discRepulsion(a, heading_a, b, 2.1, 0.3, p);
  const Vec2 expected_b = discRepulsion(b, heading_b, a, 2.5, 0.3, p);
  EXPECT_EQ(on_a.x(), expected_a.x());
  EXPECT_EQ(on_a.y(), expected_a.y());
  EXPECT_EQ(on_b.x(), expected_b.x());
  EXPECT_EQ(on_b.y(), expected_b.y());

  SocialForceParams q = p;
  q.step_time = 0.8;
  EXPECT_NE(DiscPush(b, heading_b, 2.5, 0.3, q).look(a).closeness, look.closeness);
}

}  // namespace
}  // namespace lookout::agents
