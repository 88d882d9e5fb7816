// ffmpeg through popen (see video_encoder.hpp). A write to a pipe whose
// reader has died raises SIGPIPE, which would kill the whole run; writes and
// the final close therefore run with SIGPIPE blocked in this thread, and a
// SIGPIPE they caused is taken off the pending set before it is unblocked.

#include "lookout/render/video_encoder.hpp"

#include <csignal>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "lookout/sim/input_error.hpp"

namespace lookout::render {

namespace fs = std::filesystem;

namespace {

class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~SigpipeBlock() {
    if (raised_ && !was_pending_) {
      const timespec zero{0, 0};
      sigtimedwait(&set_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  void raised() { raised_ = true; }

 private:
  sigset_t set_{};
  sigset_t old_{};
  bool was_pending_ = false;
  bool raised_ = false;
};

std::string formatFps(double fps) {
  std::ostringstream out;
  out.precision(10);
  out << fps;
  return out.str();
}

}  // namespace

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

VideoFormat videoFormatOf(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".mp4") return VideoFormat::Mp4;
  if (extension == ".webm") return VideoFormat::WebM;
  if (extension == ".gif") return VideoFormat::Gif;
  throw sim::InputError(path, 0, "--video", "must name an .mp4 (H.264), .webm (VP9) or .gif file");
}

namespace {

// ffmpeg's output options for each format.
std::string encoderOptions(VideoFormat format, const VideoConfig& config) {
  switch (format) {
    case VideoFormat::Mp4:
      // H.264 in yuv420p needs even sizes: pad by one pixel when odd.
      return "-vf " + shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " -c:v libx264 -preset " +
             shellQuote(config.preset) + " -crf " + std::to_string(config.crf) +
             " -pix_fmt yuv420p -movflags +faststart -f mp4";
    case VideoFormat::WebM:
      return "-vf " + shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2") +
             " -c:v libvpx-vp9 -b:v 0 -crf 34 -deadline realtime -cpu-used 8 -row-mt 1 -pix_fmt yuv420p -f webm";
    case VideoFormat::Gif:
      return "-vf " + shellQuote("split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer") +
             " -loop 0 -f gif";
  }
  return "";
}

}  // namespace

bool ffmpegAvailable(const std::string& ffmpeg) {
  if (ffmpeg.empty()) return false;
  if (ffmpeg.find('/') != std::string::npos) return access(ffmpeg.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + ffmpeg;
    if (access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps, const VideoConfig& config)
    : path_(path), format_(videoFormatOf(path)), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw sim::InputError(path, 0, "render.width", "video size must be positive");
  if (!(fps > 0.0) || !std::isfinite(fps)) throw sim::InputError(path, 0, "render.fps", "must be a positive number");
  if (!ffmpegAvailable(config.ffmpeg)) {
    throw std::runtime_error("video needs the ffmpeg program, not found as \"" + config.ffmpeg +
                             "\" (install ffmpeg)");
  }
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), error);
  if (fs::is_directory(target, error)) throw sim::InputError(path, 0, "--video", "is a folder, not a video file");
  temp_path_ = path + ".part";
  log_path_ = path + ".ffmpeg.log";
  if (!std::ofstream(temp_path_, std::ios::binary).good()) {
    throw sim::InputError(path, 0, "--video", "the video file cannot be written");
  }

  const std::string command =
      shellQuote(config.ffmpeg) + " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgba -s " +
      std::to_string(width) + "x" + std::to_string(height) + " -r " + formatFps(fps) + " -i - " +
      encoderOptions(format_, config) + " " + shellQuote(temp_path_) + " 2> " + shellQuote(log_path_);
  pipe_ = popen(command.c_str(), "w");
  if (!pipe_) {
    fs::remove(temp_path_, error);
    throw std::runtime_error("cannot start ffmpeg: " + std::string(std::strerror(errno)));
  }
}

VideoEncoder::~VideoEncoder() { abandon(); }

std::string VideoEncoder::errorLog() const {
  std::ifstream in(log_path_);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.size() > 2000 ? s.substr(s.size() - 2000) : s;
}

void VideoEncoder::abandon() {
  std::error_code error;
  if (pipe_) {
    SigpipeBlock block;
    block.raised();  // pclose does not write, but take off any SIGPIPE left by an earlier write
    pclose(pipe_);
    pipe_ = nullptr;
  }
  if (!temp_path_.empty()) fs::remove(temp_path_, error);
  if (!log_path_.empty()) fs::remove(log_path_, error);
}

void VideoEncoder::write(const Image& frame) {
  if (!pipe_) throw std::logic_error("VideoEncoder::write after finish");
  if (frame.width != width_ || frame.height != height_) {
    throw std::logic_error("video frame " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                           " differs from " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  SigpipeBlock block;
  const int fd = fileno(pipe_);
  const char* data = reinterpret_cast<const char*>(frame.rgba.data());
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n < 0 && errno == EPIPE) block.raised();
      const std::string log = errorLog();
      abandon();
      throw std::runtime_error("ffmpeg stopped taking frames" + (log.empty() ? std::string() : ": " + log));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (!pipe_) throw std::logic_error("VideoEncoder::finish called twice");
  int status = 0;
  {
    SigpipeBlock block;
    status = pclose(pipe_);
    pipe_ = nullptr;
  }
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok || frames_ == 0) {
    const std::string log = errorLog();
    abandon();
    throw std::runtime_error(frames_ == 0 ? "no frames were given to the video " + path_
                                          : "ffmpeg failed to encode " + path_ + (log.empty() ? "" : ": " + log));
  }
  std::error_code error;
  fs::rename(temp_path_, path_, error);
  if (error) {
    abandon();
    throw std::runtime_error("cannot move the video into place at " + path_ + ": " + error.message());
  }
  temp_path_.clear();
  fs::remove(log_path_, error);
}

}  // namespace lookout::render
