#pragma once
// Reading one YAML mapping into a typed struct, Drake-style: every key is
// declared once with its type and rule, and finish() rejects the keys nobody
// asked for. Every error names the file, the line and the dotted key.
// Internal to scenarios/ (it exposes yaml-cpp).

#include <cstdint>
#include <functional>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {

// 1-based line of a node, 0 when yaml-cpp does not know it.
int lineOf(const YAML::Node& node);

class FieldReader {
 public:
  // `node` must be a mapping (or null/absent, read as empty); `path` is the
  // dotted key of this mapping ("robot.limits"), empty at the top level.
  FieldReader(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;  // marks the key as known
  std::string keyPath(const std::string& key) const;

  // Optional fields: leave `out` untouched when the key is absent.
  void number(const std::string& key, double& out, double min, double max);
  void positive(const std::string& key, double& out);  // > 0, finite
  void nonNegative(const std::string& key, double& out);
  void integer(const std::string& key, int& out, int min, int max);
  void seed(const std::string& key, std::uint64_t& out);
  void boolean(const std::string& key, bool& out);
  void text(const std::string& key, std::string& out);
  void choice(const std::string& key, std::string& out, const std::set<std::string>& allowed);
  void point(const std::string& key, sim::Vec2& out);  // [x, y]
  void segment(const std::string& key, sim::Segment& out);  // [[x1, y1], [x2, y2]], two different ends
  void pose(const std::string& key, sim::Pose2& out, bool yaw_optional);  // [x, y, yaw] (yaw in radians)
  void angleDegrees(const std::string& key, double& out_radians, double min_deg, double max_deg);
  // A number in `range`; infinity (.inf) only where the range includes it.
  void ranged(const std::string& key, double& out, const sim::Range& range);
  void integer(const std::string& key, int& out, const sim::Range& range);

  // A required key: throws when absent.
  void require(const std::string& key) const;

  // Throws on the first key that no call above asked for.
  void finish() const;

  // An error about this mapping or one of its keys.
  [[noreturn]] void fail(const std::string& key, const std::string& rule) const;
  [[noreturn]] void failAt(const YAML::Node& at, const std::string& key, const std::string& rule) const;

  const std::string& file() const { return file_; }
  const YAML::Node& self() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> known_;
};

// A mapping's key as a name; throws when the key is a list or a mapping.
std::string keyName(const YAML::Node& key, const std::string& file, const std::string& path);
// Throws on a key that is not a plain name or that the mapping gives twice.
// Every FieldReader checks its mapping so.
void checkKeys(const YAML::Node& map, const std::string& file, const std::string& path);

// Free-standing conversions with the same error rules, for list items.
double readNumber(const YAML::Node& node, const std::string& file, const std::string& key);
sim::Vec2 readPoint(const YAML::Node& node, const std::string& file, const std::string& key);

}  // namespace lookout::scenarios
