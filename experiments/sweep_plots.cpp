#include "lookout/experiments/sweep_plots.hpp"

#include <filesystem>
#include <limits>

#include "lookout/render/distribution_plot.hpp"

namespace lookout::experiments {

namespace {

struct Figure {
  const char* metric;
  const char* title;
  const char* y_label;
};

const Figure kFigures[] = {
    {"min_human_distance_m", "Minimum human-robot distance (centre to centre)", "m"},
    {"time_to_goal_s", "Time to goal (runs that reached it)", "s"},
};

}  // namespace

std::vector<std::string> writeSweepPlots(const SweepPlan& plan, const std::vector<RunResult>& results,
                                         const std::string& dir) {
  const std::vector<GridPoint> points = plan.points();
  std::vector<std::string> written;
  for (const Figure& figure : kFigures) {
    render::DistributionPlot plot;
    plot.title = figure.title;
    plot.y_label = figure.y_label;
    for (size_t s = 0; s < plan.scenarios.size(); ++s) {
      render::DistributionGroup group;
      group.label = plan.scenarios[s].name;
      for (const auto& r : results) {
        if (r.key.scenario != static_cast<int>(s)) continue;
        std::string label = r.key.profile;
        if (!plan.grid.empty()) label += " " + pointLabel(points[r.key.point]);
        if (group.series.empty() || group.series.back().label != label) group.series.push_back({label, {}});
        if (!r.complete) continue;
        group.series.back().values.push_back(
            r.metric(figure.metric).value_or(std::numeric_limits<double>::quiet_NaN()));
      }
      plot.groups.push_back(std::move(group));
    }
    // writeDistributionPlot writes a temporary file and renames it: the figure is whole or absent.
    const std::string path = (std::filesystem::path(dir) / (std::string(figure.metric) + ".png")).string();
    render::writeDistributionPlot(plot, path);
    written.push_back(path);
  }
  return written;
}

}  // namespace lookout::experiments
