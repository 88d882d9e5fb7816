#pragma once
// The admissible speed (DWA's admissible velocities): the largest speed, at
// most the commanded one, that a braking check accepts. Shared by the band
// planner's command and the simple follower's, each with its own check of
// what braking from a speed does.

namespace lookout::planner {

// `speed` itself when keeps_clear(speed); otherwise the largest fraction of
// it found by seven halvings (to 1 %) whose speed keeps_clear accepts, times
// speed; 0 when none does.
template <typename KeepsClear>
double admissibleSpeedBy(double speed, KeepsClear&& keeps_clear) {
  if (keeps_clear(speed)) return speed;
  double good = 0.0, bad = 1.0;  // fractions of speed
  for (int i = 0; i < 7; ++i) {
    const double mid = 0.5 * (good + bad);
    (keeps_clear(mid * speed) ? good : bad) = mid;
  }
  return good * speed;
}

}  // namespace lookout::planner
