// The renderer as an observer: frames follow simulated time, and no output
// means no work at all.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "probe_fixture.hpp"
#include "lookout/render/frame_writer.hpp"
#include "lookout/render/png_io.hpp"
#include "lookout/render/render_observer.hpp"
#include "render_fixture.hpp"
#include "lookout/sim/config_error.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {
namespace {

namespace fs = std::filesystem;

int pngCount(const std::string& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == ".png" ? 1 : 0;
  return n;
}

// Runs `seconds` of 10 Hz records (t = 0, 0.1, ...) through the observer.
void runEpisode(RenderObserver& observer, double fps, double seconds, int size = 48) {
  static const sim::OccupancyGrid grid(20, 20, 0.5, sim::Vec2(0.0, 0.0));
  scenarios::EpisodeInfo info;
  info.grid = &grid;
  info.control_period = 0.1;
  info.render.width = info.render.height = size;
  info.render.fps = fps;
  observer.begin(info);
  const int steps = static_cast<int>(std::lround(seconds / info.control_period));
  for (int i = 0; i < steps; ++i) {
    scenarios::StepRecord record;
    record.index = i;
    record.time = i * info.control_period;  // accumulated as the episode would: 0.1 * i
    record.robot = sim::Pose2{1.0 + 0.25 * i, 5.0, 0.0};
    observer.step(record);
  }
  observer.end(scenarios::EpisodeEnd{scenarios::EndReason::TimeLimit, seconds});
}

TEST(RenderObserverTest, FramesBeforeCountsFrameStartsStrictlyBeforeT) {
  // At 5 fps frames start at 0, 0.2, 0.4, ...: before 0.1 one, before 0.3 two.
  EXPECT_EQ(framesBefore(0.1, 5.0), 1);
  EXPECT_EQ(framesBefore(0.3, 5.0), 2);
  // 0.2 itself is the start of the second frame: not before it.
  EXPECT_EQ(framesBefore(0.2, 5.0), 1);
  EXPECT_EQ(framesBefore(0.1 + 0.2, 10.0), 3);  // 0.30000000000000004 is still 3 frames
  EXPECT_EQ(framesBefore(3.0, 30.0), 90);
  EXPECT_EQ(framesBefore(0.0, 30.0), 0);
}

TEST(RenderObserverTest, FiveFpsOnTenHzRecordsOfThreeSecondsGivesFifteenFrames) {
  // 30 records over 3 s; frames at 0, 0.2, ..., 2.8: 3 s * 5 fps = 15, each
  // showing records 0, 2, 4, ...: 15 drawn, the odd records never drawn.
  const std::string dir = testing::freshDir("observer_5fps");
  RenderOutputs outputs;
  outputs.frames_dir = dir;
  RenderObserver observer(outputs);
  runEpisode(observer, 5.0, 3.0);
  EXPECT_EQ(observer.framesEmitted(), 15);
  EXPECT_EQ(observer.recordsDrawn(), 15);
  EXPECT_EQ(pngCount(dir), 15);
  EXPECT_TRUE(fs::exists(dir + "/frame_00014.png"));
  EXPECT_FALSE(fs::exists(dir + "/frame_00015.png"));
  EXPECT_EQ(readPng(dir + "/frame_00000.png").width, 48);
  // frames.csv: a header and one row per frame, frame k at 0.2 k s showing
  // record 2 k (records are 0.1 s apart): row 7 is "7,frame_00007.png,1.400,14".
  std::ifstream index(dir + "/frames.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(index, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 16u);
  EXPECT_EQ(rows[0], "frame,file,time_s,step");
  EXPECT_EQ(rows[8], "7,frame_00007.png,1.400,14");
}

TEST(RenderObserverTest, TenFpsOnTenHzIsOneFramePerRecord) {
  const std::string dir = testing::freshDir("observer_10fps");
  RenderOutputs outputs;
  outputs.frames_dir = dir;
  RenderObserver observer(outputs);
  runEpisode(observer, 10.0, 3.0);
  EXPECT_EQ(observer.framesEmitted(), 30);
  EXPECT_EQ(observer.recordsDrawn(), 30);
}

TEST(RenderObserverTest, ThirtyFpsRepeatsEachRecordAndTheVideoLastsTheRun) {
  // 3 s at 30 fps = 90 frames, each of the 30 records shown 3 times but
  // drawn once; the MP4 decodes to 90 frames lasting 3 s.
  const std::string dir = testing::freshDir("observer_30fps");
  RenderOutputs outputs;
  outputs.video_path = dir + "/run.mp4";
  RenderObserver observer(outputs);
  runEpisode(observer, 30.0, 3.0);
  EXPECT_EQ(observer.framesEmitted(), 90);
  EXPECT_EQ(observer.recordsDrawn(), 30);
  const testing::VideoFacts facts = testing::probeVideo(dir + "/run.mp4");
  EXPECT_EQ(facts.frames, 90);
  EXPECT_NEAR(facts.duration, 3.0, 0.02);
}

TEST(RenderObserverTest, FramesAndVideoTogetherHoldTheSameFrames) {
  // 2 s at 5 fps: 10 PNG frames and a 10-frame, 2 s video.
  const std::string dir = testing::freshDir("observer_both");
  RenderOutputs outputs;
  outputs.frames_dir = dir + "/frames";
  outputs.video_path = dir + "/run.mp4";
  RenderObserver observer(outputs);
  runEpisode(observer, 5.0, 2.0);
  EXPECT_EQ(pngCount(dir + "/frames"), 10);
  const testing::VideoFacts facts = testing::probeVideo(dir + "/run.mp4");
  EXPECT_EQ(facts.frames, 10);
  EXPECT_NEAR(facts.duration, 2.0, 0.02);
}

TEST(RenderObserverTest, NoOutputMeansNoContextAndNoFrames) {
  RenderObserver observer(RenderOutputs{});
  scenarios::EpisodeInfo info;
  info.render.fps = -1.0;  // not even checked: nothing is rendered
  observer.begin(info);
  EXPECT_FALSE(observer.hasContext());
  scenarios::StepRecord record;
  observer.step(record);
  EXPECT_FALSE(observer.hasContext());
  EXPECT_EQ(observer.framesEmitted(), 0);
  observer.end(scenarios::EpisodeEnd{});
}

TEST(RenderObserverTest, AskingForFramesCreatesTheContextAtBegin) {
  const std::string dir = testing::freshDir("observer_context");
  RenderOutputs outputs;
  outputs.frames_dir = dir;
  RenderObserver observer(outputs);
  static const sim::OccupancyGrid grid(4, 4, 1.0, sim::Vec2(0.0, 0.0));
  scenarios::EpisodeInfo info;
  info.grid = &grid;
  info.render.width = info.render.height = 32;
  EXPECT_FALSE(observer.hasContext());
  observer.begin(info);
  EXPECT_TRUE(observer.hasContext());
}

TEST(RenderObserverTest, BadFrameRateBreaksTheRenderBlocksRule) {
  RenderOutputs outputs;
  outputs.frames_dir = testing::freshDir("observer_bad_fps");
  RenderObserver observer(outputs);
  scenarios::EpisodeInfo info;
  info.render.fps = 0.0;  // render.fps is "between 0.5 and 240"
  EXPECT_THROW(observer.begin(info), sim::ConfigError);
  EXPECT_FALSE(observer.hasContext());
}

TEST(FrameWriterTest, NamesFramesInOrderAndClearsStaleOnes) {
  const std::string dir = testing::freshDir("frame_writer");
  EXPECT_EQ(FrameWriter::frameName(42), "frame_00042.png");
  {
    FrameWriter first(dir);
    for (int i = 0; i < 3; ++i) first.write(Image(4, 4));
  }
  std::ofstream(dir + "/notes.txt") << "kept";
  FrameWriter second(dir);  // a shorter second run into the same folder
  EXPECT_EQ(second.write(Image(4, 4)), (fs::path(dir) / "frame_00000.png").string());
  EXPECT_EQ(pngCount(dir), 1);  // frames 1 and 2 of the first run are gone
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));
}

TEST(FrameWriterTest, UncreatableFolderIsAnInputError) {
  const std::string dir = testing::freshDir("frame_writer_bad");
  std::ofstream(dir + "/file") << "a file, not a folder";
  EXPECT_THROW(FrameWriter(dir + "/file/frames"), sim::InputError);
}

}  // namespace
}  // namespace lookout::render
