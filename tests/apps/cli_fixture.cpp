#include "cli_fixture.hpp"

#include <sys/wait.h>

#include <cstdio>

namespace lookout::testing {

Result shell(const std::string& command) {
  Result result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string lookoutBinary() { return std::string(LOOKOUT_BINARY_DIR) + "/lookout"; }

Result lookout(const std::string& arguments) { return shell(lookoutBinary() + " " + arguments); }

}  // namespace lookout::testing
