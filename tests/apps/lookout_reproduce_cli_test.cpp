// `lookout reproduce --budget small`: the three tables into REPORT.md, each
// Lookout figure beside the paper's and equal to the one its part's own
// table holds; bad options and a missing checkout exit 2 and write nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using lookout::testing::lookout;
using lookout::testing::readFile;
using lookout::testing::Result;
using lookout::testing::TempDir;

// The cell `column` (0-based, after the row's name) of the row named `row`
// in a Markdown table.
std::string cell(const std::string& md, const std::string& row, int column) {
  const std::size_t at = md.find("| " + row + " |");
  if (at == std::string::npos) return "";
  std::string line = md.substr(at, md.find('\n', at) - at);
  std::size_t from = line.find('|', 1);
  for (int c = 0; c < column; ++c) from = line.find('|', from + 1);
  const std::size_t to = line.find('|', from + 1);
  std::string text = line.substr(from + 1, to - from - 1);
  text.erase(0, text.find_first_not_of(' '));
  text.erase(text.find_last_not_of(' ') + 1);
  return text;
}

TEST(LookoutReproduce, SmallBudgetWritesTheReport) {
  TempDir dir;
  const fs::path out = dir.path() / "repro";
  const Result r = lookout("reproduce --budget small --jobs 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string report = readFile(out / "REPORT.md");

  // The paper's figures, each table's.
  for (const char* paper : {"76.85 %", "89.16 %", "62.50 %", "0.584 m", "0.922 m", "1.247 m"}) {
    EXPECT_NE(report.find(paper), std::string::npos) << paper;
  }
  // The exact commands.
  EXPECT_NE(report.find("lookout eval detection scenarios/maps/office.yaml scenarios/maps/ward.yaml --mazes 1 "
                        "--maze-size 4 --poses 8 --seed 1 --placement gap_line"),
            std::string::npos);
  EXPECT_NE(report.find("lookout eval passages scenarios/maps/office.yaml"), std::string::npos);
  EXPECT_NE(report.find("lookout sweep scenarios/library/corridor.yaml --planner smb,cohan,cohan-invisible --seeds 1-2"),
            std::string::npos);

  // Lookout's figures are its parts' own: Table I's gap_line accuracy and
  // recall from table1_gap_line/table1.md's overall row (its columns:
  // poses, detections, true, overlap, false, accuracy (%), ..., recall (%)),
  // Table II's corners rule from table2_corners/table2.md (right (%) is the
  // sixth column after the set's name).
  const std::string t1 = readFile(out / "table1_gap_line" / "table1.md");
  const std::string t2 = readFile(out / "table2_corners" / "table2.md");
  EXPECT_EQ(cell(report, "gap_line (the paper's Algorithm 1, default)", 1), cell(t1, "overall", 5) + " %");
  EXPECT_EQ(cell(report, "corners (Lookout)", 1), cell(t2, "overall", 5) + " %");
  EXPECT_EQ(cell(report, "corners (Lookout)", 0), cell(t2, "overall", 1));  // poses facing a passage

  // Table III: two runs of each planner; the report's mean is the sweep's.
  const std::string t3 = readFile(out / "table3" / "table.md");
  for (const char* profile : {"smb", "cohan", "cohan-invisible"}) {
    EXPECT_EQ(cell(report, profile, 0), "2") << profile;
    const std::string mean = cell(t3, profile, 4);  // "0.824 ± 0.242 [...]"
    EXPECT_EQ(cell(report, profile, 1), mean.substr(0, mean.find(' ')) + " m") << profile;
  }
  EXPECT_NE(report.find("smb < cohan < cohan-invisible: holds"), std::string::npos);

  // Every picture the report shows is there.
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
  int images = 0;
  for (std::sregex_iterator it(report.begin(), report.end(), image), end; it != end; ++it, ++images) {
    EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_GE(images, 1);
}

TEST(LookoutReproduce, BadBudgetExits2AndWritesNothing) {
  TempDir dir;
  const fs::path out = dir.path() / "repro";
  const Result r = lookout("reproduce --budget huge --out " + out.string() + " 2>&1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--budget"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(LookoutReproduce, MissingCheckoutExits2NamingTheFile) {
  TempDir dir;
  const fs::path out = dir.path() / "repro";
  const Result r = lookout("reproduce --repo " + dir.path().string() + " --out " + out.string() + " 2>&1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("scenarios/maps/office.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--repo"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
