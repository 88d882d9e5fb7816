#pragma once
// A configuration struct that breaks a rule of its field list (checkFields).
// It names the field ("band.dt_min") and the rule, not a file: a scenario
// file's values are checked by the reader against the same list first, with
// the file and line, so this reaches the user only from a program that built
// the struct itself.

#include <stdexcept>
#include <string>

namespace lookout::sim {

class ConfigError : public std::invalid_argument {
 public:
  ConfigError(const std::string& field, const std::string& rule)
      : std::invalid_argument(field + ": " + rule), field_(field), rule_(rule) {}
  const std::string& field() const { return field_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_;
  std::string rule_;
};

}  // namespace lookout::sim
