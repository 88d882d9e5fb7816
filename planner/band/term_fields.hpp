#pragma once
// What the cost terms' field lists share: the vocabulary they are written in
// and the keys more than one term has (a weight; the two-level clearance
// penalty of the static map and of the smb humans). Each term's list is in
// the term's own .cpp; include this from those files only.

#include <string>

#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

using sim::FieldListOf;
using sim::FieldSource;
using sim::aboveUpTo;
using sim::atLeast;
using sim::between;
using sim::nonNegative;
using sim::positive;

template <class T>
void weightField(FieldListOf<T>& l, const std::string& meaning, FieldSource source = FieldSource::ReferenceCode) {
  l.number("weight", &T::weight, between(0.0, 1e6)).means(meaning).from(source);
}

// The static map's and the smb humans' clearance terms share their keys.
template <class T>
void clearanceFields(FieldListOf<T>& l, const std::string& what) {
  l.number("min_distance", &T::min_distance, between(0.0, 10.0)).unitIs("m")
      .means("penalised below this distance, robot surface to " + what).from(FieldSource::ReferenceCode);
  weightField(l, "of the min_distance penalty");
  l.number("inflation_distance", &T::inflation_distance, between(0.0, 10.0)).unitIs("m")
      .means("a weaker penalty up to this distance").from(FieldSource::ReferenceCode);
  l.number("inflation_weight", &T::inflation_weight, between(0.0, 1e6)).means("of the inflation penalty")
      .from(FieldSource::ReferenceCode);
}

}  // namespace lookout::planner
