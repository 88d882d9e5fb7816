// Numbered PNG frames (see frame_writer.hpp).

#include "lookout/render/frame_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <regex>
#include <system_error>

#include "lookout/render/png_io.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {

namespace fs = std::filesystem;

FrameWriter::FrameWriter(const std::string& dir) : dir_(dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw sim::InputError(dir, 0, "--frames", "the folder cannot be created: " + error.message());
  }
  // Stale frames of a longer earlier run would otherwise trail this one.
  static const std::regex frame_name(R"(frame_\d{5,}\.png)");
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), frame_name)) {
      fs::remove(entry.path(), error);
    }
  }
  index_ = std::fopen((fs::path(dir) / "frames.csv").string().c_str(), "w");
  if (!index_) throw sim::InputError(dir, 0, "--frames", "the folder is not writable");
  std::fprintf(index_, "frame,file,time_s,step\n");
}

FrameWriter::~FrameWriter() {
  if (index_) std::fclose(index_);
}

std::string FrameWriter::frameName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return name;
}

std::string FrameWriter::write(const Image& frame, double time, int step) {
  const std::string name = frameName(count_);
  const std::string path = (fs::path(dir_) / name).string();
  writePng(path, frame);
  std::fprintf(index_, "%d,%s,%.3f,%d\n", count_, name.c_str(), time, step);
  std::fflush(index_);
  ++count_;
  return path;
}

}  // namespace lookout::render
