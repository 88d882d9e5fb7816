// A human's `trigger:`, of any kind in agents::triggerRegistry(): read by
// the kind's field list, so this file names no kind.

#include "lookout/agents/triggers/trigger_registry.hpp"
#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_fields.hpp"
#include "lookout/sim/field_text.hpp"

namespace lookout::scenarios {

namespace {

// The syntax the registry allows, for the error about a trigger of neither
// form: "immediately, {at_time: >= 0}, ...".
std::string triggerForms() {
  std::string forms;
  for (const agents::TriggerEntry& entry : agents::triggerRegistry()) {
    const auto& fields = entry.make().kind().fields().fields();
    const std::string form =
        fields.empty() ? entry.name : "{" + entry.name + ": " + sim::fieldRuleText(fields[0]) + "}";
    forms += (forms.empty() ? "" : ", ") + form;
  }
  return forms;
}

}  // namespace

void readTrigger(const YAML::Node& node, const std::string& file, const std::string& key,
                 agents::StartTrigger& trigger) {
  const bool named = node.IsScalar();
  const bool mapped = node.IsMap() && node.size() == 1 && node.begin()->first.IsScalar();
  if (!named && !mapped) {
    throw sim::InputError(file, lineOf(node), key, "a trigger is one of: " + triggerForms());
  }
  const YAML::Node name_node = named ? node : node.begin()->first;
  const std::string name = name_node.Scalar();
  const std::string at = named ? key : key + "." + name;
  const int line = lineOf(name_node);
  const agents::TriggerEntry* entry = agents::findTrigger(name);
  if (entry == nullptr) throw sim::InputError(file, line, at, agents::unknownTriggerRule(name));
  agents::StartTrigger read = entry->make();
  agents::Trigger& kind = read.kind();
  const bool takes_value = !kind.fields().fields().empty();
  if (named && takes_value) throw sim::InputError(file, line, at, "needs a value: {" + name + ": ...}");
  if (!named) {
    if (!takes_value) throw sim::InputError(file, line, at, "takes no value: write it alone");
    FieldReader f(node, file, key);
    if (!f.has(name)) f.fail(name, "needs a value");
    readFields(f, kind.fields(), kind.parameters());
    f.finish();
    checkRelations(f, kind.fields(), kind.parameters());
  }
  trigger = read;
}

}  // namespace lookout::scenarios
