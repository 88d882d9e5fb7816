#include "lookout/sim/field_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

#include "lookout/sim/field_checks.hpp"

namespace lookout::sim {

namespace {

// Degrees converted from radians carry the conversion's last-bit noise
// (270 deg -> 270.00000000000006): twelve digits read back to the value
// the file wrote.
std::string degrees(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

}  // namespace

std::string yamlNumber(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string yamlQuoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return out + "\"";
}

namespace {

std::string point(const Vec2& p) { return "[" + yamlNumber(p.x()) + ", " + yamlNumber(p.y()) + "]"; }

}  // namespace

std::string fieldValueText(const FieldSpec& spec, const void* owner) {
  switch (spec.kind) {
    case FieldKind::Number: return yamlNumber(spec.get<double>(owner));
    case FieldKind::Angle: return degrees(fieldNumber(spec, owner));
    case FieldKind::Integer: return std::to_string(spec.get<int>(owner));
    case FieldKind::Boolean: return spec.get<bool>(owner) ? "true" : "false";
    case FieldKind::Seed: return std::to_string(spec.get<std::uint64_t>(owner));
    case FieldKind::Text: return yamlQuoted(spec.get<std::string>(owner));
    case FieldKind::Choice: return spec.choice_name(owner);
    case FieldKind::Point: return point(spec.get<Vec2>(owner));
    case FieldKind::Segment: {
      const Segment& s = spec.get<Segment>(owner);
      return "[" + point(s.a) + ", " + point(s.b) + "]";
    }
    case FieldKind::Pose: {
      const Pose2& p = spec.get<Pose2>(owner);
      return "[" + yamlNumber(p.x) + ", " + yamlNumber(p.y) + ", " + yamlNumber(p.yaw) + "]";
    }
    case FieldKind::OptionalNumber: {
      const auto& v = spec.get<std::optional<double>>(owner);
      return v ? yamlNumber(*v) : "";
    }
    case FieldKind::Block: return "";
  }
  return "";
}

std::string fieldRuleText(const FieldSpec& spec) {
  switch (spec.kind) {
    case FieldKind::Number:
    case FieldKind::OptionalNumber: return spec.range.text();
    case FieldKind::Angle: return spec.range.text() + " degrees";
    case FieldKind::Integer: return "whole number " + spec.range.text();
    case FieldKind::Boolean: return "true or false";
    case FieldKind::Seed: return "whole number >= 0";
    case FieldKind::Text: return "text";
    case FieldKind::Choice: {
      std::string names;
      for (const auto& c : spec.choices) names += (names.empty() ? "" : ", ") + c;
      return "one of: " + names;
    }
    case FieldKind::Point: return "[x, y]";
    case FieldKind::Segment: return "[[x1, y1], [x2, y2]], two different ends";
    case FieldKind::Pose: return spec.yaw_optional ? "[x, y] or [x, y, yaw]" : "[x, y, yaw]";
    case FieldKind::Block: return "block";
  }
  return "";
}

std::string writeFieldsYaml(const FieldList& list, const void* owner, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string out;
  for (const FieldSpec& spec : list.fields()) {
    if (spec.kind == FieldKind::Block) {
      const std::string inner = writeFieldsYaml(*spec.block, spec.at(const_cast<void*>(owner)), indent + 2);
      out += pad + spec.key + (inner.empty() ? ": {}\n" : ":\n" + inner);
      continue;
    }
    if (spec.kind == FieldKind::OptionalNumber && !spec.get<std::optional<double>>(owner)) continue;
    out += pad + spec.key + ": " + fieldValueText(spec, owner) + "\n";
  }
  return out;
}

std::string writeFieldsFlow(const FieldList& list, const void* owner) {
  std::string out;
  for (const FieldSpec& spec : list.fields()) {
    if (spec.kind == FieldKind::OptionalNumber && !spec.get<std::optional<double>>(owner)) continue;
    const std::string value = spec.kind == FieldKind::Block
                                  ? writeFieldsFlow(*spec.block, spec.at(const_cast<void*>(owner)))
                                  : fieldValueText(spec, owner);
    out += (out.empty() ? "" : ", ") + spec.key + ": " + value;
  }
  return "{" + out + "}";
}

std::string referenceHeader() {
  return "| key | type | default | rule | unit | source | meaning |\n| --- | --- | --- | --- | --- | --- | --- |\n";
}

const char* fieldTypeName(FieldKind kind) {
  switch (kind) {
    case FieldKind::Number: return "number";
    case FieldKind::Angle: return "angle";
    case FieldKind::Integer: return "integer";
    case FieldKind::Boolean: return "boolean";
    case FieldKind::Seed: return "seed";
    case FieldKind::Text: return "text";
    case FieldKind::Choice: return "choice";
    case FieldKind::Point: return "point";
    case FieldKind::Pose: return "pose";
    case FieldKind::Segment: return "segment";
    case FieldKind::OptionalNumber: return "number, optional";
    case FieldKind::Block: return "block";
  }
  return "";
}

namespace {

// A Markdown cell: a pipe would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string rows(const FieldList& list, const void* defaults, const std::string& prefix) {
  std::string out;
  for (const FieldSpec& spec : list.fields()) {
    const std::string key = prefix + spec.key;
    if (spec.kind == FieldKind::Block) {
      out += rows(*spec.block, spec.at(const_cast<void*>(defaults)), key + ".");
      continue;
    }
    std::string value = fieldValueText(spec, defaults);
    if (value.empty()) value = "unset";
    std::string source = fieldSourceName(spec.source);
    if (!spec.source_note.empty()) source += ": " + spec.source_note;
    out += "| `" + key + "` | " + fieldTypeName(spec.kind) + " | " + cell(value) + " | " + cell(fieldRuleText(spec)) + " | " + cell(spec.unit) +
           " | " + cell(source) + " | " + cell(spec.meaning) + " |\n";
  }
  return out;
}

}  // namespace

std::string writeFieldsReference(const FieldList& list, const std::string& prefix) {
  return rows(list, list.defaults(), prefix);
}

}  // namespace lookout::sim
