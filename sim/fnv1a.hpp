#pragma once
// FNV-1a, 64 bits (Fowler, Noll and Vo): the project's one hash of bytes,
// for the identities of scenarios and files and for telling two runs bit for
// bit apart (the golden logs, the crowd benchmark's positions).

#include <cstddef>
#include <cstdint>
#include <string>

namespace lookout::sim {

class Fnv1a {
 public:
  // Folds in `size` bytes from `data`, in order.
  Fnv1a& add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ull;
    return *this;
  }
  Fnv1a& add(const std::string& bytes) { return add(bytes.data(), bytes.size()); }

  std::uint64_t value() const { return hash_; }
  // The value as 16 lower-case hex digits.
  std::string hex() const;

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;  // the offset basis: the hash of no bytes
};

}  // namespace lookout::sim
