// Checks of a human's configuration; each broken rule names its key.

#include "agents/human_checks.hpp"

#include <cmath>
#include <string>

#include "sim/input_error.hpp"

namespace lookout::agents {

namespace {

class Checker {
 public:
  explicit Checker(int index) : prefix_("humans[" + std::to_string(index) + "].") {}

  void require(bool ok, const std::string& key, const std::string& rule) const {
    if (!ok) throw sim::InputError("", 0, prefix_ + key, rule);
  }
  void positive(double value, const std::string& key) const {
    require(std::isfinite(value) && value > 0.0, key, "must be a finite number > 0");
  }
  void nonNegative(double value, const std::string& key) const {
    require(std::isfinite(value) && value >= 0.0, key, "must be a finite number >= 0");
  }
  void finite(const Vec2& value, const std::string& key) const {
    require(value.allFinite(), key, "must be a finite point");
  }
  // The disc of radius r around p does not overlap a wall.
  void clear(const sim::DistanceField& field, const Vec2& p, double r, const std::string& key) const {
    if (!field.grid().contains(p)) return;  // no walls beyond the grid
    const double clearance = field.clearance(p);
    require(clearance >= r, key,
            "the human's disc overlaps a wall there (clearance " + std::to_string(clearance) +
                " m < radius " + std::to_string(r) + " m)");
  }

 private:
  std::string prefix_;
};

}  // namespace

void checkHuman(const HumanConfig& human, int index, const sim::DistanceField& field) {
  const Checker c(index);
  c.positive(human.radius, "radius");
  c.nonNegative(human.preferred_speed, "speed");
  c.finite(human.start, "start");
  c.require(std::isfinite(human.field_of_view) && human.field_of_view > 0.0 &&
                human.field_of_view <= 2.0 * sim::kPi + 1e-12,
            "reaction.field_of_view", "must lie in (0, 360] degrees");
  c.positive(human.sight_range, "reaction.sight_range");

  const SocialForceParams& s = human.social;
  c.positive(s.relaxation_time, "reaction.relaxation_time");
  c.nonNegative(s.human_strength, "reaction.human_strength");
  c.positive(s.human_range, "reaction.human_range");
  c.nonNegative(s.robot_strength, "reaction.robot_strength");
  c.positive(s.robot_range, "reaction.robot_range");
  c.nonNegative(s.wall_strength, "reaction.wall_strength");
  c.positive(s.wall_range, "reaction.wall_range");
  c.require(std::isfinite(s.anisotropy) && s.anisotropy >= 0.0 && s.anisotropy <= 1.0,
            "reaction.anisotropy", "must lie in [0, 1]");
  c.positive(s.max_speed_factor, "reaction.max_speed_factor");
  c.nonNegative(s.step_time, "reaction.step_time");
  c.nonNegative(s.evasion, "reaction.evasion");

  const RouteParams& r = human.route_params;
  c.positive(r.arrival_radius, "route_params.arrival_radius");
  c.nonNegative(r.pass_radius, "route_params.pass_radius");
  c.positive(r.stop_deceleration, "route_params.stop_deceleration");

  const StartTrigger& t = human.trigger;
  c.nonNegative(t.time_s, "trigger.at_time");
  c.nonNegative(t.distance_m, "trigger.robot_within");
  c.finite(t.line.a, "trigger.robot_crosses");
  c.finite(t.line.b, "trigger.robot_crosses");

  c.clear(field, human.start, human.radius, "start");
  for (std::size_t k = 0; k < human.route.size(); ++k) {
    const std::string key = "route[" + std::to_string(k) + "]";
    c.finite(human.route[k].position, key);
    c.nonNegative(human.route[k].wait_s, key + ".wait");
    c.clear(field, human.route[k].position, human.radius, key);
  }
}

}  // namespace lookout::agents
