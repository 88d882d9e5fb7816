#pragma once
// The one table of start-trigger kinds (trigger_registry.cpp), one line per
// kind: its name, what it means, and a factory of a default instance. The
// scenario reader, the writer and the reference go through it, so a new kind
// is its own files under agents/triggers/ and its line here, nothing else;
// tests/agents/trigger_registry_test.cpp checks every line. The kinds are
// listed rather than registering themselves from their own files: a static
// library drops the objects nothing refers to, and with them their
// registration.

#include <functional>
#include <string>
#include <vector>

#include "lookout/agents/triggers/start_trigger.hpp"

namespace lookout::agents {

struct TriggerEntry {
  std::string name;     // the kind's name in a file; the name its trigger reports
  std::string meaning;  // one line, for the reference
  std::function<StartTrigger()> make;  // the kind with its default parameters
};

// Every kind, in the order the reference lists them. A line whose trigger
// reports another name, or two lines of one name, is a programmer's error
// (sim::ProgrammerError), found at the first call.
const std::vector<TriggerEntry>& triggerRegistry();

// The line of that name, or null.
const TriggerEntry* findTrigger(const std::string& name);

// What is said of a name findTrigger refuses: "unknown trigger 'x' (known:
// immediately, at_time, ...)".
std::string unknownTriggerRule(const std::string& name);

}  // namespace lookout::agents
