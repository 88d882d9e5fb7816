// The start-trigger table.

#include "lookout/agents/triggers/trigger_registry.hpp"

#include <memory>

#include "lookout/agents/triggers/at_time.hpp"
#include "lookout/agents/triggers/immediately.hpp"
#include "lookout/agents/triggers/robot_crosses.hpp"
#include "lookout/agents/triggers/robot_within.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::agents {

namespace {

// A line of the table: the kind's class, made with its default parameters.
template <class Kind>
TriggerEntry kind(const char* name, const char* meaning) {
  return {name, meaning, [] { return StartTrigger(std::make_unique<Kind>()); }};
}

std::vector<TriggerEntry> checked(std::vector<TriggerEntry> table) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    const StartTrigger made = table[i].make();
    LOOKOUT_CHECK(made.name() == table[i].name, "the trigger of the registry's line '" + table[i].name +
                                                    "' reports itself as '" + made.name() + "'");
    // The reader and the writer rely on it: `{name: value}` is the list's one field.
    const auto& fields = made.kind().fields().fields();
    LOOKOUT_CHECK(fields.empty() || (fields.size() == 1 && fields[0].key == table[i].name),
                  "trigger '" + table[i].name + "' needs no parameter or one field keyed by its name");
    for (std::size_t j = 0; j < i; ++j) {
      LOOKOUT_CHECK(table[j].name != table[i].name, "two trigger kinds are named '" + table[i].name + "'");
    }
  }
  return table;
}

}  // namespace

const std::vector<TriggerEntry>& triggerRegistry() {
  static const std::vector<TriggerEntry> table = checked({
      kind<Immediately>("immediately", "walks from t = 0"),
      kind<AtTime>("at_time", "walks from a time on"),
      kind<RobotWithin>("robot_within", "walks once the robot comes within a distance of the human"),
      kind<RobotCrosses>("robot_crosses", "walks once the robot crosses a line"),
  });
  return table;
}

const TriggerEntry* findTrigger(const std::string& name) {
  for (const TriggerEntry& entry : triggerRegistry()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::string unknownTriggerRule(const std::string& name) {
  std::string known;
  for (const TriggerEntry& entry : triggerRegistry()) known += (known.empty() ? "" : ", ") + entry.name;
  return "unknown trigger '" + name + "' (known: " + known + ")";
}

}  // namespace lookout::agents
