// Every line of the trigger registry: a unique name that its trigger reports,
// parameters the reader and the writer can handle (none, or one field keyed
// by the name), defaults within their own rules, copies that do not share
// parameters; and each kind's variation, worked by hand.

#include "lookout/agents/triggers/trigger_registry.hpp"

#include <gtest/gtest.h>

#include <set>

#include "lookout/agents/triggers/at_time.hpp"
#include "lookout/agents/triggers/immediately.hpp"
#include "lookout/agents/triggers/robot_crosses.hpp"
#include "lookout/agents/triggers/robot_within.hpp"
#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/field_text.hpp"

namespace lookout::agents {
namespace {

// The parameters as the writer writes them: equal text, equal values.
std::string parametersText(const StartTrigger& trigger) {
  return sim::writeFieldsFlow(trigger.kind().fields(), trigger.kind().parameters());
}

TEST(TriggerRegistry, EveryLineIsAUniqueNameItsTriggerReports) {
  std::set<std::string> names;
  ASSERT_FALSE(triggerRegistry().empty());
  for (const TriggerEntry& entry : triggerRegistry()) {
    EXPECT_FALSE(entry.name.empty());
    EXPECT_TRUE(names.insert(entry.name).second) << "two lines named " << entry.name;
    EXPECT_EQ(entry.make().name(), entry.name);
    EXPECT_FALSE(entry.meaning.empty()) << entry.name;
    EXPECT_EQ(entry.meaning.find('\n'), std::string::npos) << entry.name;
    EXPECT_EQ(findTrigger(entry.name), &entry);
  }
  EXPECT_EQ(findTrigger("at_dawn"), nullptr);
}

TEST(TriggerRegistry, AKindTakesNoParameterOrOneKeyedByItsName) {
  // `{name: value}` is read and written as the list's one field.
  for (const TriggerEntry& entry : triggerRegistry()) {
    const auto& fields = entry.make().kind().fields().fields();
    if (fields.empty()) continue;  // written alone, like `immediately`
    ASSERT_EQ(fields.size(), 1u) << entry.name;
    EXPECT_EQ(fields[0].key, entry.name);
    EXPECT_FALSE(fields[0].meaning.empty()) << entry.name;
  }
}

TEST(TriggerRegistry, DefaultsKeepTheirOwnRulesAndCopiesDoNotShareThem) {
  for (const TriggerEntry& entry : triggerRegistry()) {
    const StartTrigger made = entry.make();
    EXPECT_NO_THROW(sim::checkFields(made.kind().fields(), made.kind().parameters())) << entry.name;
    // A copy, made or assigned, is a clone: its own parameters, the same values.
    const StartTrigger copy = made;
    StartTrigger assigned;
    assigned = copy;
    const StartTrigger* copies[] = {&copy, &assigned};
    for (const StartTrigger* other : copies) {
      EXPECT_EQ(other->name(), entry.name);
      EXPECT_NE(&other->kind(), &made.kind());
      EXPECT_EQ(parametersText(*other), parametersText(made));
    }
  }
}

TEST(TriggerRegistry, TheDefaultTriggerIsImmediately) {
  EXPECT_EQ(StartTrigger().name(), "immediately");
  EXPECT_NE(StartTrigger().as<Immediately>(), nullptr);
  EXPECT_EQ(StartTrigger().as<AtTime>(), nullptr);
  EXPECT_TRUE(immediately().fires({}));
}

TEST(TriggerVariation, EachKindMovesItsOwnParameterByItsShift) {
  // robot_within: the distance shift, never below 5 cm; the time shift does nothing.
  StartTrigger within = robotWithin(3.0);
  within.vary(0.25, 7.0);
  EXPECT_EQ(within.as<RobotWithin>()->params().distance_m, 3.25);
  within.vary(-4.0, 0.0);
  EXPECT_EQ(within.as<RobotWithin>()->params().distance_m, 0.05);

  // at_time: the time shift, never before 0; the distance shift does nothing.
  StartTrigger at = atTime(1.0);
  at.vary(7.0, 0.5);
  EXPECT_EQ(at.as<AtTime>()->params().time_s, 1.5);
  at.vary(0.0, -2.0);
  EXPECT_EQ(at.as<AtTime>()->params().time_s, 0.0);

  // robot_crosses: the line (0, 0) -> (2, 0) has the unit normal (0, 1), so a
  // shift of 0.5 moves both ends up by 0.5 and -0.5 down; the time shift does nothing.
  StartTrigger crosses = robotCrosses({{0.0, 0.0}, {2.0, 0.0}});
  crosses.vary(0.5, 7.0);
  const sim::Segment& line = crosses.as<RobotCrosses>()->params().line;
  EXPECT_EQ(line.a, Vec2(0.0, 0.5));
  EXPECT_EQ(line.b, Vec2(2.0, 0.5));
  crosses.vary(-1.0, 0.0);
  EXPECT_EQ(crosses.as<RobotCrosses>()->params().line.a, Vec2(0.0, -0.5));
}

}  // namespace
}  // namespace lookout::agents
