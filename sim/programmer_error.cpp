// The message of a ProgrammerError: "FOLDER/FILE:LINE: check failed: CONDITION: MESSAGE".

#include "lookout/sim/programmer_error.hpp"

namespace lookout::sim {

namespace {

// "…/lookout/planner/profiles.cpp" -> "planner/profiles.cpp" (the last two parts).
std::string shortPath(const char* file) {
  const std::string path = file != nullptr ? file : "";
  const std::size_t last = path.find_last_of("/\\");
  if (last == std::string::npos || last == 0) return path;
  const std::size_t before = path.find_last_of("/\\", last - 1);
  return before == std::string::npos ? path : path.substr(before + 1);
}

std::string formatMessage(const std::string& file, int line, const std::string& condition,
                          const std::string& message) {
  std::string text = file + ":" + std::to_string(line) + ": check failed: " + condition;
  if (!message.empty()) text += ": " + message;
  return text;
}

}  // namespace

ProgrammerError::ProgrammerError(const char* file, int line, const std::string& condition,
                                 const std::string& message)
    : std::logic_error(formatMessage(shortPath(file), line, condition, message)),
      file_(shortPath(file)),
      line_(line) {}

}  // namespace lookout::sim
