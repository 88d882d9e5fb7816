#pragma once
// Video through the ffmpeg program: raw RGBA frames are piped to its
// standard input and encoded by the name's extension: .mp4 is H.264 in
// yuv420p (what every player opens) with the index at the front
// (+faststart); .webm is VP9 (what browsers embed); .gif is a GIF with one
// palette made for the whole video (ffmpeg's palettegen and paletteuse), for
// slides and issue trackers.
// ffmpeg writes to a temporary name beside the target, renamed only when it
// exits with success, so a failed or interrupted run leaves no half video.

#include <cstdio>
#include <string>

#include "lookout/render/image.hpp"

namespace lookout::render {

struct VideoConfig {
  std::string ffmpeg = "ffmpeg";  // program name (searched on PATH) or path
  std::string preset = "veryfast";  // x264 speed/size trade-off
  int crf = 20;                     // x264 quality, lower is better (0..51)
};

enum class VideoFormat { Mp4, WebM, Gif };

// The format a video name's extension names (.mp4, .webm, .gif, any case).
// Throws sim::InputError naming the file and --video otherwise.
VideoFormat videoFormatOf(const std::string& path);

// True when the ffmpeg program can be found (a path that is executable, or a
// name on PATH).
bool ffmpegAvailable(const std::string& ffmpeg = "ffmpeg");

// The shell-quoted form of s ('it'\''s').
std::string shellQuote(const std::string& s);

class VideoEncoder {
 public:
  // Starts ffmpeg. Throws std::runtime_error when ffmpeg is missing,
  // sim::InputError when the target cannot be written or the size or frame
  // rate is not positive.
  VideoEncoder(const std::string& path, int width, int height, double fps, const VideoConfig& config = {});
  // Without finish(): stops ffmpeg and removes the partial file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Frames must have the size given at construction. Throws
  // std::runtime_error when ffmpeg has stopped (its messages included).
  void write(const Image& frame);
  // Waits for ffmpeg, checks its exit status, and renames the video into
  // place. Throws std::runtime_error on failure (nothing is left behind).
  void finish();

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void abandon();
  std::string errorLog() const;

  std::string path_;
  VideoFormat format_ = VideoFormat::Mp4;
  std::string temp_path_;
  std::string log_path_;
  int width_ = 0;
  int height_ = 0;
  int frames_ = 0;
  std::FILE* pipe_ = nullptr;
};

}  // namespace lookout::render
