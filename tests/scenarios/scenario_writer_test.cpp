// `lookout config --print` and the reference: the resolved scenario written
// from the field lists reads back to the same scenario, and the committed
// docs/scenario-reference.md is what the lists generate.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_writer.hpp"

namespace lookout::scenarios {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

class LibraryScenario : public ::testing::TestWithParam<std::string> {};

// Every scenario file of the library, as paths below scenarios/library/
// without ".yaml" ("door", "empty/door_empty").
std::vector<std::string> libraryScenes() {
  const fs::path library = fs::path(LOOKOUT_SOURCE_DIR) / "scenarios" / "library";
  std::vector<std::string> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(library)) {
    if (entry.path().extension() != ".yaml") continue;
    scenes.push_back(fs::relative(entry.path(), library).replace_extension().generic_string());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST_P(LibraryScenario, WrittenResolvedItReadsBackToTheSameScenario) {
  const std::string path = std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + GetParam() + ".yaml";
  const Scenario original = loadScenario(path);
  const std::string text = writeScenarioYaml(original);
  TempDir dir;
  const Scenario again = loadScenario(dir.write("resolved.yaml", text));
  // The text is a fixed point: every value read back is the value written
  // (numbers in their shortest exact form, angles in degrees).
  EXPECT_EQ(writeScenarioYaml(again), text);
  EXPECT_EQ(again.map.file, original.map.file);
  ASSERT_EQ(again.humans.size(), original.humans.size());
  for (size_t i = 0; i < original.humans.size(); ++i) {
    EXPECT_EQ(again.humans[i].route.size(), original.humans[i].route.size());
    EXPECT_EQ(again.humans[i].trigger.name(), original.humans[i].trigger.name());
  }
  EXPECT_EQ(again.robot.perception.lidar.fov, original.robot.perception.lidar.fov);
  EXPECT_EQ(again.variation.enabled, original.variation.enabled);
  EXPECT_EQ(again.variation.humans.speed, original.variation.humans.speed);
}

INSTANTIATE_TEST_SUITE_P(Library, LibraryScenario, ::testing::ValuesIn(libraryScenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(ScenarioWriter, OverridesAndDefaultsAreWrittenAsResolved) {
  // The fixture's room sets no planner block: the defaults are written, and
  // an override shows in the text.
  TempDir dir;
  const std::string file = dir.write("room.yaml", testing::validScenario());
  const std::string text =
      writeScenarioYaml(loadScenario(file, {{"planner.teb.invisible_human.weight", "7.5", "--set", 0}}));
  EXPECT_NE(text.find("  teb:\n    band:\n      lookahead: 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("    invisible_human:\n      formulation: paper\n"), std::string::npos) << text;
  EXPECT_NE(text.find("      weight: 7.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("variation: none\n"), std::string::npos) << text;
}

TEST(ScenarioWriter, TheCommittedReferenceIsWhatTheListsGenerate) {
  std::ifstream in(std::string(LOOKOUT_SOURCE_DIR) + "/docs/scenario-reference.md");
  ASSERT_TRUE(in) << "docs/scenario-reference.md is missing";
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), writeScenarioReference())
      << "regenerate it: build/lookout config --reference > docs/scenario-reference.md";
}

}  // namespace
}  // namespace lookout::scenarios
