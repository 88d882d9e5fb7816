// A human's `trigger:` in a file: every registered kind written by the
// scenario writer reads back to the same kind and parameters, and the forms
// a file may write keep their rules, each refusal at its key and line.

#include <gtest/gtest.h>

#include "lookout/agents/triggers/trigger_registry.hpp"
#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_writer.hpp"
#include "lookout/sim/field_text.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::validScenario;

std::string parametersText(const agents::StartTrigger& trigger) {
  return sim::writeFieldsFlow(trigger.kind().fields(), trigger.kind().parameters());
}

// The fixture's room, its one human starting on `trigger` (at line 16).
std::string withTrigger(const std::string& trigger) { return validScenario() + "    trigger: " + trigger + "\n"; }

TEST(TriggerFields, EveryRegisteredKindReadsBackAsWritten) {
  TempDir dir;
  const Scenario room = loadScenario(dir.write("room.yaml", validScenario()));
  for (const agents::TriggerEntry& entry : agents::triggerRegistry()) {
    // Varied, so that the values are not the defaults the reader starts from.
    agents::StartTrigger trigger = entry.make();
    trigger.vary(0.37, 1.25);
    Scenario scenario = room;
    scenario.humans[0].trigger = trigger;
    const std::string text = writeScenarioYaml(scenario);
    const Scenario again = loadScenario(dir.write(entry.name + ".yaml", text));
    EXPECT_EQ(again.humans[0].trigger.name(), entry.name);
    EXPECT_EQ(parametersText(again.humans[0].trigger), parametersText(trigger)) << entry.name;
    EXPECT_EQ(writeScenarioYaml(again), text) << entry.name;
  }
}

TEST(TriggerFields, TheFormsAFileWrites) {
  TempDir dir;
  struct Case {
    std::string written, name, parameters;
  };
  const Case cases[] = {
      {"immediately", "immediately", "{}"},
      {"{at_time: 2.5}", "at_time", "{at_time: 2.5}"},
      {"{robot_within: 1.5}", "robot_within", "{robot_within: 1.5}"},
      {"{robot_crosses: [[4.5, 0.2], [4.5, 5.8]]}", "robot_crosses", "{robot_crosses: [[4.5, 0.2], [4.5, 5.8]]}"},
      // A block mapping is the same mapping.
      {"\n      at_time: 0", "at_time", "{at_time: 0}"},
  };
  for (const Case& c : cases) {
    const Scenario s = loadScenario(dir.write("ok.yaml", withTrigger(c.written)));
    EXPECT_EQ(s.humans[0].trigger.name(), c.name) << c.written;
    EXPECT_EQ(parametersText(s.humans[0].trigger), c.parameters) << c.written;
  }
}

// The error of loading the room with this trigger.
sim::InputError refused(const std::string& trigger) {
  TempDir dir;
  try {
    loadScenario(dir.write("bad.yaml", withTrigger(trigger)));
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.line(), 16) << trigger;
    return e;
  }
  ADD_FAILURE() << "no error for trigger: " << trigger;
  return sim::InputError("", 0, "", "");
}

TEST(TriggerFields, EachKindsRuleIsTheFilesRule) {
  auto e = refused("{at_time: -1}");
  EXPECT_EQ(e.key(), "humans[0].trigger.at_time");
  EXPECT_EQ(e.rule(), "must be between 0 and 86400, got -1");
  e = refused("{robot_within: 0}");
  EXPECT_EQ(e.key(), "humans[0].trigger.robot_within");
  EXPECT_EQ(e.rule(), "must be in (0, 100], got 0");
  e = refused("{robot_crosses: [[1, 1], [1, 1]]}");
  EXPECT_EQ(e.key(), "humans[0].trigger.robot_crosses");
  EXPECT_EQ(e.rule(), "the line needs two different end points");
  e = refused("{robot_crosses: [[1, 1]]}");
  EXPECT_EQ(e.rule(), "expected a line [[x1, y1], [x2, y2]]");
  e = refused("{robot_crosses: [[1, 1], [1]]}");
  EXPECT_EQ(e.rule(), "expected a point [x, y]");
}

TEST(TriggerFields, AKindIsNamedOnceWithItsValueIfItTakesOne) {
  auto e = refused("at_dawn");
  EXPECT_EQ(e.key(), "humans[0].trigger");
  EXPECT_EQ(e.rule(), "unknown trigger 'at_dawn' (known: immediately, at_time, robot_within, robot_crosses)");
  e = refused("{at_dawn: 1}");
  EXPECT_EQ(e.key(), "humans[0].trigger.at_dawn");
  EXPECT_EQ(e.rule(), agents::unknownTriggerRule("at_dawn"));
  e = refused("at_time");
  EXPECT_EQ(e.key(), "humans[0].trigger");
  EXPECT_NE(e.rule().find("needs a value"), std::string::npos) << e.rule();
  e = refused("{at_time: ~}");
  EXPECT_EQ(e.key(), "humans[0].trigger.at_time");
  EXPECT_EQ(e.rule(), "needs a value");
  e = refused("{immediately: 1}");
  EXPECT_EQ(e.key(), "humans[0].trigger.immediately");
  EXPECT_NE(e.rule().find("takes no value"), std::string::npos) << e.rule();
  // Two kinds, or a list: neither form.
  for (const char* neither : {"{at_time: 1, robot_within: 2}", "[at_time, 1]"}) {
    e = refused(neither);
    EXPECT_EQ(e.key(), "humans[0].trigger");
    EXPECT_EQ(e.rule(),
              "a trigger is one of: immediately, {at_time: in [0, 86400]}, {robot_within: in (0, 100]}, "
              "{robot_crosses: [[x1, y1], [x2, y2]], two different ends}");
  }
}

}  // namespace
}  // namespace lookout::scenarios
