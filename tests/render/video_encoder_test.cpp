// MP4 through ffmpeg: frame count and duration as ffprobe measures them, and
// nothing half-written left behind when encoding fails.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "probe_fixture.hpp"
#include "lookout/render/video_encoder.hpp"
#include "render_fixture.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {
namespace {

namespace fs = std::filesystem;

// Frame i: a grey level that changes every frame, so no two are alike.
Image frame(int width, int height, int i) {
  const float level = static_cast<float>(i % 10) / 10.0f;
  return Image(width, height, Color{level, 1.0f - level, 0.5f, 1.0f});
}

// The first bytes of a file.
std::string head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  return bytes.substr(0, static_cast<std::size_t>(in.gcount()));
}

TEST(VideoEncoderTest, TheExtensionChoosesTheFormat) {
  EXPECT_EQ(videoFormatOf("a/run.MP4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatOf("run.webm"), VideoFormat::WebM);
  EXPECT_EQ(videoFormatOf("run.gif"), VideoFormat::Gif);
  EXPECT_THROW(videoFormatOf("run.avi"), sim::InputError);
  EXPECT_THROW(videoFormatOf("run"), sim::InputError);
  const std::string dir = testing::freshDir("video_formats");
  // 6 frames at 6 fps of an odd 65 x 31: WebM is VP9 padded to 66 x 32 (an
  // EBML file: 1A 45 DF A3); GIF keeps 65 x 31 and starts "GIF89a".
  for (const char* name : {"/run.webm", "/run.gif"}) {
    VideoEncoder video(dir + name, 65, 31, 6.0);
    for (int i = 0; i < 6; ++i) video.write(frame(65, 31, i));
    video.finish();
  }
  EXPECT_EQ(head(dir + "/run.webm", 4), std::string("\x1a\x45\xdf\xa3"));
  EXPECT_EQ(head(dir + "/run.gif", 6), "GIF89a");
  const testing::VideoFacts webm = testing::probeVideo(dir + "/run.webm");
  EXPECT_EQ(webm.codec, "vp9");
  EXPECT_EQ(webm.frames, 6);
  EXPECT_EQ(webm.width, 66);
  const testing::VideoFacts gif = testing::probeVideo(dir + "/run.gif");
  EXPECT_EQ(gif.codec, "gif");
  EXPECT_EQ(gif.frames, 6);
  EXPECT_EQ(gif.width, 65);
  EXPECT_EQ(gif.height, 31);
}

TEST(VideoEncoderTest, FrameCountAndDurationMatchWhatWasWritten) {
  // 12 frames at 6 fps: ffprobe decodes 12 frames lasting 12 / 6 = 2 s.
  const std::string path = testing::freshDir("video") + "/twelve.mp4";
  VideoEncoder video(path, 64, 48, 6.0);
  for (int i = 0; i < 12; ++i) video.write(frame(64, 48, i));
  EXPECT_FALSE(fs::exists(path));  // still under its temporary name
  video.finish();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  const testing::VideoFacts facts = testing::probeVideo(path);
  EXPECT_EQ(facts.frames, 12);
  EXPECT_NEAR(facts.duration, 2.0, 0.02);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pix_fmt, "yuv420p");
  EXPECT_EQ(facts.width, 64);
  EXPECT_EQ(facts.height, 48);
}

TEST(VideoEncoderTest, FractionalRateAndOddSizeArePadded) {
  // 25 frames at 12.5 fps: 2 s. 33 x 21 is padded to even 34 x 22 for yuv420p.
  const std::string path = testing::freshDir("video_odd") + "/odd.mp4";
  VideoEncoder video(path, 33, 21, 12.5);
  for (int i = 0; i < 25; ++i) video.write(frame(33, 21, i));
  video.finish();
  const testing::VideoFacts facts = testing::probeVideo(path);
  EXPECT_EQ(facts.frames, 25);
  EXPECT_NEAR(facts.duration, 2.0, 0.02);
  EXPECT_EQ(facts.width, 34);
  EXPECT_EQ(facts.height, 22);
}

TEST(VideoEncoderTest, MissingFfmpegIsAClearError) {
  const std::string dir = testing::freshDir("video_missing");
  VideoConfig config;
  config.ffmpeg = "/no/such/ffmpeg";
  EXPECT_FALSE(ffmpegAvailable(config.ffmpeg));
  EXPECT_TRUE(ffmpegAvailable("ffmpeg"));
  EXPECT_THROW(VideoEncoder(dir + "/x.mp4", 8, 8, 10.0, config), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoderTest, AFailingEncoderLeavesNothingBehind) {
  // `false` takes no frames and exits with status 1.
  const std::string dir = testing::freshDir("video_fail");
  VideoConfig config;
  config.ffmpeg = "false";
  bool threw = false;
  try {
    VideoEncoder video(dir + "/x.mp4", 8, 8, 10.0, config);
    for (int i = 0; i < 50; ++i) video.write(frame(8, 8, i));
    video.finish();
  } catch (const std::runtime_error&) {
    threw = true;
  }
  EXPECT_TRUE(threw);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoderTest, AnUnfinishedVideoIsRemoved) {
  const std::string dir = testing::freshDir("video_unfinished");
  {
    VideoEncoder video(dir + "/x.mp4", 16, 16, 10.0);
    video.write(frame(16, 16, 0));
  }  // destroyed without finish(): as when a run stops with an error
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoderTest, RejectsBadRatesAndSizes) {
  const std::string dir = testing::freshDir("video_bad");
  EXPECT_THROW(VideoEncoder(dir + "/x.mp4", 16, 16, 0.0), sim::InputError);
  EXPECT_THROW(VideoEncoder(dir + "/x.mp4", 16, 16, std::nan("")), sim::InputError);
  EXPECT_THROW(VideoEncoder(dir + "/x.mp4", 0, 16, 10.0), sim::InputError);
  fs::create_directories(dir + "/folder.mp4");
  EXPECT_THROW(VideoEncoder(dir + "/folder.mp4", 16, 16, 10.0), sim::InputError);
  VideoEncoder video(dir + "/y.mp4", 16, 16, 10.0);
  EXPECT_THROW(video.write(Image(8, 8)), std::logic_error);
}

TEST(VideoEncoderTest, ShellQuoteSurvivesQuotes) {
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("a b"), "'a b'");
}

}  // namespace
}  // namespace lookout::render
