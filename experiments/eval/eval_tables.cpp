#include "lookout/experiments/eval/eval_tables.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace lookout::experiments {

namespace {

using groundtruth::HumanLabel;
using groundtruth::PassageKind;
using json = nlohmann::ordered_json;

double ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

std::string percent(int a, int b) {
  if (b == 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", 100.0 * a / b);
  return text;
}

// Rows per set in order of first appearance, then `overall`.
template <class Row, class Add>
std::vector<Row> rowsBySet(const std::vector<PoseVerdict>& verdicts, Add add) {
  std::vector<Row> rows;
  Row overall;
  overall.set = "overall";
  for (const PoseVerdict& v : verdicts) {
    if (rows.empty() || rows.back().set != v.map_set) {
      bool known = false;
      for (const Row& r : rows) known = known || r.set == v.map_set;
      if (!known) {
        rows.emplace_back();
        rows.back().set = v.map_set;
      }
    }
    for (Row& r : rows) {
      if (r.set == v.map_set) add(r, v);
    }
    add(overall, v);
  }
  rows.push_back(overall);
  return rows;
}

const char* kindName(int k) { return groundtruth::passageKindNames().name(static_cast<PassageKind>(k)); }

}  // namespace

double DetectionRow::accuracy() const { return ratio(true_, detections); }
double DetectionRow::accuracyWithOverlaps() const { return ratio(true_ + overlap, detections); }
double DetectionRow::recall() const { return ratio(found, emergence); }
double PassageRow::rightRate() const { return ratio(right, facing); }
double PassageRow::falseRate() const { return ratio(false_, none); }

std::vector<DetectionRow> detectionRows(const std::vector<PoseVerdict>& verdicts) {
  return rowsBySet<DetectionRow>(verdicts, [](DetectionRow& r, const PoseVerdict& v) {
    ++r.poses;
    r.detections += static_cast<int>(v.humans.size());
    r.true_ += v.count(HumanLabel::True);
    r.overlap += v.count(HumanLabel::Overlap);
    r.false_ += v.count(HumanLabel::False);
    r.emergence += static_cast<int>(v.emergence.size());
    r.found += v.found();
  });
}

std::vector<PassageRow> passageRows(const std::vector<PoseVerdict>& verdicts) {
  return rowsBySet<PassageRow>(verdicts, [](PassageRow& r, const PoseVerdict& v) {
    ++r.poses;
    const PassageKind truth = v.passage_truth.kind, seen = v.passage_detected;
    ++r.confusion[static_cast<int>(truth)][static_cast<int>(seen)];
    if (truth == PassageKind::None) {
      ++r.none;
      if (seen != PassageKind::None) ++r.false_;
    } else {
      ++r.facing;
      if (seen == truth) {
        ++r.right;
      } else if (seen == PassageKind::None) {
        ++r.missed;
      } else {
        ++r.wrong;
      }
    }
  });
}

std::string detectionMarkdown(const std::vector<DetectionRow>& rows) {
  std::string out =
      "| map set | poses | detections | true | overlap | false | accuracy (%) | accuracy with overlaps (%) | "
      "emergence points | found | recall (%) |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const DetectionRow& r : rows) {
    out += "| " + r.set + " | " + std::to_string(r.poses) + " | " + std::to_string(r.detections) + " | " +
           std::to_string(r.true_) + " | " + std::to_string(r.overlap) + " | " + std::to_string(r.false_) + " | " +
           percent(r.true_, r.detections) + " | " + percent(r.true_ + r.overlap, r.detections) + " | " +
           std::to_string(r.emergence) + " | " + std::to_string(r.found) + " | " + percent(r.found, r.emergence) + " |\n";
  }
  out += "\nPaper (Table I, counted by hand over 200 poses): accuracy 76.85 %, with overlaps 89.16 %; recall not measured.\n";
  return out;
}

std::string detectionCsv(const std::vector<DetectionRow>& rows) {
  std::string out = "set,poses,detections,true,overlap,false,accuracy,accuracy_with_overlaps,emergence_points,found,recall\n";
  char line[512];
  for (const DetectionRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%d,%d,%d,%d,%d,%.6f,%.6f,%d,%d,%.6f\n", r.set.c_str(), r.poses, r.detections,
                  r.true_, r.overlap, r.false_, r.accuracy(), r.accuracyWithOverlaps(), r.emergence, r.found, r.recall());
    out += line;
  }
  return out;
}

std::string detectionJson(const std::vector<DetectionRow>& rows) {
  json out = json::array();
  for (const DetectionRow& r : rows) {
    out.push_back({{"set", r.set}, {"poses", r.poses}, {"detections", r.detections}, {"true", r.true_},
                   {"overlap", r.overlap}, {"false", r.false_}, {"accuracy", r.accuracy()},
                   {"accuracy_with_overlaps", r.accuracyWithOverlaps()}, {"emergence_points", r.emergence},
                   {"found", r.found}, {"recall", r.recall()}});
  }
  return out.dump(2) + "\n";
}

std::string passageMarkdown(const std::vector<PassageRow>& rows) {
  std::string out =
      "| map set | poses | facing a passage | right kind | wrong kind | missed | right (%) | no passage | false | "
      "false (%) |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const PassageRow& r : rows) {
    out += "| " + r.set + " | " + std::to_string(r.poses) + " | " + std::to_string(r.facing) + " | " +
           std::to_string(r.right) + " | " + std::to_string(r.wrong) + " | " + std::to_string(r.missed) + " | " +
           percent(r.right, r.facing) + " | " + std::to_string(r.none) + " | " + std::to_string(r.false_) + " | " +
           percent(r.false_, r.none) + " |\n";
  }
  const PassageRow& all = rows.back();
  out += "\nConfusion (overall): rows the referee's kind, columns the detector's.\n\n| referee \\ detector |";
  for (int k = 0; k < 4; ++k) out += std::string(" ") + kindName(k) + " |";
  out += "\n| --- | ---: | ---: | ---: | ---: |\n";
  for (int t = 0; t < 4; ++t) {
    out += std::string("| ") + kindName(t) + " |";
    for (int k = 0; k < 4; ++k) out += " " + std::to_string(all.confusion[t][k]) + " |";
    out += "\n";
  }
  out += "\nPaper (Table II, counted by hand over 200 poses): accuracy 62.50 %, misses due to limits 23.50 %.\n";
  return out;
}

std::string passageCsv(const std::vector<PassageRow>& rows) {
  std::string out = "set,poses,facing,right,wrong,missed,right_rate,none,false,false_rate";
  for (int t = 0; t < 4; ++t) {
    for (int k = 0; k < 4; ++k) out += std::string(",") + kindName(t) + "_as_" + kindName(k);
  }
  out += "\n";
  char line[256];
  for (const PassageRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%d,%d,%d,%d,%d,%.6f,%d,%d,%.6f", r.set.c_str(), r.poses, r.facing, r.right,
                  r.wrong, r.missed, r.rightRate(), r.none, r.false_, r.falseRate());
    out += line;
    for (int t = 0; t < 4; ++t) {
      for (int k = 0; k < 4; ++k) out += "," + std::to_string(r.confusion[t][k]);
    }
    out += "\n";
  }
  return out;
}

std::string passageJson(const std::vector<PassageRow>& rows) {
  json out = json::array();
  for (const PassageRow& r : rows) {
    json confusion;
    for (int t = 0; t < 4; ++t) {
      for (int k = 0; k < 4; ++k) confusion[kindName(t)][kindName(k)] = r.confusion[t][k];
    }
    out.push_back({{"set", r.set}, {"poses", r.poses}, {"facing", r.facing}, {"right", r.right}, {"wrong", r.wrong},
                   {"missed", r.missed}, {"right_rate", r.rightRate()}, {"none", r.none}, {"false", r.false_},
                   {"false_rate", r.falseRate()}, {"confusion", confusion}});
  }
  return out.dump(2) + "\n";
}

std::string posesCsv(const std::vector<PoseVerdict>& verdicts) {
  std::string out = "set,map,x,y,yaw,detections,true,overlap,false,emergence_points,found,passage_truth,passage_detected,failed_detection,failed_passage\n";
  char line[1024];
  for (const PoseVerdict& v : verdicts) {
    std::snprintf(line, sizeof line, "%s,%s,%.4f,%.4f,%.4f,%zu,%d,%d,%d,%zu,%d,%s,%s,%d,%d\n", v.map_set.c_str(),
                  v.map.c_str(), v.pose.x, v.pose.y, v.pose.yaw, v.humans.size(), v.count(HumanLabel::True),
                  v.count(HumanLabel::Overlap), v.count(HumanLabel::False), v.emergence.size(), v.found(),
                  groundtruth::passageKindNames().name(v.passage_truth.kind),
                  groundtruth::passageKindNames().name(v.passage_detected), v.failedDetection() ? 1 : 0,
                  v.failedPassage() ? 1 : 0);
    out += line;
  }
  return out;
}

}  // namespace lookout::experiments
