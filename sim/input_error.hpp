#pragma once
// Bad input from a user (a scenario, a map, a command line): the one exception
// type that the command line turns into exit code 2. It carries where the
// problem is (file and line, when known), which key, and the rule broken.

#include <stdexcept>
#include <string>

namespace lookout::sim {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means the line is not known (a missing file, say).
  InputError(std::string file, int line, std::string key, std::string rule);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string rule_;
};

}  // namespace lookout::sim
