#pragma once
// log.csv: one row per recorded control step. Columns: time, the robot's
// pose and measured twist, the planner's mode and health, what perception
// saw (visible and invisible humans, passage), the collisions so far (robot
// with humans, robot with walls), the robot's radius and its time to
// collision (the least over the humans, inf when on no collision course;
// scenarios/time_to_collision.hpp), then for each human (h0_x, h0_y, ...)
// x, y, vx, vy, active, radius, the centre distance to the robot, the time
// to collision, seen (by the robot's tracker) and sees_robot (the person's
// view cone and line of sight). Written to a temporary file and renamed
// when the episode ends, so that it is whole or absent.

#include <cstdio>
#include <string>

#include "lookout/scenarios/episode_observer.hpp"

namespace lookout::scenarios {

class CsvLog : public EpisodeObserver {
 public:
  explicit CsvLog(std::string path);
  ~CsvLog() override;

  void begin(const EpisodeInfo& info) override;
  void step(const StepRecord& record) override;
  void end(const EpisodeEnd& end) override;

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
};

// The CSV row of a record, as written (for tests and hashing).
std::string csvHeader(size_t humans);
std::string csvRow(const StepRecord& record);

}  // namespace lookout::scenarios
