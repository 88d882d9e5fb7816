#pragma once
// A folder of numbered PNG frames: frame_00000.png, frame_00001.png, ...
// (what `--frames DIR` writes), and frames.csv, their index: one row per
// frame with its file, the simulated time it shows and the recorded step
// drawn (a record shown by several frames at a high fps repeats). Frames
// left there by an earlier run are removed first, so the folder always holds
// exactly one run.

#include <cstdio>
#include <string>

#include "lookout/render/image.hpp"

namespace lookout::render {

class FrameWriter {
 public:
  // Creates the folder as needed; throws sim::InputError when it cannot be
  // created or written.
  explicit FrameWriter(const std::string& dir);

  ~FrameWriter();
  // Writes the next frame, showing simulated time `time` and record `step`,
  // and returns its path.
  std::string write(const Image& frame, double time = 0.0, int step = 0);
  int count() const { return count_; }
  const std::string& dir() const { return dir_; }

  static std::string frameName(int index);  // "frame_00042.png"

 private:
  std::string dir_;
  int count_ = 0;
  std::FILE* index_ = nullptr;  // frames.csv
};

}  // namespace lookout::render
