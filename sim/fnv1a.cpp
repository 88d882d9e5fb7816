// The hash's text form.

#include "lookout/sim/fnv1a.hpp"

#include <cstdio>

namespace lookout::sim {

std::string Fnv1a::hex() const {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash_));
  return text;
}

}  // namespace lookout::sim
