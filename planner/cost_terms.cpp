// Profile -> cost terms.

#include "planner/cost_terms.hpp"

#include "planner/acceleration_term.hpp"
#include "planner/directional_term.hpp"
#include "planner/human_obstacle_term.hpp"
#include "planner/human_safety_term.hpp"
#include "planner/invisible_human_stopping_term.hpp"
#include "planner/invisible_human_term.hpp"
#include "planner/kinematics_term.hpp"
#include "planner/obstacle_term.hpp"
#include "planner/path_term.hpp"
#include "planner/time_term.hpp"
#include "planner/time_to_collision_term.hpp"
#include "planner/velocity_term.hpp"
#include "planner/visibility_term.hpp"

namespace lookout::planner {

CostTerms makeCostTerms(const TebConfig& config, const TebProfile& profile) {
  CostTerms terms;
  // Every profile: the band's own terms and the static map.
  terms.push_back(std::make_unique<TimeTerm>(config.time));
  terms.push_back(std::make_unique<VelocityTerm>(config.velocity));
  terms.push_back(std::make_unique<AccelerationTerm>(config.acceleration));
  terms.push_back(std::make_unique<KinematicsTerm>(config.kinematics));
  terms.push_back(std::make_unique<ObstacleTerm>(config.obstacle));
  terms.push_back(std::make_unique<PathTerm>(config.path));
  // What each profile knows about humans.
  if (profile.human_obstacles) {
    terms.push_back(std::make_unique<HumanObstacleTerm>(config.human_obstacle));
  }
  if (profile.human_aware) {
    terms.push_back(std::make_unique<HumanSafetyTerm>(config.human_safety));
    terms.push_back(std::make_unique<TimeToCollisionTerm>(config.time_to_collision));
    terms.push_back(std::make_unique<DirectionalTerm>(config.directional));
    terms.push_back(std::make_unique<VisibilityTerm>(config.visibility));
  }
  if (profile.invisible_humans) {
    if (config.invisible_human.formulation == InvisibleHumanFormulation::Stopping) {
      terms.push_back(std::make_unique<InvisibleHumanStoppingTerm>(config.invisible_human));
    } else {
      terms.push_back(std::make_unique<InvisibleHumanTerm>(config.invisible_human));
    }
  }
  return terms;
}

}  // namespace lookout::planner
