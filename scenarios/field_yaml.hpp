#pragma once
// The scenario reader generated from a field list (sim/field_list.hpp): each
// field the list declares is read with its kind and rule, nested blocks
// through their own readers, and the list's relations checked on the result.
// Errors name the file, the line and the dotted key. Internal to scenarios/.

#include <string>

#include "lookout/scenarios/yaml_fields.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::scenarios {

// Reads every field of `list` that `f` holds into the struct at `owner`. The
// caller may read keys of its own from `f`, then calls f.finish() and
// checkRelations.
void readFields(FieldReader& f, const sim::FieldList& list, void* owner);

// Fails at the relation's key (its line when the file sets it, else the block's).
void checkRelations(const FieldReader& f, const sim::FieldList& list, const void* owner);

// The whole of a block described by `list` alone: its fields, no unknown
// key, its relations.
void readBlock(const YAML::Node& node, const std::string& file, const std::string& path,
               const sim::FieldList& list, void* owner);

template <class T>
void readFields(FieldReader& f, const sim::FieldListOf<T>& list, T& owner) {
  readFields(f, static_cast<const sim::FieldList&>(list), static_cast<void*>(&owner));
}
template <class T>
void checkRelations(const FieldReader& f, const sim::FieldListOf<T>& list, const T& owner) {
  checkRelations(f, static_cast<const sim::FieldList&>(list), static_cast<const void*>(&owner));
}
template <class T>
void readBlock(const YAML::Node& node, const std::string& file, const std::string& path,
               const sim::FieldListOf<T>& list, T& owner) {
  readBlock(node, file, path, static_cast<const sim::FieldList&>(list), static_cast<void*>(&owner));
}

}  // namespace lookout::scenarios
