// The cost-term table and the profile's term list made from it.

#include "lookout/planner/band/cost_term_registry.hpp"

#include "lookout/planner/band/terms/acceleration_term.hpp"
#include "lookout/planner/band/terms/directional_term.hpp"
#include "lookout/planner/band/terms/human_obstacle_term.hpp"
#include "lookout/planner/band/terms/human_safety_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"
#include "lookout/planner/band/terms/kinematics_term.hpp"
#include "lookout/planner/band/terms/obstacle_term.hpp"
#include "lookout/planner/band/terms/path_term.hpp"
#include "lookout/planner/band/terms/time_term.hpp"
#include "lookout/planner/band/terms/time_to_collision_term.hpp"
#include "lookout/planner/band/terms/velocity_term.hpp"
#include "lookout/planner/band/terms/visibility_term.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::planner {

namespace {

// A line of the table: the term's config block at `member` of TebConfig, its
// field list, and a factory from that block.
template <class Config>
CostTermEntry entry(const char* name, Knowledge needs, Config TebConfig::*member,
                    const sim::FieldListOf<Config>& (*fields)(),
                    std::unique_ptr<CostTerm> (*make)(const Config&)) {
  CostTermEntry e;
  e.name = name;
  e.needs = needs;
  e.add_fields = [name, member, fields](sim::FieldListOf<TebConfig>& list) { list.block(name, member, fields()); };
  e.make = [member, make](const TebConfig& config) { return make(config.*member); };
  return e;
}

// The usual line: the term's class, built from its block.
template <class Term, class Config>
CostTermEntry term(const char* name, Knowledge needs, Config TebConfig::*member,
                   const sim::FieldListOf<Config>& (*fields)()) {
  return entry<Config>(name, needs, member, fields,
                       [](const Config& c) -> std::unique_ptr<CostTerm> { return std::make_unique<Term>(c); });
}

}  // namespace

const std::vector<CostTermEntry>& costTermRegistry() {
  using K = Knowledge;
  using C = TebConfig;
  static const std::vector<CostTermEntry> table = {
      // The band's own terms and the static map: every profile.
      term<TimeTerm>("time", K::Band, &C::time, timeTermFields),
      term<VelocityTerm>("velocity", K::Band, &C::velocity, velocityTermFields),
      term<AccelerationTerm>("acceleration", K::Band, &C::acceleration, accelerationTermFields),
      term<KinematicsTerm>("kinematics", K::Band, &C::kinematics, kinematicsTermFields),
      term<ObstacleTerm>("obstacle", K::Band, &C::obstacle, obstacleTermFields),
      term<PathTerm>("path", K::Band, &C::path, pathTermFields),
      // What each profile knows about humans.
      term<HumanObstacleTerm>("human_obstacle", K::HumanObstacles, &C::human_obstacle, humanObstacleTermFields),
      term<HumanSafetyTerm>("human_safety", K::HumanAware, &C::human_safety, humanSafetyTermFields),
      term<TimeToCollisionTerm>("time_to_collision", K::HumanAware, &C::time_to_collision, timeToCollisionTermFields),
      term<DirectionalTerm>("directional", K::HumanAware, &C::directional, directionalTermFields),
      term<VisibilityTerm>("visibility", K::HumanAware, &C::visibility, visibilityTermFields),
      entry("invisible_human", K::InvisibleHumans, &C::invisible_human, invisibleHumanTermFields,
            makeInvisibleHumanTerm),
  };
  return table;
}

CostTerms makeCostTerms(const TebConfig& config, const TebProfile& profile) {
  CostTerms terms;
  for (const CostTermEntry& line : costTermRegistry()) {
    if (!profile.knows(line.needs)) continue;
    terms.push_back(line.make(config));
    LOOKOUT_CHECK(line.name == terms.back()->name(),
                  "the cost term of the registry's line '" + line.name + "' reports itself as '" +
                      terms.back()->name() + "'");
  }
  return terms;
}

}  // namespace lookout::planner
