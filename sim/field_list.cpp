#include "lookout/sim/field_list.hpp"

#include <cmath>
#include <sstream>

namespace lookout::sim {

const char* fieldSourceName(FieldSource source) {
  switch (source) {
    case FieldSource::Paper: return "paper";
    case FieldSource::ReferenceCode: return "reference code";
    case FieldSource::Literature: return "literature";
    case FieldSource::Measured: return "measured";
    case FieldSource::Lookout: return "Lookout";
  }
  return "Lookout";
}

bool Range::contains(double value) const {
  if (std::isnan(value)) return false;
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  return above_min && below_max;
}

std::string numberText(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string Range::text() const {
  const bool no_min = std::isinf(min) && min < 0;
  const bool no_max = std::isinf(max) && max > 0 && max_open;
  if (no_min && no_max) return "any number";
  if (no_max) return (min_open ? "> " : ">= ") + numberText(min);
  if (no_min) return (max_open ? "< " : "<= ") + numberText(max);
  return std::string("in ") + (min_open ? "(" : "[") + numberText(min) + ", " + numberText(max) + (max_open ? ")" : "]");
}

std::string Range::rule() const {
  const bool no_max = std::isinf(max) && max > 0 && max_open;
  if (no_max && min == 0.0) return min_open ? "must be greater than 0" : "must not be negative";
  if (!min_open && !max_open && std::isfinite(min) && std::isfinite(max)) {
    return "must be between " + numberText(min) + " and " + numberText(max);
  }
  return "must be " + text();
}

Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
Range between(double min, double max) { return {min, max, false, false}; }
Range atLeast(double min) { return {min, std::numeric_limits<double>::infinity(), false, true}; }
Range aboveUpTo(double min, double max) { return {min, max, true, false}; }
Range upToInfinity(double min_open) { return {min_open, std::numeric_limits<double>::infinity(), true, false}; }

const FieldSpec* FieldList::find(const std::string& key) const {
  for (const FieldSpec& spec : fields_) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

FieldSpec* FieldList::find(const std::string& key) {
  for (FieldSpec& spec : fields_) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

}  // namespace lookout::sim
