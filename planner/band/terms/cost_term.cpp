// The gradient buffer.

#include "lookout/planner/band/terms/cost_term.hpp"

namespace lookout::planner {

void BandGradient::reset(int poses) {
  const std::size_t n = static_cast<std::size_t>(poses);
  x.assign(n, 0.0);
  y.assign(n, 0.0);
  yaw.assign(n, 0.0);
  t.assign(n, 0.0);
  dt.assign(n > 0 ? n - 1 : 0, 0.0);
}

}  // namespace lookout::planner
