#pragma once
// A folder of numbered PNG frames: frame_00000.png, frame_00001.png, ...
// (what `--frames DIR` writes). Frames left there by an earlier run are
// removed first, so the folder always holds exactly one run.

#include <string>

#include "render/image.hpp"

namespace lookout::render {

class FrameWriter {
 public:
  // Creates the folder as needed; throws sim::InputError when it cannot be
  // created or written.
  explicit FrameWriter(const std::string& dir);

  // Writes the next frame and returns its path.
  std::string write(const Image& frame);
  int count() const { return count_; }
  const std::string& dir() const { return dir_; }

  static std::string frameName(int index);  // "frame_00042.png"

 private:
  std::string dir_;
  int count_ = 0;
};

}  // namespace lookout::render
