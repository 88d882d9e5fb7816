#pragma once
// The one table of the band's cost terms (cost_term_registry.cpp), one line
// per term, in the order the optimizer sums them and reports their costs:
//   - its name, the `planner.teb.<name>` key of its config block and the name
//     its CostTerm reports (checked when the terms are made);
//   - what a profile must know to optimize it (teb_profile.hpp);
//   - its config block's field list, which tebConfigFields() adds, in the
//     table's order, under the term's name;
//   - its factory from the band planner's config.
// A term is its own files (the class, its config struct and its field list),
// its block in TebConfig, and its line here; the gradient test checks every
// line, so a new term touches nothing else. The terms are listed here rather
// than registering themselves from their own files: a static library drops
// the objects nothing refers to, and with them their registration.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/planner/band/teb_config.hpp"
#include "lookout/planner/band/teb_profile.hpp"

namespace lookout::planner {

struct CostTermEntry {
  std::string name;
  Knowledge needs = Knowledge::Band;
  // Adds the `<name>` block, the term's own field list, to the band planner's list.
  std::function<void(sim::FieldListOf<TebConfig>&)> add_fields;
  std::function<std::unique_ptr<CostTerm>(const TebConfig&)> make;
};

// Every term, in order.
const std::vector<CostTermEntry>& costTermRegistry();

// The terms a profile optimizes: the registry's lines whose knowledge it has,
// in the registry's order. A term reporting a name other than its line's is
// a programmer's error (sim::ProgrammerError).
CostTerms makeCostTerms(const TebConfig& config, const TebProfile& profile);

}  // namespace lookout::planner
