// A visible human's predicted motion (planner/band/human_motion.hpp): the
// piecewise-linear prediction sampled by hand, and sampleAll, which walks the
// segments forward, against sample() at every time, bit for bit.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lookout/planner/band/human_motion.hpp"

namespace lookout::planner {
namespace {

PlannedHuman walking(std::vector<TimedPose> prediction) {
  PlannedHuman h;
  h.position = {5.0, 5.0};  // not used once a prediction is there
  h.velocity = {0.3, -0.2};
  h.prediction = std::move(prediction);
  return h;
}

// Knots (0, 0) at 0 s, (1, 0) at 1 s, (1, 2) at 3 s: 1 m/s along x, then
// 1 m/s along y; the first and last segments go on beyond the knots.
HumanMotion corner() {
  return HumanMotion(walking({{{0.0, 0.0, 0.0}, 0.0}, {{1.0, 0.0, 0.0}, 1.0}, {{1.0, 2.0, 0.0}, 3.0}}));
}

TEST(HumanMotionTest, APredictionSampledByHand) {
  const HumanMotion m = corner();
  // 0.5 s: half way along the first segment.
  EXPECT_EQ(m.sample(0.5).position, Vec2(0.5, 0.0));
  EXPECT_EQ(m.sample(0.5).velocity, Vec2(1.0, 0.0));
  // 2 s: 1 s into the second segment, (1, 0) + (0, 1) * 1.
  EXPECT_EQ(m.sample(2.0).position, Vec2(1.0, 1.0));
  EXPECT_EQ(m.sample(2.0).velocity, Vec2(0.0, 1.0));
  // 1 s, on the knot: the segment that starts there.
  EXPECT_EQ(m.sample(1.0).velocity, Vec2(0.0, 1.0));
  // Before the first knot and after the last, the end segments extended:
  // -1 s gives (-1, 0); 5 s gives (1, 0) + (0, 1) * 4 = (1, 4).
  EXPECT_EQ(m.sample(-1.0).position, Vec2(-1.0, 0.0));
  EXPECT_EQ(m.sample(5.0).position, Vec2(1.0, 4.0));
  // Without a prediction: from the position at the velocity.
  const HumanMotion straight(walking({}));
  EXPECT_EQ(straight.sample(2.0).position, Vec2(5.6, 4.6));
}

void expectSampleAllIsSample(const HumanMotion& m, const std::vector<double>& times) {
  std::vector<HumanMotion::Sample> all(times.size());
  m.sampleAll(times.data(), static_cast<int>(times.size()), all.data());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const HumanMotion::Sample one = m.sample(times[k]);
    EXPECT_EQ(all[k].position.x(), one.position.x()) << "t = " << times[k];
    EXPECT_EQ(all[k].position.y(), one.position.y()) << "t = " << times[k];
    EXPECT_EQ(all[k].velocity.x(), one.velocity.x()) << "t = " << times[k];
    EXPECT_EQ(all[k].velocity.y(), one.velocity.y()) << "t = " << times[k];
  }
}

TEST(HumanMotionTest, SampleAllGivesSampleAtEveryTime) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    // Knots 0.4 s apart (uniform) or uneven, turning at random.
    std::vector<TimedPose> knots;
    double t = unit(random) - 0.5;
    Vec2 p(unit(random), unit(random));
    for (int j = 0; j < 2 + trial % 9; ++j) {
      knots.push_back({{p.x(), p.y(), 0.0}, t});
      t += trial % 2 == 0 ? 0.4 : 0.05 + unit(random);
      p += Vec2(unit(random) - 0.5, unit(random) - 0.5);
    }
    const HumanMotion m(walking(knots));
    // Band-like times from before the first knot to past the last, with
    // repeats, exact knot times and, now and then, a step back.
    std::vector<double> times;
    double s = knots.front().t - 0.3;
    while (s < knots.back().t + 0.5) {
      times.push_back(s);
      if (trial % 5 == 0 && times.size() % 7 == 0) times.push_back(s - 0.6);
      if (times.size() % 4 == 0) times.push_back(s);
      if (times.size() % 6 == 0) times.push_back(knots[times.size() % knots.size()].t);
      s += 0.02 + 0.2 * unit(random);
    }
    expectSampleAllIsSample(m, times);
    if (testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
  expectSampleAllIsSample(HumanMotion(walking({})), {0.0, 0.5, 0.25, 3.0});
}

}  // namespace
}  // namespace lookout::planner
