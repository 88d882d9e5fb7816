// ffprobe through popen, parsing its key=value output (see probe_fixture.hpp).

#include "probe_fixture.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "lookout/render/video_encoder.hpp"

namespace lookout::render::testing {

VideoFacts probeVideo(const std::string& path) {
  VideoFacts facts;
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 "
      "-show_entries stream=nb_read_frames,codec_name,pix_fmt,width,height -show_entries format=duration "
      "-of default=noprint_wrappers=1 " + shellQuote(path) + " 2>/dev/null";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return facts;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = s.substr(0, eq), value = s.substr(eq + 1);
    if (key == "nb_read_frames") facts.frames = std::atoi(value.c_str());
    else if (key == "duration") facts.duration = std::atof(value.c_str());
    else if (key == "codec_name") facts.codec = value;
    else if (key == "pix_fmt") facts.pix_fmt = value;
    else if (key == "width") facts.width = std::atoi(value.c_str());
    else if (key == "height") facts.height = std::atoi(value.c_str());
  }
  pclose(pipe);
  return facts;
}

}  // namespace lookout::render::testing
