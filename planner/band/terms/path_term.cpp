// Pull towards the global path.

#include "lookout/planner/band/terms/path_term.hpp"

#include "lookout/planner/polyline.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<PathTermConfig>& pathTermFields() {
  static const sim::FieldListOf<PathTermConfig> list = [] {
    FieldListOf<PathTermConfig> l("Closeness to the global path.");
    weightField(l, "per pose, on the squared distance from the global path", FieldSource::Lookout);
    return l;
  }();
  return list;
}

double PathTerm::compute(const PlanningScene& scene, const Band& band, const BandCache&,
                         BandGradient& grad) const {
  if (scene.local_path.empty()) return 0.0;
  double cost = 0.0;
  for (int k = 1; k + 1 < band.size(); ++k) {
    const Vec2 p = band.poses[k].position();
    const Vec2 offset = p - projectOntoPath(scene.local_path, p).point;
    cost += config_.weight * offset.squaredNorm();
    grad.x[k] += 2.0 * config_.weight * offset.x();
    grad.y[k] += 2.0 * config_.weight * offset.y();
  }
  return cost;
}

}  // namespace lookout::planner
