#pragma once
// A configuration struct described once, next to the struct: each field's
// key, kind, rule, unit, meaning and where its default comes from (in the
// manner of MuJoCo's spec tables). The struct keeps the type and the default;
// everything else that knows about a field is generated from its list:
//   - the scenario reader (scenarios/field_yaml.cpp), so also `--set`;
//   - checkFields, the validator the planners and detectors run;
//   - writeFieldsYaml, for `lookout config --print`;
//   - writeFieldsReference, for docs/scenario-reference.md.
// A list reaches the struct's members through their addresses, so one list
// describes any instance of its struct.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lookout/sim/geometry.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::sim {

// What the value of a field is, and how a file writes it.
enum class FieldKind {
  Number,          // double
  Angle,           // double in radians, written in degrees (the key ends in _deg)
  Integer,         // int
  Boolean,         // bool
  Seed,            // std::uint64_t
  Text,            // std::string, any
  Choice,          // an enum or a string, one of a list of names
  Point,           // Vec2, [x, y]
  Pose,            // Pose2, [x, y, yaw] (yaw in radians, optional when yaw_optional)
  Segment,         // Segment, [[x1, y1], [x2, y2]], its two ends different
  OptionalNumber,  // std::optional<double>: absent means "not set"
  Block,           // a nested struct with its own list
};

// Where a default comes from.
enum class FieldSource {
  Paper,          // the paper's text
  ReferenceCode,  // the paper's reference implementation
  Literature,     // another publication, named in the note
  Measured,       // measured or tuned here, the note says on what
  Lookout,        // a choice of this project (an engineering value)
};
const char* fieldSourceName(FieldSource source);

// An interval of allowed numbers. Infinity is allowed only where the interval
// includes it (a closed infinite end); NaN never.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = true;
  bool max_open = true;

  bool contains(double value) const;
  std::string text() const;  // "> 0", ">= 0", "in [0, 1]", "in (0, 360]"
  // The rule as an error says it: "must be greater than 0", "must not be
  // negative", "must be between 0 and 1", else "must be " + text().
  std::string rule() const;
};
// A number as an error or the reference shows it: "0.5", "1e-06", "inf".
std::string numberText(double value);

Range positive();                          // (0, inf)
Range nonNegative();                       // [0, inf)
Range between(double min, double max);     // [min, max]
Range atLeast(double min);                 // [min, inf)
Range aboveUpTo(double min, double max);   // (min, max]
Range upToInfinity(double min_open);       // (min, inf]: infinity means "no limit"

class FieldList;

struct FieldSpec {
  std::string key;
  FieldKind kind = FieldKind::Number;
  Range range;                       // Number, Angle (in degrees), Integer, OptionalNumber
  std::vector<std::string> choices;  // Choice
  bool yaw_optional = true;          // Pose
  std::string unit;
  std::string meaning;
  FieldSource source = FieldSource::Lookout;
  std::string source_note;
  const FieldList* block = nullptr;  // Block

  // The member's address inside the struct at `owner`.
  std::function<void*(void*)> at;
  // The member itself, as type M (the kind's type).
  template <class M>
  M& get(void* owner) const { return *static_cast<M*>(at(owner)); }
  template <class M>
  const M& get(const void* owner) const { return *static_cast<const M*>(at(const_cast<void*>(owner))); }
  // Choice: the member's value as a name; set from a name (false: unknown).
  std::function<std::string(const void*)> choice_name;
  std::function<bool(void*, const std::string&)> set_choice;

  // Builders, chained after FieldListOf's adders.
  FieldSpec& unitIs(std::string u) { unit = std::move(u); return *this; }
  FieldSpec& means(std::string m) { meaning = std::move(m); return *this; }
  FieldSpec& from(FieldSource s, std::string note = "") {
    source = s;
    source_note = std::move(note);
    return *this;
  }
};

// A rule between fields of one struct, checked once all of them are set.
struct FieldRelation {
  std::string key;   // the field the error is reported at
  std::string rule;  // "must be less than dt_ref"
  std::function<bool(const void*)> holds;
};

class FieldList {
 public:
  // Copyable: a copy is an independent list (a test changes a rule in one).
  virtual ~FieldList() = default;

  const std::string& meaning() const { return meaning_; }
  const std::vector<FieldSpec>& fields() const { return fields_; }
  const std::vector<FieldRelation>& relations() const { return relations_; }
  // A default-constructed instance of the struct.
  const void* defaults() const { return defaults_.get(); }

  // The field with this key, or null.
  const FieldSpec* find(const std::string& key) const;
  FieldSpec* find(const std::string& key);

 protected:
  explicit FieldList(std::string meaning) : meaning_(std::move(meaning)) {}

  std::string meaning_;
  std::vector<FieldSpec> fields_;
  std::vector<FieldRelation> relations_;
  std::shared_ptr<const void> defaults_;
};

// The list of struct T, built by its owner with the adders below.
template <class T>
class FieldListOf : public FieldList {
 public:
  explicit FieldListOf(std::string meaning) : FieldList(std::move(meaning)) {
    defaults_ = std::make_shared<const T>();
  }

  template <class M>
  FieldSpec& add(const std::string& key, FieldKind kind, M T::*member) {
    FieldSpec spec;
    spec.key = key;
    spec.kind = kind;
    spec.at = [member](void* owner) -> void* { return &(static_cast<T*>(owner)->*member); };
    fields_.push_back(std::move(spec));
    return fields_.back();
  }

  FieldSpec& number(const std::string& key, double T::*m, Range r) { return ranged(key, FieldKind::Number, m, r); }
  // Stored in radians; `degrees` is the rule on the value as written.
  FieldSpec& angle(const std::string& key, double T::*m, Range degrees) {
    return ranged(key, FieldKind::Angle, m, degrees);
  }
  FieldSpec& integer(const std::string& key, int T::*m, Range r) { return ranged(key, FieldKind::Integer, m, r); }
  FieldSpec& optionalNumber(const std::string& key, std::optional<double> T::*m, Range r) {
    return ranged(key, FieldKind::OptionalNumber, m, r);
  }
  FieldSpec& boolean(const std::string& key, bool T::*m) { return add(key, FieldKind::Boolean, m); }
  FieldSpec& seed(const std::string& key, std::uint64_t T::*m) { return add(key, FieldKind::Seed, m); }
  FieldSpec& text(const std::string& key, std::string T::*m) { return add(key, FieldKind::Text, m); }
  FieldSpec& point(const std::string& key, Vec2 T::*m) { return add(key, FieldKind::Point, m); }
  FieldSpec& segment(const std::string& key, Segment T::*m) { return add(key, FieldKind::Segment, m); }
  FieldSpec& pose(const std::string& key, Pose2 T::*m, bool yaw_optional) {
    FieldSpec& spec = add(key, FieldKind::Pose, m);
    spec.yaw_optional = yaw_optional;
    return spec;
  }

  // An enum member named through its table.
  template <class E>
  FieldSpec& choice(const std::string& key, E T::*m, const NameTable<E>& table) {
    FieldSpec& spec = add(key, FieldKind::Choice, m);
    spec.choices = table.names();
    spec.choice_name = [m, &table](const void* owner) -> std::string {
      return table.name(static_cast<const T*>(owner)->*m);
    };
    spec.set_choice = [m, &table](void* owner, const std::string& name) {
      const auto value = table.find(name);
      if (value) static_cast<T*>(owner)->*m = *value;
      return value.has_value();
    };
    return spec;
  }
  // A string member that must be one of `names`.
  FieldSpec& choice(const std::string& key, std::string T::*m, std::vector<std::string> names) {
    FieldSpec& spec = add(key, FieldKind::Choice, m);
    spec.choices = names;
    spec.choice_name = [m](const void* owner) { return static_cast<const T*>(owner)->*m; };
    spec.set_choice = [m, names](void* owner, const std::string& name) {
      for (const auto& n : names) {
        if (n == name) {
          static_cast<T*>(owner)->*m = name;
          return true;
        }
      }
      return false;
    };
    return spec;
  }

  template <class S>
  FieldSpec& block(const std::string& key, S T::*m, const FieldListOf<S>& list) {
    FieldSpec& spec = add(key, FieldKind::Block, m);
    spec.block = &list;
    return spec;
  }
  // A block whose fields are members of T itself: a file's sub-block that
  // groups some of the struct's own fields (`humans[i].reaction`).
  FieldSpec& block(const std::string& key, const FieldListOf<T>& list) {
    FieldSpec spec;
    spec.key = key;
    spec.kind = FieldKind::Block;
    spec.block = &list;
    spec.at = [](void* owner) { return owner; };
    fields_.push_back(std::move(spec));
    return fields_.back();
  }

  // Every field and relation of the nested struct's list, written flat in
  // this struct's block and reached through `m` (the social-force keys sit
  // directly in `reaction:` beside the human's own field of view).
  template <class S>
  void fieldsOf(S T::*m, const FieldListOf<S>& list) {
    auto inner = [m](void* owner) -> void* { return &(static_cast<T*>(owner)->*m); };
    auto inner_const = [m](const void* owner) -> const void* { return &(static_cast<const T*>(owner)->*m); };
    for (const FieldSpec& nested : list.fields()) {
      FieldSpec spec = nested;
      spec.at = [inner, at = nested.at](void* owner) { return at(inner(owner)); };
      if (nested.choice_name) {
        spec.choice_name = [inner_const, name = nested.choice_name](const void* owner) {
          return name(inner_const(owner));
        };
      }
      if (nested.set_choice) {
        spec.set_choice = [inner, set = nested.set_choice](void* owner, const std::string& name) {
          return set(inner(owner), name);
        };
      }
      fields_.push_back(std::move(spec));
    }
    for (const FieldRelation& nested : list.relations()) {
      relations_.push_back({nested.key, nested.rule, [inner_const, holds = nested.holds](const void* owner) {
                              return holds(inner_const(owner));
                            }});
    }
  }

  void relation(const std::string& key, const std::string& rule, std::function<bool(const T&)> holds) {
    relations_.push_back({key, rule, [holds](const void* owner) { return holds(*static_cast<const T*>(owner)); }});
  }

 private:
  template <class M>
  FieldSpec& ranged(const std::string& key, FieldKind kind, M T::*m, Range r) {
    FieldSpec& spec = add(key, kind, m);
    spec.range = r;
    return spec;
  }
};

}  // namespace lookout::sim
