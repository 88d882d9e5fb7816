// The three tables of `lookout reproduce` and REPORT.md (reproduce.hpp).

#include "lookout/experiments/reproduce.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "lookout/experiments/eval/eval_pictures.hpp"
#include "lookout/experiments/eval/eval_run.hpp"
#include "lookout/experiments/eval/eval_tables.hpp"
#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/stats.hpp"
#include "lookout/experiments/sweep_outputs.hpp"
#include "lookout/experiments/sweep_runner.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/text_file.hpp"

namespace lookout::experiments {

namespace fs = std::filesystem;

namespace {

const char* const kMaps[] = {"scenarios/maps/office.yaml", "scenarios/maps/ward.yaml"};
const char* const kCorridor = "scenarios/library/corridor.yaml";
const char* const kProfiles[] = {"smb", "cohan", "cohan-invisible"};
const double kPaperTable3[] = {0.584, 0.922, 1.247};  // Table III, 5 runs each

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f %%", 100.0 * fraction);
  return text;
}

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", value);
  return text;
}

// The eval as `lookout eval TABLE` would run it, into out/dir.
struct EvalPart {
  std::string dir;
  std::string command;
  std::vector<PoseVerdict> verdicts;
  int pictures = 0;
};

EvalPart runEvalPart(const ReproduceOptions& o, const std::vector<std::string>& maps, const std::string& dir,
                     bool detection, const std::string& variant) {
  EvalPart part;
  part.dir = dir;
  const std::string out = (fs::path(o.out) / dir).string();
  fs::create_directories(out);
  EvalPlan plan;
  plan.maps = evalMaps(maps, {o.budget.mazes_per_style, o.budget.maze_size, o.seed}, out);
  plan.poses = o.budget.poses;
  plan.seed = o.seed;
  plan.jobs = o.jobs;
  std::string option;
  if (detection) {
    plan.perception.invisible.placement = *perception::placementNames().find(variant);
    option = "--placement " + variant;
  } else {
    plan.perception.passage.rule = *perception::passageRuleNames().find(variant);
    option = "--passage-rule " + variant;
  }
  part.verdicts = runEval(plan);
  std::string map_args;
  for (const char* m : kMaps) map_args += std::string(m) + " ";
  part.command = std::string("lookout eval ") + (detection ? "detection " : "passages ") + map_args + "--mazes " +
                 std::to_string(o.budget.mazes_per_style) + " --maze-size " + std::to_string(o.budget.maze_size) +
                 " --poses " + std::to_string(o.budget.poses) + " --seed " + std::to_string(o.seed) + " " + option +
                 " --pictures " + std::to_string(o.budget.pictures) + " --out OUT/" + dir;
  if (detection) {
    const auto rows = detectionRows(part.verdicts);
    sim::writeTextFile(out + "/table1.md", detectionMarkdown(rows));
    sim::writeTextFile(out + "/table1.csv", detectionCsv(rows));
    sim::writeTextFile(out + "/table1.json", detectionJson(rows));
  } else {
    const auto rows = passageRows(part.verdicts);
    sim::writeTextFile(out + "/table2.md", passageMarkdown(rows));
    sim::writeTextFile(out + "/table2.csv", passageCsv(rows));
    sim::writeTextFile(out + "/table2.json", passageJson(rows));
  }
  sim::writeTextFile(out + "/poses.csv", posesCsv(part.verdicts));
  if (o.budget.pictures != 0) {
    part.pictures = drawFailures(plan, part.verdicts, out, o.budget.pictures,
                                 detection ? FailureKind::Detection : FailureKind::Passage);
  }
  return part;
}

// The pictures a part drew, as Markdown images (the first few).
std::string pictureLinks(const ReproduceOptions& o, const EvalPart& part, int most) {
  const fs::path folder = fs::path(o.out) / part.dir / "failures";
  std::vector<std::string> names;
  if (fs::exists(folder)) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  std::ostringstream md;
  md << part.pictures << " failure pictures in `" << part.dir << "/failures/`";
  if (names.empty()) return md.str() + ".\n";
  md << "; the first " << std::min<int>(most, static_cast<int>(names.size())) << ":\n\n";
  for (int i = 0; i < most && i < static_cast<int>(names.size()); ++i) {
    md << "![" << names[i] << "](" << part.dir << "/failures/" << names[i] << ")\n";
  }
  return md.str();
}

}  // namespace

const ReproduceBudget* reproduceBudget(const std::string& name) {
  // small: CI's, 4 maps + 4 mazes x 8 poses, 2 seeds of Table III. full:
  // the paper's scale, 2 building maps and 100 mazes (25 a style) x 50 poses,
  // 20 seeds (the paper: 5 runs).
  static const ReproduceBudget budgets[] = {{"small", 8, 1, 4, "1-2", 2}, {"full", 50, 25, 6, "1-20", 25}};
  for (const ReproduceBudget& b : budgets) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::vector<ReproduceFigure> reproduce(const ReproduceOptions& o) {
  // Everything the tables read, before anything is written.
  std::vector<std::string> maps;
  for (const char* m : kMaps) {
    const std::string path = (fs::path(o.repo) / m).string();
    if (!fs::exists(path)) {
      throw sim::InputError(path, 0, "--repo", "is not there: --repo must name Lookout's checkout");
    }
    sim::loadRosMap(path);
    maps.push_back(path);
  }
  const std::string corridor = (fs::path(o.repo) / kCorridor).string();
  if (!fs::exists(corridor)) {
    throw sim::InputError(corridor, 0, "--repo", "is not there: --repo must name Lookout's checkout");
  }
  SweepSpec spec;
  spec.scenarios = {corridor};
  spec.profiles.assign(std::begin(kProfiles), std::end(kProfiles));
  spec.seeds = parseSeeds(o.budget.seeds, "--budget");
  const LoadedSweep sweep = loadSweep(spec);
  std::error_code error;
  fs::create_directories(o.out, error);
  if (error) throw sim::InputError(o.out, 0, "--out", "cannot create the output folder: " + error.message());

  std::vector<ReproduceFigure> figures;
  std::ostringstream md;
  md << "# Lookout reproduces the paper\n\n"
     << "Budget `" << o.budget.name << "`: " << o.budget.poses << " poses per map on "
     << "scenarios/maps/office and ward and " << o.budget.mazes_per_style << " maze(s) of each of the 4 styles (size "
     << o.budget.maze_size << ", seed " << o.seed << "); Table III over seeds " << o.budget.seeds
     << ". The paper counted Tables I and II by hand (200 poses); Lookout counts them against its automatic "
        "ground truth (groundtruth/). Each section gives the command that writes the same folder.\n\n";

  // Table I.
  const EvalPart gap = runEvalPart(o, maps, "table1_gap_line", true, "gap_line");
  const EvalPart nearest = runEvalPart(o, maps, "table1_nearest_hidden", true, "nearest_hidden");
  const DetectionRow g = detectionRows(gap.verdicts).back();
  const DetectionRow n = detectionRows(nearest.verdicts).back();
  figures.push_back({"I", "accuracy (gap_line)", 0.7685, g.accuracy()});
  figures.push_back({"I", "accuracy with overlaps (gap_line)", 0.8916, g.accuracyWithOverlaps()});
  figures.push_back({"I", "accuracy (nearest_hidden)", 0.7685, n.accuracy()});
  figures.push_back({"I", "accuracy with overlaps (nearest_hidden)", 0.8916, n.accuracyWithOverlaps()});
  md << "## Table I: invisible humans\n\n"
     << "| placement | detections | accuracy | paper | with overlaps | paper | recall (not in the paper) |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n"
     << "| gap_line (the paper's Algorithm 1, default) | " << g.detections << " | " << percent(g.accuracy())
     << " | 76.85 % | " << percent(g.accuracyWithOverlaps()) << " | 89.16 % | " << percent(g.recall()) << " ("
     << g.found << " / " << g.emergence << ") |\n"
     << "| nearest_hidden (Lookout) | " << n.detections << " | " << percent(n.accuracy()) << " | 76.85 % | "
     << percent(n.accuracyWithOverlaps()) << " | 89.16 % | " << percent(n.recall()) << " (" << n.found << " / "
     << n.emergence << ") |\n\n"
     << "Per map set: `table1_gap_line/table1.md`, `table1_nearest_hidden/table1.md`.\n\n"
     << "```\n" << gap.command << "\n" << nearest.command << "\n```\n\n"
     << pictureLinks(o, gap, 3) << "\n";

  // Table II.
  const EvalPart paper = runEvalPart(o, maps, "table2_paper", false, "paper");
  const EvalPart corners = runEvalPart(o, maps, "table2_corners", false, "corners");
  const PassageRow p = passageRows(paper.verdicts).back();
  const PassageRow c = passageRows(corners.verdicts).back();
  figures.push_back({"II", "passage kind right (paper rule)", 0.625, p.rightRate()});
  figures.push_back({"II", "passage kind right (corners rule)", 0.625, c.rightRate()});
  md << "## Table II: passages\n\n"
     << "The paper's 62.5 % is its passage accuracy over 200 poses; Lookout's is the right kind at the poses that "
        "face a passage within 3 m, and beside it the false passages at poses with none (goals, issue 12: at "
        "least 85 %, at most 5 %).\n\n"
     << "| rule | facing a passage | right kind | paper | no passage | false |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: |\n"
     << "| paper (section III-B, default) | " << p.facing << " | " << percent(p.rightRate()) << " | 62.50 % | "
     << p.none << " | " << percent(p.falseRate()) << " |\n"
     << "| corners (Lookout) | " << c.facing << " | " << percent(c.rightRate()) << " | 62.50 % | " << c.none << " | "
     << percent(c.falseRate()) << " |\n\n"
     << "Per map set and the confusion tables: `table2_paper/table2.md`, `table2_corners/table2.md`.\n\n"
     << "```\n" << paper.command << "\n" << corners.command << "\n```\n\n"
     << pictureLinks(o, paper, 3) << "\n";

  // Table III.
  const std::string t3 = (fs::path(o.out) / "table3").string();
  SweepOptions sweep_options;
  sweep_options.jobs = o.jobs;
  const SweepOutcome outcome = runSweep(sweep, t3, sweep_options);
  const std::vector<RunResult> results = readResults(sweep.plan, t3);
  writeSweepOutputs(sweep.plan, results, t3, true);
  std::map<std::string, std::vector<double>> distances;
  for (const RunResult& r : results) {
    if (const auto d = r.metric("min_human_distance_m")) distances[r.key.profile].push_back(*d);
  }
  md << "## Table III: the sudden emergence (corridor)\n\n"
     << "Minimum human-robot distance, mean over the seeds (the paper: 5 runs each).\n\n"
     << "| planner | runs | Lookout | 95 % CI | paper |\n| --- | ---: | ---: | --- | ---: |\n";
  for (int i = 0; i < 3; ++i) {
    const SampleStats s = sampleStats(distances[kProfiles[i]]);
    figures.push_back({"III", std::string("min human distance, ") + kProfiles[i], kPaperTable3[i], s.mean});
    const std::string ci = s.ci95_low ? "[" + metres(*s.ci95_low) + ", " + metres(*s.ci95_high) + "]" : "(one run)";
    md << "| " << kProfiles[i] << " | " << s.n << " | " << metres(s.mean) << " | " << ci << " | "
       << metres(kPaperTable3[i]) << " |\n";
  }
  const double smb = figures[figures.size() - 3].lookout, cohan = figures[figures.size() - 2].lookout,
               invisible = figures.back().lookout;
  md << "\nThe paper's ordering, smb < cohan < cohan-invisible: "
     << (smb < cohan && cohan < invisible ? "holds" : "**does not hold**") << " (" << metres(smb) << " < "
     << metres(cohan) << " < " << metres(invisible) << ").\n";
  md << "\n" << outcome.failures.size() << " runs failed. All metrics: `table3/table.md`; the distributions: "
     << "![min human distance](table3/min_human_distance_m.png)\n\n"
     << "```\nlookout sweep " << kCorridor << " --planner smb,cohan,cohan-invisible --seeds " << o.budget.seeds
     << " --out OUT/table3\n```\n\n"
     << "The whole report: `lookout reproduce --budget " << o.budget.name << " --seed " << o.seed
     << " --out OUT` from the checkout.\n";
  sim::writeTextFile((fs::path(o.out) / "REPORT.md").string(), md.str());
  return figures;
}

}  // namespace lookout::experiments
