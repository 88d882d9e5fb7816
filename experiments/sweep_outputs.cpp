#include "lookout/experiments/sweep_outputs.hpp"

#include <filesystem>

#include "lookout/experiments/sweep_plots.hpp"
#include "lookout/experiments/sweep_tables.hpp"
#include "lookout/sim/text_file.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {

namespace fs = std::filesystem;

OutputFiles writeSweepOutputs(const SweepPlan& plan, const std::vector<RunResult>& results, const std::string& dir,
                              bool plots) {
  OutputFiles files;
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (fs::path(dir) / name).string();
    sim::writeTextFile(path, text);
    files.written.push_back(path);
  };
  const std::vector<GroupStats> groups = groupStats(results);
  write("runs.csv", runsCsv(plan, results));
  write("table.md", tableMarkdown(plan, groups));
  write("table.csv", tableCsv(plan, groups));
  write("table.json", tableJson(plan, groups));
  if (plots) {
    for (const auto& path : writeSweepPlots(plan, results, dir)) files.written.push_back(path);
  }
  return files;
}

OutputFiles mergeSweeps(const std::vector<std::string>& dirs, const std::string& out, bool plots) {
  if (dirs.empty()) throw sim::InputError("lookout sweep merge", 0, "", "give the folders of the shards to merge");
  std::vector<std::pair<SweepPlan, Shard>> plans;
  for (const auto& dir : dirs) {
    plans.push_back(readPlanJson((fs::path(dir) / "sweep.json").string()));
    if (!samePlan(plans.front().first, plans.back().first)) {
      throw sim::InputError((fs::path(dir) / "sweep.json").string(), 0, "",
                            "another sweep than " + dirs.front() + " (other scenarios, profiles, seeds or grid)");
    }
  }
  const SweepPlan& plan = plans.front().first;
  std::vector<std::vector<RunResult>> found;
  for (const auto& dir : dirs) found.push_back(readResults(plan, dir));

  std::vector<RunResult> merged;
  for (const auto& key : plan.runs()) {
    // The owning shard's result first, then any folder's complete one.
    const RunResult* pick = nullptr;
    for (size_t d = 0; d < dirs.size(); ++d) {
      const RunResult& r = found[d][key.index];
      if (plans[d].second.contains(key.index) && (r.complete || r.failed)) pick = &r;
    }
    for (size_t d = 0; d < dirs.size() && (pick == nullptr || !pick->complete); ++d) {
      if (found[d][key.index].complete) pick = &found[d][key.index];
    }
    if (pick == nullptr) {
      std::string owners;
      for (size_t d = 0; d < dirs.size(); ++d) {
        if (plans[d].second.contains(key.index)) owners += (owners.empty() ? "" : ", ") + dirs[d];
      }
      throw sim::InputError(runFolder(plan, key), 0, "",
                            "no folder holds this run" +
                                (owners.empty() ? std::string(" (no shard given owns it: a shard folder is missing)")
                                                : " (its shard " + owners + " did not finish it)"));
    }
    merged.push_back(*pick);
  }
  std::error_code error;
  fs::create_directories(out, error);
  if (!fs::is_directory(out)) throw sim::InputError(out, 0, "--out", "cannot create the output folder: " + error.message());
  sim::writeTextFile((fs::path(out) / "sweep.json").string(), planJson(plan, Shard{}));
  return writeSweepOutputs(plan, merged, out, plots);
}

}  // namespace lookout::experiments
