// The track CSV parser: what it reads, and each rule broken named at the
// file's line and the column.

#include <gtest/gtest.h>

#include "lookout/agents/track_file.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::agents {
namespace {

struct Failure {
  int line = -1;
  std::string key;
  std::string rule;
};

Failure failureOf(const std::string& text, const std::string& id = "") {
  try {
    parseTrack(text, "t.csv", id);
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), "t.csv");
    return {e.line(), e.key(), e.rule()};
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {};
}

TEST(TrackFile, ReadsRowsWithTheirLines) {
  const auto points = parseTrack("time,x,y\n0,0,0\n0.4,0.5,-1e-1\n", "t.csv", "");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].time, 0.4);
  EXPECT_EQ(points[1].position, Vec2(0.5, -0.1));
  EXPECT_EQ(points[0].line, 2);
  EXPECT_EQ(points[1].line, 3);
}

TEST(TrackFile, SkipsCommentsAndIgnoresOtherColumnsInAnyOrder) {
  const auto points = parseTrack("# ETH-like\n\nframe, y, x, time, vx\r\n10,1,2,0,9\n20,1,3,0.4,9\n", "t.csv", "");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].position, Vec2(2.0, 1.0));
  EXPECT_EQ(points[1].position, Vec2(3.0, 1.0));
  EXPECT_EQ(points[0].line, 4);
}

TEST(TrackFile, PicksOnePersonOfSeveral) {
  // Rows of two people interleave by time; each is increasing on its own.
  const std::string text = "time,id,x,y\n0,a,0,0\n0,b,5,5\n0.4,a,1,0\n0.4,b,4,5\n0.8,a,2,0\n";
  const auto a = parseTrack(text, "t.csv", "a");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[2].position, Vec2(2.0, 0.0));
  EXPECT_EQ(parseTrack(text, "t.csv", "b").size(), 2u);
  const Failure none = failureOf(text);
  EXPECT_EQ(none.line, 1);
  EXPECT_EQ(none.key, "id");
  EXPECT_NE(none.rule.find("one of: a, b"), std::string::npos) << none.rule;
  const Failure missing = failureOf(text, "c");
  EXPECT_NE(missing.rule.find("no row has the id 'c'"), std::string::npos) << missing.rule;
  const Failure no_column = failureOf("time,x,y\n0,0,0\n1,1,0\n", "a");
  EXPECT_EQ(no_column.line, 1);
  EXPECT_NE(no_column.rule.find("no id column"), std::string::npos);
}

TEST(TrackFile, RejectsABadHeader) {
  for (const char* text : {"t,x,y\n0,0,0\n1,1,0\n", "time,x\n0,0\n1,1\n", "0,0,0\n1,1,0\n"}) {
    const Failure f = failureOf(text);
    EXPECT_EQ(f.line, 1) << text;
    EXPECT_EQ(f.key, "header");
    EXPECT_NE(f.rule.find("time, x and y"), std::string::npos) << f.rule;
  }
  const Failure twice = failureOf("time,x,y,x\n0,0,0,0\n1,1,0,0\n");
  EXPECT_NE(twice.rule.find("'x' is named twice"), std::string::npos);
  EXPECT_EQ(failureOf("").key, "header");
  EXPECT_EQ(failureOf("# only a comment\n").key, "header");
}

TEST(TrackFile, RejectsCellsThatAreNotFiniteNumbers) {
  struct Case {
    const char* row;
    const char* key;
  };
  for (const Case c : {Case{"1,a,0", "x"}, Case{"1,0,nan", "y"}, Case{"inf,0,0", "time"}, Case{"1,1e400,0", "x"},
                       Case{"1,,0", "x"}, Case{"1,0,0x", "y"}, Case{"1,2e6,0", "x"}}) {
    const Failure f = failureOf(std::string("time,x,y\n0,0,0\n") + c.row + "\n");
    EXPECT_EQ(f.line, 3) << c.row;
    EXPECT_EQ(f.key, c.key) << c.row;
  }
}

TEST(TrackFile, RejectsRowsOfAnotherWidth) {
  const Failure f = failureOf("time,x,y\n0,0,0\n1,1\n");
  EXPECT_EQ(f.line, 3);
  EXPECT_NE(f.rule.find("expects 3 cells"), std::string::npos);
  EXPECT_EQ(failureOf("time,x,y\n0,0,0\n1,1,0,\n").line, 3);  // a trailing comma is a cell
}

TEST(TrackFile, RejectsTimesThatDoNotIncrease) {
  for (const char* second : {"0,1,0", "-1,1,0"}) {
    const Failure f = failureOf(std::string("time,x,y\n\n0,0,0\n") + second + "\n");
    EXPECT_EQ(f.line, 4) << second;
    EXPECT_EQ(f.key, "time");
    EXPECT_NE(f.rule.find("(line 3)"), std::string::npos) << f.rule;
  }
}

TEST(TrackFile, NeedsTwoRows) {
  for (const char* text : {"time,x,y\n", "time,x,y\n0,0,0\n"}) {
    const Failure f = failureOf(text);
    EXPECT_EQ(f.line, 0);
    EXPECT_NE(f.rule.find("at least 2 rows"), std::string::npos) << f.rule;
  }
}

TEST(TrackFile, AMissingFileIsBadInput) {
  try {
    readTrackFile("/nonexistent/track.csv", "");
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/track.csv");
    EXPECT_EQ(e.rule(), "cannot open the track file");
  }
}

}  // namespace
}  // namespace lookout::agents
