#pragma once
// What the fuzz targets share: the fuzzer's bytes as a file (the loaders read
// files), and the one rule every target checks. Bad input may only ever be a
// sim::InputError; any other exception escapes the target, and libFuzzer
// reports it as a crash, as it does a sanitizer's finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace lookout::fuzz {

// A file of this process's own in the temporary folder, rewritten per input.
inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp != nullptr ? tmp : "/tmp") + "/lookout_fuzz_" +
                           std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace lookout::fuzz
