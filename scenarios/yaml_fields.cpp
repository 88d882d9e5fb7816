#include "lookout/scenarios/yaml_fields.hpp"

#include <cmath>
#include <sstream>

namespace lookout::scenarios {

int lineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

namespace {

std::string describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string keyName(const YAML::Node& key, const std::string& file, const std::string& path) {
  if (!key.IsScalar()) {
    throw sim::InputError(file, lineOf(key), path.empty() ? "(top level)" : path,
                          "a key must be a plain name, not a list or a mapping");
  }
  return key.Scalar();
}

// yaml-cpp keeps both entries of a key written twice and finds only the first:
// the second would be silently ignored.
void checkKeys(const YAML::Node& map, const std::string& file, const std::string& path) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = keyName(it->first, file, path);
    if (!seen.insert(key).second) {
      throw sim::InputError(file, lineOf(it->first), path.empty() ? key : path + "." + key, "key given twice");
    }
  }
}

double readNumber(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) {
    throw sim::InputError(file, lineOf(node), key, "expected a number");
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    throw sim::InputError(file, lineOf(node), key,
                          "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) {
    throw sim::InputError(file, lineOf(node), key, "must be a finite number");
  }
  return value;
}

sim::Vec2 readPoint(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsSequence() || node.size() != 2) {
    throw sim::InputError(file, lineOf(node), key, "expected a point [x, y]");
  }
  return {readNumber(node[0], file, key), readNumber(node[1], file, key)};
}

FieldReader::FieldReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node.IsDefined() ? node : YAML::Node()), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw sim::InputError(file_, lineOf(node_), path_.empty() ? "(top level)" : path_,
                          "expected a mapping of keys to values");
  }
  if (node_.IsMap()) checkKeys(node_, file_, path_);
}

std::string FieldReader::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool FieldReader::has(const std::string& key) const {
  known_.insert(key);
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node FieldReader::node(const std::string& key) const {
  known_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

void FieldReader::fail(const std::string& key, const std::string& rule) const {
  const YAML::Node at = node_.IsMap() && !key.empty() ? node_[key] : node_;
  failAt(at.IsDefined() ? at : node_, key, rule);
}

void FieldReader::failAt(const YAML::Node& at, const std::string& key, const std::string& rule) const {
  throw sim::InputError(file_, lineOf(at), key.empty() ? path_ : keyPath(key), rule);
}

void FieldReader::require(const std::string& key) const {
  if (!has(key)) failAt(node_, key, "is required");
}

void FieldReader::number(const std::string& key, double& out, double min, double max) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  const double v = readNumber(n, file_, keyPath(key));
  if (v < min || v > max) {
    failAt(n, key, "must be between " + describe(min) + " and " + describe(max) + ", got " + describe(v));
  }
  out = v;
}

void FieldReader::positive(const std::string& key, double& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  const double v = readNumber(n, file_, keyPath(key));
  if (v <= 0.0) failAt(n, key, "must be greater than 0, got " + describe(v));
  out = v;
}

void FieldReader::nonNegative(const std::string& key, double& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  const double v = readNumber(n, file_, keyPath(key));
  if (v < 0.0) failAt(n, key, "must not be negative, got " + describe(v));
  out = v;
}

void FieldReader::integer(const std::string& key, int& out, int min, int max) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    failAt(n, key, "expected a whole number");
  }
  if (v < min || v > max) {
    failAt(n, key, "must be between " + std::to_string(min) + " and " + std::to_string(max) +
                       ", got " + std::to_string(v));
  }
  out = static_cast<int>(v);
}

void FieldReader::seed(const std::string& key, std::uint64_t& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  unsigned long long v = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' ||
      !YAML::convert<unsigned long long>::decode(n, v)) {
    failAt(n, key, "expected a non-negative whole number");
  }
  out = v;
}

void FieldReader::boolean(const std::string& key, bool& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) failAt(n, key, "expected true or false");
  out = v;
}

void FieldReader::text(const std::string& key, std::string& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  if (!n.IsScalar()) failAt(n, key, "expected a string");
  out = n.Scalar();
}

void FieldReader::choice(const std::string& key, std::string& out, const std::set<std::string>& allowed) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  std::string v;
  if (n.IsScalar()) v = n.Scalar();
  if (!n.IsScalar() || allowed.count(v) == 0) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    failAt(n, key, "must be one of: " + list);
  }
  out = v;
}

void FieldReader::point(const std::string& key, sim::Vec2& out) {
  if (!has(key)) return;
  out = readPoint(node(key), file_, keyPath(key));
}

void FieldReader::segment(const std::string& key, sim::Segment& out) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != 2) failAt(n, key, "expected a line [[x1, y1], [x2, y2]]");
  const sim::Segment line{readPoint(n[0], file_, keyPath(key)), readPoint(n[1], file_, keyPath(key))};
  if ((line.b - line.a).squaredNorm() == 0.0) failAt(n, key, "the line needs two different end points");
  out = line;
}

void FieldReader::pose(const std::string& key, sim::Pose2& out, bool yaw_optional) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  const bool size_ok = n.IsSequence() && (n.size() == 3 || (yaw_optional && n.size() == 2));
  if (!size_ok) {
    failAt(n, key, yaw_optional ? "expected [x, y] or [x, y, yaw]" : "expected [x, y, yaw] (yaw in radians)");
  }
  out.x = readNumber(n[0], file_, keyPath(key));
  out.y = readNumber(n[1], file_, keyPath(key));
  // Any finite yaw is an angle: kept in (-pi, pi].
  if (n.size() == 3) out.yaw = sim::wrapAngle(readNumber(n[2], file_, keyPath(key)));
}

void FieldReader::angleDegrees(const std::string& key, double& out_radians, double min_deg, double max_deg) {
  if (!has(key)) return;
  double degrees = out_radians * 180.0 / sim::kPi;
  number(key, degrees, min_deg, max_deg);
  out_radians = degrees * sim::kPi / 180.0;
}

void FieldReader::ranged(const std::string& key, double& out, const sim::Range& range) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    failAt(n, key, n.IsScalar() ? "expected a number, got '" + n.Scalar() + "'" : "expected a number");
  }
  if (!std::isfinite(v) && !range.contains(v)) failAt(n, key, "must be a finite number");
  if (!range.contains(v)) failAt(n, key, range.rule() + ", got " + describe(v));
  out = v;
}

void FieldReader::integer(const std::string& key, int& out, const sim::Range& range) {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) failAt(n, key, "expected a whole number");
  if (!range.contains(static_cast<double>(v))) failAt(n, key, range.rule() + ", got " + std::to_string(v));
  out = static_cast<int>(v);
}

void FieldReader::finish() const {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = keyName(it->first, file_, path_);
    if (known_.count(key) == 0) {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      throw sim::InputError(file_, lineOf(it->first), keyPath(key),
                            "unknown key (known here: " + list + ")");
    }
  }
}

}  // namespace lookout::scenarios
