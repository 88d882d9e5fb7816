#include "lookout/sim/field_checks.hpp"

#include <cmath>
#include <optional>

namespace lookout::sim {

namespace {

// Degrees from radians can miss a closed end by an ulp (2 pi -> 360.00000000000006):
// closed ends get a slack, open ends none (0 stays outside (0, 360]).
bool angleWithin(const Range& range, double degrees) {
  constexpr double kSlack = 1e-9;
  Range loose = range;
  if (!loose.min_open) loose.min -= kSlack;
  if (!loose.max_open) loose.max += kSlack;
  return loose.contains(degrees);
}

void checkOne(const FieldSpec& spec, const void* owner, const std::string& key) {
  auto fail = [&](const std::string& rule) { throw ConfigError(key, rule); };
  switch (spec.kind) {
    case FieldKind::Number:
    case FieldKind::Integer: {
      const double v = fieldNumber(spec, owner);
      if (!spec.range.contains(v)) fail(spec.range.rule() + ", got " + numberText(v));
      return;
    }
    case FieldKind::Angle: {
      const double v = fieldNumber(spec, owner);
      if (!angleWithin(spec.range, v)) fail(spec.range.rule() + " (degrees), got " + numberText(v));
      return;
    }
    case FieldKind::OptionalNumber: {
      const auto& v = spec.get<std::optional<double>>(owner);
      if (v && !spec.range.contains(*v)) fail(spec.range.rule() + ", got " + numberText(*v));
      return;
    }
    case FieldKind::Choice: {
      const std::string name = spec.choice_name(owner);
      for (const auto& c : spec.choices) {
        if (c == name) return;
      }
      fail(unknownChoiceRule(spec, name));
      return;
    }
    case FieldKind::Point:
      if (!spec.get<Vec2>(owner).allFinite()) fail("must be a finite point");
      return;
    case FieldKind::Segment: {
      const auto& s = spec.get<Segment>(owner);
      if (!s.a.allFinite() || !s.b.allFinite()) fail("must be a line of two finite points");
      // A line of no length is never crossed: whatever uses it would never act.
      if ((s.b - s.a).squaredNorm() == 0.0) fail("the line needs two different end points");
      return;
    }
    case FieldKind::Pose: {
      const auto& p = spec.get<Pose2>(owner);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) fail("must be a finite pose");
      return;
    }
    case FieldKind::Block:
      checkFields(*spec.block, spec.at(const_cast<void*>(owner)), key + ".");
      return;
    case FieldKind::Boolean:
    case FieldKind::Seed:
    case FieldKind::Text:
      return;
  }
}

}  // namespace

std::string unknownChoiceRule(const FieldSpec& spec, const std::string& name) {
  std::string known;
  for (const auto& c : spec.choices) known += (known.empty() ? "" : ", ") + c;
  return "unknown '" + name + "' (known: " + known + ")";
}

double fieldNumber(const FieldSpec& spec, const void* owner) {
  switch (spec.kind) {
    case FieldKind::Number: return spec.get<double>(owner);
    case FieldKind::Angle: return spec.get<double>(owner) * 180.0 / kPi;
    case FieldKind::Integer: return spec.get<int>(owner);
    case FieldKind::Boolean: return spec.get<bool>(owner) ? 1.0 : 0.0;
    default: return std::nan("");
  }
}

void checkFields(const FieldList& list, const void* owner, const std::string& prefix) {
  for (const FieldSpec& spec : list.fields()) checkOne(spec, owner, prefix + spec.key);
  for (const FieldRelation& relation : list.relations()) {
    if (!relation.holds(owner)) throw ConfigError(prefix + relation.key, relation.rule);
  }
}

}  // namespace lookout::sim
