// The text and CSV forms of a step (see step_text.hpp).

#include "lookout/scenarios/step_text.hpp"

#include <cstdio>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/planner_mode.hpp"

namespace lookout::scenarios {

namespace {

// printf into a std::string.
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  const int n = std::snprintf(nullptr, 0, pattern, args...);
  std::string out(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(out.data(), out.size() + 1, pattern, args...);
  return out;
}

std::string point(const sim::Vec2& p) { return format("(%.3f, %.3f)", p.x(), p.y()); }

double planDuration(const StepRecord& r) { return r.plan.empty() ? 0.0 : r.plan.back().t; }

}  // namespace

std::string stepText(const StepRecord& r, const StepTextOptions& options) {
  std::string out = format("t %.2f  robot (%.3f, %.3f, %.3f)  twist (%.3f, %.3f)  command (%.3f, %.3f)  %s%s\n",
                           r.time, r.robot.x, r.robot.y, r.robot.yaw, r.twist.v, r.twist.w, r.command.v, r.command.w,
                           planner::plannerModeName(r.mode), r.planner_ok ? "" : "  FAILED (fallback command)");
  if (r.plan.empty()) {
    out += "  plan: none\n";
  } else {
    out += format("  plan: %zu poses, %.2f s, ends at ", r.plan.size(), planDuration(r)) +
           point(r.plan.back().pose.position()) + "\n";
  }
  if (options.band) {
    for (const planner::TimedPose& p : r.plan) {
      out += format("    %6.2f  (%.3f, %.3f, %.3f)\n", p.t, p.pose.x, p.pose.y, p.pose.yaw);
    }
  }
  if (!r.plan_costs.empty()) {
    double sum = 0.0;
    std::string terms;
    for (const planner::TermCost& c : r.plan_costs) {
      sum += c.cost;
      terms += format("%s%s %.2f", terms.empty() ? "" : ", ", c.name.c_str(), c.cost);
    }
    out += "  costs: " + terms + format("; sum %.2f\n", sum);
  }
  for (const perception::TrackedHuman& h : r.perception.humans) {
    out += format("  tracked #%d at ", h.id) + point(h.position) + " moving " + point(h.velocity) +
           (h.visible ? ", seen\n" : format(", unseen for %.1f s (within %.2f m)\n", h.time_since_seen, h.uncertainty));
  }
  for (std::size_t i = 0; i < r.humans.size(); ++i) {
    const HumanRecord& h = r.humans[i];
    out += format("  human #%zu at ", i) + point(h.position) + " moving " + point(h.velocity) +
           (h.active ? "" : ", waiting") + (h.visible ? ", in view" : "") + (h.sees_robot ? ", sees the robot" : "") +
           "\n";
  }
  if (!r.perception.invisible_humans.empty()) {
    std::string spots;
    for (const perception::InvisibleHuman& h : r.perception.invisible_humans) {
      spots += (spots.empty() ? "" : ", ") + point(h.position);
    }
    out += "  invisible humans: " + spots + "\n";
  }
  if (r.perception.passage.kind != perception::PassageKind::None) {
    out += format("  passage: %s, %.2f m wide\n", perception::passageName(r.perception.passage.kind),
                  r.perception.passage.width);
  }
  return out;
}

std::string stepCsvHeader(const std::vector<std::string>& cost_terms) {
  std::string out = "time,x,y,yaw,v,w,cmd_v,cmd_w,mode,planner_ok,plan_poses,plan_duration";
  for (const std::string& name : cost_terms) out += ",cost_" + name;
  return out + "\n";
}

std::string stepCsvRow(const StepRecord& r, const std::vector<std::string>& cost_terms) {
  std::string out = format("%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%d,%zu,%.6f", r.time, r.robot.x, r.robot.y,
                           r.robot.yaw, r.twist.v, r.twist.w, r.command.v, r.command.w,
                           planner::plannerModeName(r.mode), r.planner_ok ? 1 : 0, r.plan.size(), planDuration(r));
  for (const std::string& name : cost_terms) {
    out += ",";
    for (const planner::TermCost& c : r.plan_costs) {
      if (c.name == name) {
        out += format("%.6f", c.cost);
        break;
      }
    }
  }
  return out + "\n";
}

}  // namespace lookout::scenarios
