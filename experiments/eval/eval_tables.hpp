#pragma once
// The paper's Tables I and II, counted from the verdicts, one row per map
// set (in order of first appearance) and an `overall` row.
//
// Table I (invisible humans): detections; true, overlap and false;
// accuracy = true / detections; accuracy with overlaps = (true + overlap) /
// detections (the paper's two columns); emergence points, found, recall =
// found / emergence points (the paper does not measure it).
//
// Table II (passages): poses facing a passage (the referee's kind is not
// none) split into right kind, wrong kind and missed (detector: none);
// poses with no passage, and false detections among them; and the
// confusion table, referee's kind by detector's kind, over all poses.

#include <array>
#include <string>
#include <vector>

#include "lookout/experiments/eval/eval_pose.hpp"

namespace lookout::experiments {

struct DetectionRow {
  std::string set;
  int poses = 0;
  int detections = 0, true_ = 0, overlap = 0, false_ = 0;
  int emergence = 0, found = 0;
  double accuracy() const;
  double accuracyWithOverlaps() const;
  double recall() const;
};

struct PassageRow {
  std::string set;
  int poses = 0;
  int facing = 0, right = 0, wrong = 0, missed = 0;
  int none = 0, false_ = 0;
  std::array<std::array<int, 4>, 4> confusion{};  // [referee kind][detected kind], in PassageKind order
  double rightRate() const;   // right / facing
  double falseRate() const;   // false / none
};

std::vector<DetectionRow> detectionRows(const std::vector<PoseVerdict>& verdicts);
std::vector<PassageRow> passageRows(const std::vector<PoseVerdict>& verdicts);

std::string detectionMarkdown(const std::vector<DetectionRow>& rows);
std::string detectionCsv(const std::vector<DetectionRow>& rows);
std::string detectionJson(const std::vector<DetectionRow>& rows);
std::string passageMarkdown(const std::vector<PassageRow>& rows);
std::string passageCsv(const std::vector<PassageRow>& rows);
std::string passageJson(const std::vector<PassageRow>& rows);

// One line per pose: map, pose, counts, the two passages, whether it failed Table I's test and Table II's.
std::string posesCsv(const std::vector<PoseVerdict>& verdicts);

}  // namespace lookout::experiments
