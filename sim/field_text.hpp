#pragma once
// Text generated from a field list: the values of a struct as YAML (what
// `lookout config --print` writes, and what the scenario reader reads back to
// the same values), and the reference table of the fields (docs/scenario-reference.md).

#include <string>

#include "lookout/sim/field_list.hpp"

namespace lookout::sim {

// One "key: value" line per field, nested blocks indented by two more spaces;
// an unset optional field is left out. Numbers are written in the fewest
// digits that read back to the same double; angles in degrees.
std::string writeFieldsYaml(const FieldList& list, const void* owner, int indent = 0);
// The same values on one line, as a YAML flow mapping "{key: value, ...}"
// (nested blocks as nested mappings), for a value written inline.
std::string writeFieldsFlow(const FieldList& list, const void* owner);

// A number in the fewest digits that read back to the same double (.inf for
// infinity), and a text as a double-quoted YAML scalar.
std::string yamlNumber(double value);
std::string yamlQuoted(const std::string& text);

// A value as the YAML writer writes it ("0.3", "270", "[1, 2]", "lbfgs").
std::string fieldValueText(const FieldSpec& spec, const void* owner);

// What a file may write for the field: "> 0", "in [0, 1]", "one of: paper, stopping".
std::string fieldRuleText(const FieldSpec& spec);

// The type column of the reference: "number", "angle", "pose", ...
const char* fieldTypeName(FieldKind kind);

// Markdown rows "| key | type | default | rule | unit | source | meaning |" for every
// field, nested blocks under their dotted key, defaults from the list's own
// default instance. No header: the caller writes it (see referenceHeader).
std::string writeFieldsReference(const FieldList& list, const std::string& prefix);
std::string referenceHeader();

}  // namespace lookout::sim
