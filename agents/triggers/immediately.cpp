#include "lookout/agents/triggers/immediately.hpp"

namespace lookout::agents {

const sim::FieldListOf<NoParameters>& Immediately::fieldList() {
  // Empty: a file writes the name alone, `trigger: immediately`.
  static const sim::FieldListOf<NoParameters> list("immediately takes no parameters.");
  return list;
}

StartTrigger immediately() { return StartTrigger(std::make_unique<Immediately>()); }

}  // namespace lookout::agents
