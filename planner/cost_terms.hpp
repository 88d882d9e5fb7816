#pragma once
// The one explicit list of cost terms: which terms a profile optimizes, in
// the order their costs are reported. Adding a term touches this file's .cpp
// (and the new term's own files) only.

#include <memory>
#include <vector>

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"
#include "planner/teb_profile.hpp"

namespace lookout::planner {

using CostTerms = std::vector<std::unique_ptr<CostTerm>>;

CostTerms makeCostTerms(const TebConfig& config, const TebProfile& profile);

}  // namespace lookout::planner
