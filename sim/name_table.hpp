#pragma once
// One name table per enum: the names a scenario file, a log or a table uses
// for each value, in one place, so that a name cannot be misspelt in one
// reader and right in another.

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lookout::sim {

template <class Enum>
class NameTable {
 public:
  NameTable(std::initializer_list<std::pair<Enum, const char*>> entries) : entries_(entries) {}

  // The value's name; the first entry's name for a value not in the table.
  const char* name(Enum value) const {
    for (const auto& [v, n] : entries_) {
      if (v == value) return n;
    }
    return entries_.front().second;
  }

  std::optional<Enum> find(const std::string& name) const {
    for (const auto& [v, n] : entries_) {
      if (name == n) return v;
    }
    return std::nullopt;
  }

  // Every name, in the table's order (the default first, by convention).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries_) out.emplace_back(entry.second);
    return out;
  }

 private:
  std::vector<std::pair<Enum, const char*>> entries_;
};

}  // namespace lookout::sim
