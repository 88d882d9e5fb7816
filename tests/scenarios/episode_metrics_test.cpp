// The metrics of a whole episode agree with its log.csv, row by row: the
// least time to collision is the least of the `ttc` column, and each first
// sight is the first row whose `seen` or `sees_robot` reads 1, with that
// row's distance. And a person who cannot see the robot feels no force from
// it (the social force model reacts to the robot only once seen).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;

using Row = std::map<std::string, std::string>;

std::vector<Row> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    Row row;
    size_t i = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++i) row[header.at(i)] = cell;
    rows.push_back(row);
  }
  return rows;
}

double value(const Row& row, const std::string& key) {
  const std::string& text = row.at(key);
  return text == "inf" ? std::numeric_limits<double>::infinity() : std::stod(text);
}

struct LoggedRun {
  Summary summary;
  std::vector<Row> rows;
};

LoggedRun runWithLog(const Scenario& scenario, const std::string& planner) {
  TempDir dir;
  EpisodeOptions options;
  options.canonical = true;
  options.planner = planner;
  Episode episode(scenario, options);
  const std::string path = (dir.path() / "log.csv").string();
  CsvLog log(path);
  episode.addObserver(&log);
  LoggedRun run;
  run.summary = episode.run();
  run.rows = readCsv(path);
  return run;
}

TEST(EpisodeMetrics, TimeToCollisionAndFirstSightsAreThoseOfTheLog) {
  const LoggedRun run = runWithLog(loadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/corridor.yaml"),
                             "smb");
  ASSERT_FALSE(run.rows.empty());
  double least = std::numeric_limits<double>::infinity();
  const Row* seen = nullptr;
  const Row* sees = nullptr;
  for (const Row& row : run.rows) {
    least = std::min(least, value(row, "ttc"));
    EXPECT_EQ(value(row, "ttc"), value(row, "h0_ttc"));  // one person: the least is hers
    EXPECT_EQ(value(row, "radius"), 0.34);
    if (seen == nullptr && row.at("h0_seen") == "1") seen = &row;
    if (sees == nullptr && row.at("h0_sees_robot") == "1") sees = &row;
  }
  // The log prints 6 decimals.
  EXPECT_NEAR(run.summary.min_time_to_collision_s, least, 1e-6);
  ASSERT_NE(seen, nullptr);
  ASSERT_NE(sees, nullptr);
  const HumanMetrics& h = run.summary.humans.at(0);
  EXPECT_NEAR(h.robot_saw.time_s, value(*seen, "time"), 1e-9);
  EXPECT_NEAR(h.robot_saw.distance_m, value(*seen, "h0_distance"), 1e-6);
  EXPECT_NEAR(h.robot_saw.robot_speed, std::abs(value(*seen, "v")), 1e-6);
  EXPECT_NEAR(h.person_saw.time_s, value(*sees, "time"), 1e-9);
  EXPECT_NEAR(h.person_saw.distance_m, value(*sees, "h0_distance"), 1e-6);
}

TEST(EpisodeMetrics, APersonWhoCannotSeeTheRobotFeelsNoForceFromIt) {
  Scenario scenario = loadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/corridor.yaml");
  const LoggedRun seeing = runWithLog(scenario, "simple");
  ASSERT_TRUE(seeing.summary.humans.at(0).person_saw.happened);
  EXPECT_GT(seeing.summary.social_force_on_humans_m_s, 0.0);
  // Sight 1 cm long: the robot is never that close.
  scenario.humans.at(0).sight_range = 0.01;
  const LoggedRun blind = runWithLog(scenario, "simple");
  for (const Row& row : blind.rows) EXPECT_EQ(row.at("h0_sees_robot"), "0");
  EXPECT_FALSE(blind.summary.humans.at(0).person_saw.happened);
  EXPECT_EQ(blind.summary.social_force_on_humans_m_s, 0.0);
  EXPECT_EQ(blind.summary.social_work_on_humans, 0.0);
}

}  // namespace
}  // namespace lookout::scenarios
