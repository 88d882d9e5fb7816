// The evaluation: a pose judged end to end on the two-rooms plan, and the
// tables counted from hand-made verdicts.

#include <gtest/gtest.h>

#include "lookout/experiments/eval/eval_maps.hpp"
#include "lookout/experiments/eval/eval_pose.hpp"
#include "lookout/experiments/eval/eval_tables.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::experiments {
namespace {

using groundtruth::HumanLabel;
using groundtruth::HumanReason;
using groundtruth::PassageKind;

// tests/fixtures/maps/two_rooms: free [0.1, 7.9] x [0.1, 4.9], a wall
// x in [4.0, 4.1] with a 1 m door y in [2, 3]. From (3, 2.5) facing the
// door the detector puts a human behind each jamb at (4.460, 2.5 +- 1.156)
// (worked out in tests/apps/lookout_cli_test.cpp): 0.36 m clear of the
// jambs' far face, hidden by them, and a step from the doorway: both true.
// The referee's corners are the jambs' far edges (4.1, 2) and (4.1, 3)
// (rays past the near edges graze the door faces), 1.1 m away: a door; the
// emergence point behind each lies within 1 m of the detection there.
TEST(JudgePose, TwoRoomsDoorIsAllRight) {
  const sim::DistanceField field(sim::loadRosMap(std::string(LOOKOUT_TEST_MAPS_DIR) + "/two_rooms.yaml"));
  const perception::Perception perception(perception::PerceptionConfig{}, field);
  const PoseVerdict v = judgePose(perception, field, {3.0, 2.5, 0.0});
  ASSERT_EQ(v.humans.size(), 2u);
  for (const JudgedHuman& h : v.humans) EXPECT_EQ(h.verdict.label, HumanLabel::True);
  ASSERT_EQ(v.emergence.size(), 2u);
  EXPECT_EQ(v.found(), 2);
  EXPECT_EQ(v.passage_truth.kind, PassageKind::Door);
  EXPECT_NEAR((v.passage_truth.a - v.passage_truth.b).norm(), 1.0, 0.01);
  EXPECT_EQ(v.passage_detected, PassageKind::Door);
  EXPECT_FALSE(v.failed());
}

PoseVerdict verdict(const std::string& set, std::vector<HumanLabel> labels, int emergence, int found,
                    PassageKind truth, PassageKind seen) {
  PoseVerdict v;
  v.map_set = set;
  for (HumanLabel l : labels) v.humans.push_back({sim::Vec2::Zero(), {l, HumanReason::Hidden}});
  for (int i = 0; i < emergence; ++i) v.emergence.push_back({{}, i < found});
  v.passage_truth.kind = truth;
  v.passage_detected = seen;
  return v;
}

// Set a: true, overlap, false (accuracy 1/3, with overlaps 2/3), 1 of 2
// emergence points; set b: two true, 2 of 2. Overall: 3 of 5 true (60 %),
// 4 of 5 with overlaps (80 %), recall 3 of 4 (75 %).
TEST(EvalTables, TableOneCountsPerSetAndOverall) {
  const std::vector<PoseVerdict> vs{
      verdict("a", {HumanLabel::True, HumanLabel::Overlap, HumanLabel::False}, 2, 1, PassageKind::None, PassageKind::None),
      verdict("b", {HumanLabel::True, HumanLabel::True}, 2, 2, PassageKind::None, PassageKind::None)};
  const auto rows = detectionRows(vs);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].set, "a");
  EXPECT_NEAR(rows[0].accuracy(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(rows[0].accuracyWithOverlaps(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(rows[0].recall(), 0.5, 1e-12);
  EXPECT_EQ(rows[2].set, "overall");
  EXPECT_NEAR(rows[2].accuracy(), 0.6, 1e-12);
  EXPECT_NEAR(rows[2].accuracyWithOverlaps(), 0.8, 1e-12);
  EXPECT_NEAR(rows[2].recall(), 0.75, 1e-12);
  EXPECT_NE(detectionMarkdown(rows).find("| overall | 2 | 5 | 3 | 1 | 1 | 60.00 | 80.00 | 4 | 3 | 75.00 |"),
            std::string::npos);
}

// Door seen as door (right), wall seen as none (missed), door seen as wall
// (wrong), none seen as wall (false), none seen as none.
TEST(EvalTables, TableTwoSplitsRightWrongMissedFalse) {
  const std::vector<PoseVerdict> vs{verdict("m", {}, 0, 0, PassageKind::Door, PassageKind::Door),
                                    verdict("m", {}, 0, 0, PassageKind::Wall, PassageKind::None),
                                    verdict("m", {}, 0, 0, PassageKind::Door, PassageKind::Wall),
                                    verdict("m", {}, 0, 0, PassageKind::None, PassageKind::Wall),
                                    verdict("m", {}, 0, 0, PassageKind::None, PassageKind::None)};
  const PassageRow r = passageRows(vs).back();
  EXPECT_EQ(r.facing, 3);
  EXPECT_EQ(r.right, 1);
  EXPECT_EQ(r.missed, 1);
  EXPECT_EQ(r.wrong, 1);
  EXPECT_EQ(r.none, 2);
  EXPECT_EQ(r.false_, 1);
  EXPECT_EQ(r.confusion[static_cast<int>(PassageKind::Door)][static_cast<int>(PassageKind::Wall)], 1);
  EXPECT_NEAR(r.rightRate(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.falseRate(), 0.5, 1e-12);
}

TEST(SamplePoses, SameSeedSamePosesAllWhereTheRobotFits) {
  const sim::DistanceField field(sim::loadRosMap(std::string(LOOKOUT_TEST_MAPS_DIR) + "/two_rooms.yaml"));
  const auto a = samplePoses(field, 20, 3, "two_rooms");
  const auto b = samplePoses(field, 20, 3, "two_rooms");
  ASSERT_EQ(a.size(), 20u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
    EXPECT_GE(field.clearance(a[i].position()), 0.34);
  }
}

}  // namespace
}  // namespace lookout::experiments
