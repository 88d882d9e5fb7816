#pragma once
// The validator generated from a field list: every field's rule, then the
// relations between fields.

#include <string>

#include "lookout/sim/config_error.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::sim {

// Throws ConfigError naming `prefix` + the field's dotted key.
void checkFields(const FieldList& list, const void* owner, const std::string& prefix = "");

template <class T>
void checkFields(const FieldListOf<T>& list, const T& owner, const std::string& prefix = "") {
  checkFields(static_cast<const FieldList&>(list), static_cast<const void*>(&owner), prefix);
}

// What a choice field says of a name not in its list: "unknown 'x' (known: a, b)".
std::string unknownChoiceRule(const FieldSpec& spec, const std::string& name);

// The value of a Number, Angle (in degrees) or Integer field, for the checks
// and writers; Boolean as 0 or 1.
double fieldNumber(const FieldSpec& spec, const void* owner);

}  // namespace lookout::sim
