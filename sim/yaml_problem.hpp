#pragma once
// What went wrong when yaml-cpp could not parse a file, in words a user can
// act on. yaml-cpp's own message for too deep a nesting is "bad file".
// Included only by layers that link yaml-cpp.

#include <string>

#include <yaml-cpp/exceptions.h>

namespace lookout::sim {

// yaml-cpp's depth guard (DepthGuard's default): lists and mappings nested
// deeper than this are refused.
constexpr int kYamlMaxDepth = 2000;

std::string yamlProblem(const YAML::Exception& error);

}  // namespace lookout::sim
