#include "lookout/sim/pose_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "lookout/sim/input_error.hpp"

namespace lookout::sim {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

bool parsePose(const std::string& text, Pose2& pose) {
  double v[3];
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = i < 2 ? text.find(',', at) : text.size();
    if (comma == std::string::npos) return false;
    const std::string field = trim(text.substr(at, comma - at));
    if (field.empty()) return false;
    char* end = nullptr;
    v[i] = std::strtod(field.c_str(), &end);
    if (end != field.c_str() + field.size() || !std::isfinite(v[i])) return false;
    at = comma + 1;
  }
  pose = Pose2{v[0], v[1], wrapAngle(v[2])};
  return true;
}

std::vector<Pose2> readPoseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the pose file");
  std::vector<Pose2> poses;
  std::string line;
  bool first = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    if (first && (text == "x,y,yaw" || text == "x, y, yaw")) {
      first = false;
      continue;
    }
    first = false;
    Pose2 pose;
    if (!parsePose(text, pose)) {
      throw InputError(path, number, "pose", "expects x,y,yaw (three numbers), got '" + text + "'");
    }
    poses.push_back(pose);
  }
  if (poses.empty()) throw InputError(path, 0, "", "holds no pose");
  return poses;
}

}  // namespace lookout::sim
