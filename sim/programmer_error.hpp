#pragma once
// A broken precondition: the program itself is wrong (a caller skipped a
// validation, passed a non-finite radius, registered a name twice), not its
// input. Always on, in every build type; the command line reports it as an
// internal error (exit code 1), never as bad input. Input errors are
// sim::InputError and name a file; a config struct that breaks its field
// list's rules is sim::ConfigError.
//
//   LOOKOUT_CHECK(std::isfinite(radius), "the robot's radius must be finite");
//
// throws ProgrammerError with "band/teb_planner.cpp:42: check failed:
// std::isfinite(radius): the robot's radius must be finite".

#include <stdexcept>
#include <string>

namespace lookout::sim {

class ProgrammerError : public std::logic_error {
 public:
  // file: as __FILE__ gives it; only its last two parts (the layer's folder
  // and the file) are kept.
  ProgrammerError(const char* file, int line, const std::string& condition, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace lookout::sim

#define LOOKOUT_CHECK(condition, message)                                                   \
  do {                                                                                      \
    if (!(condition)) throw ::lookout::sim::ProgrammerError(__FILE__, __LINE__, #condition, (message)); \
  } while (false)
