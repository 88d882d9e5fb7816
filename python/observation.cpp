#include "observation.hpp"

#include <cmath>
#include <initializer_list>

#include <pybind11/numpy.h>

namespace lookout::python {

namespace py = pybind11;

namespace {

using Array = py::array_t<double>;

Array vector(std::initializer_list<double> values) {
  Array array(static_cast<py::ssize_t>(values.size()));
  double* out = array.mutable_data();
  for (double v : values) *out++ = v;
  return array;
}

Array table(size_t rows, size_t columns) {
  return Array({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
}

double wrapAngle(double angle) { return std::atan2(std::sin(angle), std::cos(angle)); }

const perception::TrackedHuman* track(const perception::PerceptionResult* sensed, int id) {
  if (sensed == nullptr) return nullptr;
  for (const auto& tracked : sensed->humans) {
    if (tracked.id == id) return &tracked;
  }
  return nullptr;
}

void addScan(py::dict& obs, const planner::LocalPlannerInput& input) {
  const perception::Scan* scan = input.perception != nullptr ? &input.perception->full_scan : nullptr;
  const size_t rays = scan != nullptr ? scan->ranges.size() : 0;
  Array ranges(static_cast<py::ssize_t>(rays));
  Array angles(static_cast<py::ssize_t>(rays));
  if (rays > 0) {
    // The sensor's angles turned into the robot's frame.
    const double offset = wrapAngle(scan->sensor_pose.yaw - input.robot.pose.yaw);
    for (size_t i = 0; i < rays; ++i) {
      ranges.mutable_at(i) = scan->ranges[i];
      angles.mutable_at(i) = scan->angle(static_cast<int>(i)) + offset;
    }
  }
  obs["scan"] = ranges;
  obs["scan_angles"] = angles;
  obs["scan_range_max"] = scan != nullptr ? scan->range_max : 0.0;
}

Array people(const planner::LocalPlannerInput& input) {
  Array rows = table(input.humans.size(), 8);
  auto out = rows.mutable_unchecked<2>();
  for (size_t i = 0; i < input.humans.size(); ++i) {
    const planner::PlannedHuman& h = input.humans[i];
    const perception::TrackedHuman* tracked = track(input.perception, h.id);
    const double values[8] = {static_cast<double>(h.id), h.position.x(), h.position.y(), h.velocity.x(),
                              h.velocity.y(), h.radius, tracked != nullptr && tracked->visible ? 1.0 : 0.0,
                              tracked != nullptr ? tracked->time_since_seen : 0.0};
    for (int c = 0; c < 8; ++c) out(static_cast<py::ssize_t>(i), c) = values[c];
  }
  return rows;
}

Array invisibleHumans(const planner::LocalPlannerInput& input) {
  Array rows = table(input.invisible_humans.size(), 4);
  auto out = rows.mutable_unchecked<2>();
  for (size_t i = 0; i < input.invisible_humans.size(); ++i) {
    const planner::InvisibleHuman& h = input.invisible_humans[i];
    const auto r = static_cast<py::ssize_t>(i);
    out(r, 0) = h.position.x();
    out(r, 1) = h.position.y();
    out(r, 2) = h.yaw;
    out(r, 3) = h.radius;
  }
  return rows;
}

Array globalPath(const planner::LocalPlannerInput& input) {
  const size_t points = input.global_path != nullptr ? input.global_path->size() : 0;
  Array rows = table(points, 2);
  auto out = rows.mutable_unchecked<2>();
  for (size_t i = 0; i < points; ++i) {
    out(static_cast<py::ssize_t>(i), 0) = (*input.global_path)[i].x();
    out(static_cast<py::ssize_t>(i), 1) = (*input.global_path)[i].y();
  }
  return rows;
}

}  // namespace

py::dict observation(const planner::LocalPlannerInput& input) {
  py::dict obs;
  const planner::RobotState& robot = input.robot;
  obs["time"] = input.time;
  obs["robot"] = vector({robot.pose.x, robot.pose.y, robot.pose.yaw, robot.twist.v, robot.twist.w});
  obs["goal"] = vector({input.goal.x, input.goal.y, input.goal.yaw});
  addScan(obs, input);
  obs["people"] = people(input);
  obs["invisible_humans"] = invisibleHumans(input);
  obs["global_path"] = globalPath(input);
  obs["passage"] = perception::passageName(input.passage.kind);
  return obs;
}

}  // namespace lookout::python
