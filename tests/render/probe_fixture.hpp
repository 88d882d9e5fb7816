#pragma once
// What ffprobe says about a video: decoded frame count, duration, codec,
// pixel format and size (for the video tests).

#include <string>

namespace lookout::render::testing {

struct VideoFacts {
  int frames = -1;        // nb_read_frames, counted by decoding
  double duration = -1.0; // s, the container's
  std::string codec;
  std::string pix_fmt;
  int width = 0;
  int height = 0;
};

// Runs `ffprobe -count_frames` on path; frames stays -1 when ffprobe fails.
VideoFacts probeVideo(const std::string& path);

}  // namespace lookout::render::testing
