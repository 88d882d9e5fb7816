#pragma once
// One kind of start trigger: when a scripted human sets off. A kind is a
// class of its own (its files under agents/triggers/) and one line of the
// registry (trigger_registry.cpp); the scenario reader, the writer, the
// checks and the reference reach its parameters only through its field list,
// so they know no kind by name.

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::agents {

using sim::Vec2;

// What a trigger may look at, at one step.
struct TriggerMoment {
  double time = 0.0;                 // s, the step's time
  Vec2 human = Vec2::Zero();         // the human's centre
  Vec2 robot = Vec2::Zero();         // the robot's centre now
  std::optional<Vec2> robot_before;  // and at the previous step; none at the first
};

class Trigger {
 public:
  virtual ~Trigger() = default;

  // The kind's name, as a file writes it: `immediately`, or the key of
  // `{at_time: 2}`.
  virtual std::string name() const = 0;

  // Whether the human sets off at this step. Asked at every step until it
  // says yes, never after.
  virtual bool fires(const TriggerMoment& moment) const = 0;

  // The kind's parameters: the field list and the struct it describes. A
  // kind without parameters has an empty list; any other has exactly one
  // field, keyed by the kind's name (a block when it needs several values),
  // so that `{name: value}` is read and written by the list alone.
  virtual const sim::FieldList& fields() const = 0;
  virtual const void* parameters() const = 0;
  virtual void* parameters() = 0;

  // The run variation's draw for this human (scenarios/variation.cpp draws
  // both shifts for every human, whatever its kind): each kind decides which
  // of its parameters a shift moves, and keeps them within their rules.
  virtual void vary(double distance_shift, double time_shift) = 0;

  virtual std::unique_ptr<Trigger> clone() const = 0;
};

// The parameters, the list and the copy of a kind `Self` whose parameters
// are the struct `P`: Self gives kName, fieldList(), fires() and vary().
template <class Self, class P>
class TriggerWith : public Trigger {
 public:
  explicit TriggerWith(P params = {}) : params_(std::move(params)) {}

  const P& params() const { return params_; }

  std::string name() const override { return Self::kName; }
  const sim::FieldList& fields() const override { return Self::fieldList(); }
  const void* parameters() const override { return &params_; }
  void* parameters() override { return &params_; }
  std::unique_ptr<Trigger> clone() const override {
    return std::make_unique<Self>(static_cast<const Self&>(*this));
  }

 protected:
  P params_;
};

}  // namespace lookout::agents
