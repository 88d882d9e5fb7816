// The message of an InputError reads "FILE:LINE: KEY: RULE", the form
// compilers use, so that editors can jump to the place.

#include "lookout/sim/input_error.hpp"

#include <utility>

namespace lookout::sim {

namespace {

std::string formatMessage(const std::string& file, int line, const std::string& key,
                          const std::string& rule) {
  std::string message;
  if (!file.empty()) {
    message += file;
    if (line > 0) message += ":" + std::to_string(line);
    message += ": ";
  }
  if (!key.empty()) message += key + ": ";
  message += rule;
  return message;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string rule)
    : std::runtime_error(formatMessage(file, line, key, rule)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      rule_(std::move(rule)) {}

}  // namespace lookout::sim
