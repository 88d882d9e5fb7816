#pragma once
// `immediately`: the human walks from the first step. The default trigger.

#include "lookout/agents/triggers/start_trigger.hpp"

namespace lookout::agents {

struct NoParameters {};

class Immediately : public TriggerWith<Immediately, NoParameters> {
 public:
  static constexpr const char* kName = "immediately";
  static const sim::FieldListOf<NoParameters>& fieldList();

  bool fires(const TriggerMoment&) const override { return true; }
  void vary(double, double) override {}
};

StartTrigger immediately();

}  // namespace lookout::agents
