// `lookout plot RUN_DIR...`: several runs on one map, and its refusals (exit
// 2, the folder or file named, nothing written); and that a run with no
// frames never loads OSMesa.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using lookout::testing::lookout;
using lookout::testing::Result;
using lookout::testing::shell;
using lookout::testing::TempDir;

// A run of door.yaml (the short canonical episode) into dir/name.
std::string runDoor(const TempDir& dir, const std::string& name, const std::string& planner) {
  const std::string out = (dir.path() / name).string();
  const Result run = lookout("run scenarios/library/door.yaml --canonical --quiet --planner " + planner + " --out " + out);
  EXPECT_EQ(run.code, 0) << run.output;
  return out;
}

TEST(LookoutPlot, TwoPlannersOnOneMapInEachFormat) {
  TempDir dir;
  const std::string a = runDoor(dir, "simple", "simple"), b = runDoor(dir, "cohan", "cohan");
  for (const std::string ext : {".png", ".svg", ".pdf"}) {
    const std::string out = (dir.path() / ("paths" + ext)).string();
    const Result plot = lookout("plot " + a + " " + b + " --scenario scenarios/library/door.yaml --out " + out);
    ASSERT_EQ(plot.code, 0) << plot.output;
    EXPECT_NE(plot.output.find("(2 runs)"), std::string::npos) << plot.output;
    EXPECT_GT(fs::file_size(out), 1000u) << out;
  }
  // The SVG is well-formed XML (parsed by Python's minidom when there is a
  // python3), and each run's colour (tab10's blue, then orange) strokes two
  // paths, its track and its legend swatch, and fills one, its start square.
  const std::string svg_path = (dir.path() / "paths.svg").string();
  const Result parsed = shell("python3 -c \"import sys, xml.dom.minidom as m; "
                              "print(len(m.parse(sys.argv[1]).getElementsByTagName('path')))\" " + svg_path);
  if (parsed.code != 127) {
    EXPECT_EQ(parsed.code, 0) << parsed.output;
  }
  const std::string svg = lookout::testing::readFile(svg_path);
  auto count = [&](const std::string& needle) {
    int n = 0;
    for (auto at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("stroke:rgb(12.2%,46.7"), 2);
  EXPECT_EQ(count("fill:rgb(12.2%,46.7"), 1);
  EXPECT_EQ(count("stroke:rgb(100%,49.8%,5.5%)"), 2);
  EXPECT_EQ(count("fill:rgb(100%,49.8%,5.5%)"), 1);
  if (parsed.code == 0) {
    EXPECT_EQ(std::stoi(parsed.output), count("<path"));
  }
}

TEST(LookoutPlot, ScenarioResolvedYamlInTheRunFolderGivesTheMap) {
  TempDir dir;
  const std::string a = runDoor(dir, "a", "simple");
  ASSERT_TRUE(fs::exists(a + "/scenario.resolved.yaml"));  // written by the run
  const std::string out = (dir.path() / "one.png").string();
  const Result plot = lookout("plot " + a + " --out " + out);
  ASSERT_EQ(plot.code, 0) << plot.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(LookoutPlot, RunsOnDifferentMapsAreRefused) {
  TempDir dir;
  const std::string a = runDoor(dir, "a", "simple");
  const std::string b = (dir.path() / "b").string();  // another map
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --canonical --quiet --out " + b).code, 0);
  const std::string out = (dir.path() / "mixed.png").string();
  const Result plot = lookout("plot " + a + " " + b + " --out " + out);
  EXPECT_EQ(plot.code, 2) << plot.output;
  EXPECT_NE(plot.output.find(b), std::string::npos) << plot.output;
  EXPECT_NE(plot.output.find("same map"), std::string::npos) << plot.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(LookoutPlot, ARunOfAnotherScenarioIsRefusedWithScenarioToo) {
  TempDir dir;
  const std::string a = runDoor(dir, "a", "simple");
  const std::string c = (dir.path() / "c").string();
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --canonical --quiet --out " + c).code, 0);
  // Runs written before scenario.resolved.yaml existed: the map comes from --scenario.
  fs::remove(a + "/scenario.resolved.yaml");
  fs::remove(c + "/scenario.resolved.yaml");
  const Result plot = lookout("plot " + a + " " + c + " --scenario scenarios/library/door.yaml --out " +
                              (dir.path() / "x.png").string());
  EXPECT_EQ(plot.code, 2) << plot.output;
  EXPECT_NE(plot.output.find(c + "/summary.json"), std::string::npos) << plot.output;
  EXPECT_NE(plot.output.find("'corridor'"), std::string::npos) << plot.output;
}

TEST(LookoutPlot, BadInputExitsTwoNamingWhatIsWrong) {
  TempDir dir;
  const std::string a = runDoor(dir, "a", "simple");
  const std::string out = (dir.path() / "p.png").string();
  // No scenario.resolved.yaml (an old run) and no --scenario.
  fs::remove(a + "/scenario.resolved.yaml");
  Result r = lookout("plot " + a + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--scenario"), std::string::npos) << r.output;
  // A folder that is not there; one that is not a run.
  r = lookout("plot " + (dir.path() / "nowhere").string() + " --scenario scenarios/library/door.yaml --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not a folder"), std::string::npos) << r.output;
  fs::create_directories(dir.path() / "empty");
  r = lookout("plot " + (dir.path() / "empty").string() + " --scenario scenarios/library/door.yaml --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("log.csv"), std::string::npos) << r.output;
  // An --out that is no figure format; no run folder at all.
  r = lookout("plot " + a + " --scenario scenarios/library/door.yaml --out " + (dir.path() / "p.jpg").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(".png, .svg or .pdf"), std::string::npos) << r.output;
  EXPECT_EQ(lookout("plot").code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(LookoutPlot, ARunWithoutFramesNeverLoadsOsmesa) {
  // The dynamic loader lists every library it opens (LD_DEBUG=libs, glibc):
  // libOSMesa only when frames are drawn.
  TempDir dir;
  const std::string base = lookout::testing::lookoutBinary() + " run scenarios/library/door.yaml --canonical --quiet";
  const Result plain = shell("LD_DEBUG=libs " + base + " --out " + (dir.path() / "a").string() + " 2>&1");
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("libOSMesa"), std::string::npos);
  const Result frames = shell("LD_DEBUG=libs " + base + " --out " + (dir.path() / "b").string() + " --frames " +
                              (dir.path() / "f").string() + " 2>&1");
  ASSERT_EQ(frames.code, 0) << frames.output.substr(0, 2000);
  EXPECT_NE(frames.output.find("libOSMesa"), std::string::npos);
}

}  // namespace
