#include "lookout/sim/yaml_problem.hpp"

#include <yaml-cpp/depthguard.h>

namespace lookout::sim {

std::string yamlProblem(const YAML::Exception& error) {
  if (dynamic_cast<const YAML::DeepRecursion*>(&error) != nullptr) {
    return "lists and mappings nested more than " + std::to_string(kYamlMaxDepth) + " levels deep";
  }
  return error.msg;
}

}  // namespace lookout::sim
