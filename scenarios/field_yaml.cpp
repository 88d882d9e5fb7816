#include "lookout/scenarios/field_yaml.hpp"

#include <cstdint>
#include <optional>

#include "lookout/sim/field_checks.hpp"

namespace lookout::scenarios {

namespace {

void readChoice(FieldReader& f, const sim::FieldSpec& spec, void* owner) {
  const YAML::Node n = f.node(spec.key);
  if (n.IsScalar() && spec.set_choice(owner, n.Scalar())) return;
  f.failAt(n, spec.key, sim::unknownChoiceRule(spec, n.IsScalar() ? n.Scalar() : "(not a name)"));
}

void readOne(FieldReader& f, const sim::FieldSpec& spec, void* owner) {
  using sim::FieldKind;
  switch (spec.kind) {
    case FieldKind::Number: f.ranged(spec.key, spec.get<double>(owner), spec.range); return;
    case FieldKind::Angle: {
      double degrees = 0.0;
      f.ranged(spec.key, degrees, spec.range);
      spec.get<double>(owner) = degrees * sim::kPi / 180.0;
      return;
    }
    case FieldKind::Integer: f.integer(spec.key, spec.get<int>(owner), spec.range); return;
    case FieldKind::OptionalNumber: {
      double value = 0.0;
      f.ranged(spec.key, value, spec.range);
      spec.get<std::optional<double>>(owner) = value;
      return;
    }
    case FieldKind::Boolean: f.boolean(spec.key, spec.get<bool>(owner)); return;
    case FieldKind::Seed: f.seed(spec.key, spec.get<std::uint64_t>(owner)); return;
    case FieldKind::Text: f.text(spec.key, spec.get<std::string>(owner)); return;
    case FieldKind::Choice: readChoice(f, spec, owner); return;
    case FieldKind::Point: f.point(spec.key, spec.get<sim::Vec2>(owner)); return;
    case FieldKind::Segment: f.segment(spec.key, spec.get<sim::Segment>(owner)); return;
    case FieldKind::Pose: f.pose(spec.key, spec.get<sim::Pose2>(owner), spec.yaw_optional); return;
    case FieldKind::Block:
      readBlock(f.node(spec.key), f.file(), f.keyPath(spec.key), *spec.block, spec.at(owner));
      return;
  }
}

}  // namespace

void readFields(FieldReader& f, const sim::FieldList& list, void* owner) {
  for (const sim::FieldSpec& spec : list.fields()) {
    if (f.has(spec.key)) readOne(f, spec, owner);
  }
}

void checkRelations(const FieldReader& f, const sim::FieldList& list, const void* owner) {
  for (const sim::FieldRelation& relation : list.relations()) {
    if (!relation.holds(owner)) f.fail(relation.key, relation.rule);
  }
}

void readBlock(const YAML::Node& node, const std::string& file, const std::string& path,
               const sim::FieldList& list, void* owner) {
  FieldReader f(node, file, path);
  readFields(f, list, owner);
  f.finish();
  checkRelations(f, list, owner);
}

}  // namespace lookout::scenarios
