#include "lookout/scenarios/csv_log.hpp"

#include "lookout/scenarios/time_to_collision.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace lookout::scenarios {

namespace {
void append(std::string& out, const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  out += buffer;
}

// A time to collision: inf when the two are not on a collision course.
void appendTime(std::string& out, double value) {
  if (std::isfinite(value)) {
    append(out, ",%.6f", value);
  } else {
    out += ",inf";
  }
}
}  // namespace

std::string csvHeader(size_t humans) {
  std::string header = "time,x,y,yaw,v,w,cmd_v,cmd_w,mode,planner_ok,visible_humans,invisible_humans,passage,collisions_human,collisions_static,radius,ttc";
  for (size_t i = 0; i < humans; ++i) {
    const std::string h = "h" + std::to_string(i);
    header += "," + h + "_x," + h + "_y," + h + "_vx," + h + "_vy," + h + "_active," + h + "_radius," + h +
              "_distance," + h + "_ttc," + h + "_seen," + h + "_sees_robot";
  }
  return header;
}

std::string csvRow(const StepRecord& r) {
  std::string row;
  append(row, "%.3f", r.time);
  append(row, ",%.6f", r.robot.x);
  append(row, ",%.6f", r.robot.y);
  append(row, ",%.6f", r.robot.yaw);
  append(row, ",%.6f", r.twist.v);
  append(row, ",%.6f", r.twist.w);
  append(row, ",%.6f", r.command.v);
  append(row, ",%.6f", r.command.w);
  row += std::string(",") + planner::plannerModeName(r.mode) + (r.planner_ok ? ",1" : ",0");
  row += "," + std::to_string(r.perception.visibleCount());
  row += "," + std::to_string(r.perception.invisible_humans.size());
  row += std::string(",") + perception::passageName(r.perception.passage.kind);
  row += "," + std::to_string(r.contacts.robot_human) + "," + std::to_string(r.contacts.robot_wall);
  append(row, ",%.6f", r.robot_radius);
  appendTime(row, minTimeToCollision(r));
  for (size_t i = 0; i < r.humans.size(); ++i) {
    const HumanRecord& h = r.humans[i];
    append(row, ",%.6f", h.position.x());
    append(row, ",%.6f", h.position.y());
    append(row, ",%.6f", h.velocity.x());
    append(row, ",%.6f", h.velocity.y());
    row += h.active ? ",1" : ",0";
    append(row, ",%.6f", h.radius);
    append(row, ",%.6f", (h.position - r.robot.position()).norm());
    appendTime(row, timeToCollision(r, i));
    row += h.visible ? ",1" : ",0";
    row += h.sees_robot ? ",1" : ",0";
  }
  return row;
}

CsvLog::CsvLog(std::string path) : path_(std::move(path)), temporary_(path_ + ".part") {}

CsvLog::~CsvLog() {
  if (file_ != nullptr) {  // the episode did not end normally: leave nothing half-written
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
}

void CsvLog::begin(const EpisodeInfo& info) {
  (void)info;
  file_ = std::fopen(temporary_.c_str(), "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write " + temporary_);
}

void CsvLog::step(const StepRecord& record) {
  if (record.index == 0) std::fprintf(file_, "%s\n", csvHeader(record.humans.size()).c_str());
  std::fprintf(file_, "%s\n", csvRow(record).c_str());
}

void CsvLog::end(const EpisodeEnd& end) {
  (void)end;
  const bool ok = std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) {
    std::remove(temporary_.c_str());
    throw std::runtime_error("cannot write " + path_);
  }
  std::filesystem::rename(temporary_, path_);
}

}  // namespace lookout::scenarios
