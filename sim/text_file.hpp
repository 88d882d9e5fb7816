#pragma once
// Text files written whole or not at all: into FILE.part, then renamed.

#include <string>

namespace lookout::sim {

// Throws std::runtime_error when the file cannot be written.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lookout::sim
