#pragma once
// Which visible humans a human-aware term can skip for a whole band: a box
// around the band's poses and its fastest interval, against the box the
// human's prediction stays in over the band's time (HumanMotion::extent).
// A term skips a human only when every pose is provably out of the term's
// reach, so skipping changes no cost and no gradient, bit for bit; it only
// saves the per-pose work in crowds, where most people are far from the
// band.

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/band.hpp"
#include "lookout/planner/band/human_motion.hpp"

namespace lookout::planner {

struct BandReach {
  Vec2 low;
  Vec2 high;
  double max_speed = 0.0;  // m/s, the fastest interval's
  double t_end = 0.0;      // s, the last pose's time
};

inline BandReach bandReach(const Band& band) {
  BandReach r{band.poses.front().position(), band.poses.front().position(), 0.0, band.times.back()};
  for (int k = 1; k < band.size(); ++k) {
    const Vec2 p = band.poses[k].position();
    r.low = r.low.cwiseMin(p);
    r.high = r.high.cwiseMax(p);
    const double length = (p - band.poses[k - 1].position()).norm();
    r.max_speed = std::max(r.max_speed, length / band.dts[k - 1]);
  }
  return r;
}

// True when every pose of the band stays farther than reach (centre to
// centre) from the human at every time of the band. A reach that is not
// finite never holds. The bound carries a relative slack of 1e-9 so that
// rounding cannot skip a pair the term would have counted.
inline bool staysBeyond(const BandReach& band, const HumanMotion::Extent& human, double reach) {
  if (!std::isfinite(reach)) return false;
  const double gx = std::max({0.0, human.low.x() - band.high.x(), band.low.x() - human.high.x()});
  const double gy = std::max({0.0, human.low.y() - band.high.y(), band.low.y() - human.high.y()});
  const double gap = std::sqrt(gx * gx + gy * gy);
  return gap > reach * (1.0 + 1e-9) + 1e-9;
}

}  // namespace lookout::planner
