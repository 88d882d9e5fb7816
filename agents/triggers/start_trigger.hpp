#pragma once
// A human's start trigger: one trigger of a registered kind, held by value.
// HumanConfig is copied freely (the run variation edits a copy per episode),
// so a copy clones the kind: two copies never share their parameters.

#include <memory>
#include <string>

#include "lookout/agents/triggers/trigger.hpp"

namespace lookout::agents {

class StartTrigger {
 public:
  // `immediately`: the human walks from t = 0.
  StartTrigger();
  // A kind made by its factory (atTime(2.0), ...) or the registry; never null.
  explicit StartTrigger(std::unique_ptr<Trigger> kind);

  // Copies clone; there is no cheaper move, so a trigger is never empty.
  StartTrigger(const StartTrigger& other);
  StartTrigger& operator=(const StartTrigger& other);

  std::string name() const { return kind_->name(); }
  const Trigger& kind() const { return *kind_; }
  Trigger& kind() { return *kind_; }

  bool fires(const TriggerMoment& moment) const { return kind_->fires(moment); }
  void vary(double distance_shift, double time_shift) { kind_->vary(distance_shift, time_shift); }

  // The kind as its own class, for code and tests that read its parameters
  // (`trigger.as<RobotWithin>()->params().distance_m`); null for another kind.
  template <class Kind>
  const Kind* as() const {
    return dynamic_cast<const Kind*>(kind_.get());
  }

 private:
  std::unique_ptr<Trigger> kind_;
};

}  // namespace lookout::agents
