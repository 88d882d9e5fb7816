#pragma once
// Running the built `lookout` from the command-line tests.

#include <string>

namespace lookout::testing {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr together
};

// A shell command line, its exit code and everything it printed.
Result shell(const std::string& command);
// The built lookout binary's path.
std::string lookoutBinary();
// `lookout ARGUMENTS`.
Result lookout(const std::string& arguments);

}  // namespace lookout::testing
