#include "lookout/agents/triggers/start_trigger.hpp"

#include "lookout/agents/triggers/immediately.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::agents {

StartTrigger::StartTrigger() : kind_(std::make_unique<Immediately>()) {}

StartTrigger::StartTrigger(std::unique_ptr<Trigger> kind) : kind_(std::move(kind)) {
  LOOKOUT_CHECK(kind_ != nullptr, "a start trigger needs a kind");
}

StartTrigger::StartTrigger(const StartTrigger& other) : kind_(other.kind_->clone()) {}

StartTrigger& StartTrigger::operator=(const StartTrigger& other) {
  if (this != &other) kind_ = other.kind_->clone();
  return *this;
}

}  // namespace lookout::agents
