#pragma once
// Writes scenario text to a temporary file for loader tests.

#include <filesystem>
#include <fstream>
#include <string>

namespace lookout::scenarios::testing {

// A temporary folder removed when the fixture goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string write(const std::string& name, const std::string& text) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A small valid scenario: a 4 x 3 m box room, the robot from (0.8, 1.5) to (3.2, 1.5).
std::string validScenario();

}  // namespace lookout::scenarios::testing
