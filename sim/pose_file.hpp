#pragma once
// Robot poses as a user writes them for `lookout detect`: "x,y,yaw" on the
// command line, or a CSV file of such lines. Kept apart from the command so
// that the fuzz target (tests/fuzz/) reaches the same parser.

#include <string>
#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::sim {

// "x,y,yaw" as three finite numbers, the yaw kept in (-pi, pi]; false when
// it is not.
bool parsePose(const std::string& text, Pose2& pose);

// The poses of a CSV file, x,y,yaw per line. Blank lines, lines starting with
// '#' and a first line "x,y,yaw" are skipped. Throws InputError (the file and
// line) on a malformed line, a file that cannot be read or holds no pose.
std::vector<Pose2> readPoseFile(const std::string& path);

}  // namespace lookout::sim
