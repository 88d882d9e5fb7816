// The sensor registry: every line builds from the defaults and senses a
// hand-worked case; sensorFields() is the registry's blocks; and a sensor
// defined here, added to a copy of the registry, reaches the result with
// nothing else changed.

#include "lookout/perception/sensors/sensor_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "lookout/perception/perception.hpp"
#include "lookout/sim/programmer_error.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;

// A 4 x 3 m room with a one-cell wall: the free interior is
// [0.1, 3.9] x [0.1, 2.9], every face on a cell boundary, so ranges to the
// walls are exact.
sim::OccupancyGrid room() { return test_worlds::walledGrid(4.0, 3.0); }

// What a sensor of the registry reads in the room with the robot at (1, 1.5)
// facing +x and one human of radius 0.3 at (2.5, 1.5), straight ahead.
struct WorkedCase {
  const char* sensor;
  std::function<void(const PerceptionResult&)> check;
};

const std::vector<WorkedCase>& workedCases() {
  static const std::vector<WorkedCase> cases = {
      // 721 rays from -135 deg, 0.375 deg apart: ray 360 points straight
      // ahead. It meets the human's disc at 2.5 - 0.3 - 1.0 = 1.2 m. Ray 600
      // (+90 deg) points at +y: 2.9 - 1.5 = 1.4 m to the top face. Default
      // noise 0.01 m: 5 deviations of slack.
      {"lidar",
       [](const PerceptionResult& r) {
         ASSERT_EQ(r.full_scan.ranges.size(), 721u);
         EXPECT_NEAR(r.full_scan.ranges[360], 1.2, 0.05);
         EXPECT_EQ(r.full_scan.hit_human[360], 0);
         EXPECT_NEAR(r.full_scan.ranges[600], 1.4, 0.05);
         EXPECT_EQ(r.full_scan.hit_human[600], -1);
       }},
      // 1081 rays from -135 deg, 0.25 deg apart: ray 540 points straight
      // ahead and, seeing the static map only, passes the human to the right
      // face, 3.9 - 1.0 = 2.9 m. Ray 900 (+90 deg): 1.4 m. No noise.
      {"map_scan",
       [](const PerceptionResult& r) {
         ASSERT_EQ(r.map_scan.ranges.size(), 1081u);
         EXPECT_NEAR(r.map_scan.ranges[540], 2.9, 1e-9);
         EXPECT_NEAR(r.map_scan.ranges[900], 1.4, 1e-9);
         EXPECT_TRUE(r.map_scan.hit_human.empty());
       }},
  };
  return cases;
}

TEST(SensorRegistryTest, NamesAreUniqueAndEachIsABlockOfTheSensorKeys) {
  std::vector<std::string> names;
  for (const SensorEntry& line : sensorRegistry()) {
    EXPECT_EQ(std::count(names.begin(), names.end(), line.name), 0) << line.name << " twice";
    names.push_back(line.name);
    const sim::FieldSpec* block = sensorFields().find(line.name);
    ASSERT_NE(block, nullptr) << line.name;
    EXPECT_NE(block->block, nullptr) << line.name << " is not a block";
  }
  // robot.sensors holds the registry's blocks and nothing else, in its order.
  std::vector<std::string> keys;
  for (const sim::FieldSpec& spec : sensorFields().fields()) keys.push_back(spec.key);
  EXPECT_EQ(keys, names);
  EXPECT_EQ(sensorFields().find("map_scan")->block, &lidarFields());
}

TEST(SensorRegistryTest, EachSensorBuildsFromItsDefaultsAndSensesItsWorkedCase) {
  const GridRayCaster map(room());
  const std::vector<HumanCircle> humans{{Vec2(2.5, 1.5), 0.3, 0}};
  const SensorInput input{0.0, Pose2{1.0, 1.5, 0.0}, humans, map};
  for (const SensorEntry& line : sensorRegistry()) {
    const auto worked = std::find_if(workedCases().begin(), workedCases().end(),
                                     [&](const WorkedCase& c) { return line.name == c.sensor; });
    ASSERT_NE(worked, workedCases().end()) << "no worked case for the sensor '" << line.name << "'";
    const std::unique_ptr<Sensor> sensor = line.make(PerceptionConfig{});
    EXPECT_STREQ(sensor->name(), line.name.c_str());
    PerceptionResult result;
    sim::Rng rng(3);
    sensor->sense(input, rng, result);
    SCOPED_TRACE(line.name);
    worked->check(result);
  }
}

// A test-only sensor: four short rays of the lidar model, a bumper ring that
// reads how near the walls are behind, right of, ahead of and left of the
// robot, up to 0.5 m. Its reading goes to the result's extra scans.
class BumperRing final : public Sensor {
 public:
  BumperRing() : ring_(ringConfig()) {}

  const char* name() const override { return "bumper"; }
  void sense(const SensorInput& input, sim::Rng& /*rng*/, PerceptionResult& result) const override {
    result.extra_scans[name()] = ring_.mapScan(input.map, input.robot);
  }

 private:
  // A full circle of 4 rays starts at -180 deg in 90 deg steps.
  static LidarConfig ringConfig() {
    LidarConfig c;
    c.rays = 4;
    c.fov = 2.0 * sim::kPi;
    c.range_max = 0.5;
    c.range_noise_stddev = 0.0;
    return c;
  }

  Lidar ring_;
};

std::vector<SensorEntry> registryWithBumper() {
  std::vector<SensorEntry> registry = sensorRegistry();
  // No config block of its own: a test sensor has no member in PerceptionConfig.
  registry.push_back({"bumper", [](sim::FieldListOf<PerceptionConfig>&) {},
                      [](const PerceptionConfig&) -> std::unique_ptr<Sensor> { return std::make_unique<BumperRing>(); }});
  return registry;
}

TEST(SensorRegistryTest, ASensorAddedToACopyOfTheRegistryReachesTheResult) {
  const sim::DistanceField field(room());
  Perception with_bumper(PerceptionConfig{}, field, registryWithBumper());
  Perception without(PerceptionConfig{}, field);
  ASSERT_EQ(with_bumper.sensors().size(), sensorRegistry().size() + 1);
  EXPECT_STREQ(with_bumper.sensors().back()->name(), "bumper");

  // Robot at (0.4, 0.5) facing +x: the back face x = 0.1 is 0.3 m away, the
  // bottom face y = 0.1 is 0.4 m to the right; ahead (3.5 m) and to the left
  // (2.4 m) are past the 0.5 m reach.
  const Pose2 robot{0.4, 0.5, 0.0};
  const std::vector<HumanCircle> humans{{Vec2(2.5, 1.5), 0.3, 0}};
  sim::Rng a(11);
  sim::Rng b(11);
  const PerceptionResult r = with_bumper.update(0.0, robot, humans, a);
  const PerceptionResult plain = without.update(0.0, robot, humans, b);
  ASSERT_EQ(r.extra_scans.count("bumper"), 1u);
  const Scan& ring = r.extra_scans.at("bumper");
  ASSERT_EQ(ring.ranges.size(), 4u);
  const double expected[] = {0.3, 0.4, 0.5, 0.5};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(ring.ranges[i], expected[i], 1e-9) << "ray " << i;

  // Sensing after the registry's own sensors and drawing nothing, it leaves
  // every other reading, and the draws after it, as they were.
  EXPECT_TRUE(plain.extra_scans.empty());
  EXPECT_EQ(r.full_scan.ranges, plain.full_scan.ranges);
  EXPECT_EQ(r.map_scan.ranges, plain.map_scan.ranges);
  ASSERT_EQ(r.humans.size(), plain.humans.size());
  for (std::size_t i = 0; i < r.humans.size(); ++i) EXPECT_EQ(r.humans[i].position, plain.humans[i].position);
  EXPECT_EQ(a.next(), b.next());
}

TEST(SensorRegistryTest, ALineWhoseSensorReportsAnotherNameIsAProgrammersError) {
  std::vector<SensorEntry> registry = registryWithBumper();
  registry.back().name = "bumpers";
  EXPECT_THROW(makeSensors(PerceptionConfig{}, registry), sim::ProgrammerError);
}

TEST(SensorRegistryTest, PerceptionNeedsTheMapScanItsDetectorsRead) {
  const sim::DistanceField field(room());
  std::vector<SensorEntry> registry = sensorRegistry();
  registry.erase(std::remove_if(registry.begin(), registry.end(),
                                [](const SensorEntry& line) { return line.name == "map_scan"; }),
                 registry.end());
  EXPECT_THROW({ const Perception perception(PerceptionConfig{}, field, registry); }, sim::ProgrammerError);
}

}  // namespace
}  // namespace lookout::perception
