// The band planner's field list: every `planner.teb.*` key with its rule,
// unit, source and meaning; the cost terms' blocks come from their own lists
// through the registry. The structs (teb_config.hpp) hold the defaults.

#include "lookout/planner/band/teb_config.hpp"

#include <cmath>

#include "lookout/planner/band/cost_term_registry.hpp"

namespace lookout::planner {

namespace {

using sim::FieldListOf;
using sim::FieldSource;
using sim::aboveUpTo;
using sim::atLeast;
using sim::between;
using sim::nonNegative;
using sim::positive;

const FieldListOf<BandConfig>& bandFields() {
  static const FieldListOf<BandConfig> list = [] {
    FieldListOf<BandConfig> l("The band: poses and time intervals from the robot to a local goal.");
    l.number("lookahead", &BandConfig::lookahead, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("distance along the global path to the local goal")
        .from(FieldSource::ReferenceCode, "TEB's max_global_plan_lookahead_dist");
    l.number("dt_ref", &BandConfig::dt_ref, aboveUpTo(0.0, 10.0)).unitIs("s")
        .means("reference time interval between poses").from(FieldSource::ReferenceCode, "TEB's dt_ref");
    l.number("dt_hysteresis", &BandConfig::dt_hysteresis, between(0.0, 10.0)).unitIs("s")
        .means("a pose is inserted above dt_ref + this, removed below dt_ref - this")
        .from(FieldSource::ReferenceCode, "TEB's dt_hysteresis");
    l.integer("min_poses", &BandConfig::min_poses, between(3, 1000))
        .means("fewest poses in the band (the robot's, one free pose, the goal)")
        .from(FieldSource::ReferenceCode, "TEB's min_samples");
    l.integer("max_poses", &BandConfig::max_poses, between(3, 1000)).means("most poses in the band")
        .from(FieldSource::Lookout);
    l.number("dt_min", &BandConfig::dt_min, aboveUpTo(0.0, 10.0)).unitIs("s")
        .means("lower bound of every interval in the solve");
    l.number("dt_max", &BandConfig::dt_max, aboveUpTo(0.0, 10.0)).unitIs("s")
        .means("upper bound of every interval in the solve: a longer one would let a human slip between two "
               "poses unseen by the human terms");
    l.number("reinit_distance", &BandConfig::reinit_distance, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("a local goal this far from the last band's end starts a fresh band");
    l.number("fresh_band_deviation", &BandConfig::fresh_band_deviation, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("a warm-started band farther than this from the global path is solved alongside a fresh band "
               "from the path, and the cheaper one kept")
        .from(FieldSource::Measured, "the corridor's planner failures");
    l.number("fresh_band_slowness", &BandConfig::fresh_band_slowness, between(0.0, 1000.0))
        .means("a warm-started band taking longer than this times the local path's length over the forward "
               "speed in force (stuck creeping) is solved alongside a fresh band, and the fresh one kept if it is "
               "cheaper and no worse for the people; 0: never")
        .from(FieldSource::Measured, "the ward's creeping band; the library at seeds 21-40 held out (README)");
    l.number("goal_tolerance", &BandConfig::goal_tolerance, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("this close to the goal the band planner stops the robot");
    l.relation("dt_hysteresis", "must be less than dt_ref",
               [](const BandConfig& c) { return c.dt_hysteresis < c.dt_ref; });
    l.relation("max_poses", "must be >= min_poses", [](const BandConfig& c) { return c.max_poses >= c.min_poses; });
    l.relation("dt_min", "must be less than dt_ref - dt_hysteresis",
               [](const BandConfig& c) { return c.dt_min < c.dt_ref - c.dt_hysteresis; });
    l.relation("dt_max", "must be >= dt_ref + dt_hysteresis",
               [](const BandConfig& c) { return c.dt_max >= c.dt_ref + c.dt_hysteresis; });
    return l;
  }();
  return list;
}

const FieldListOf<OptimizerConfig>& optimizerFields() {
  static const FieldListOf<OptimizerConfig> list = [] {
    FieldListOf<OptimizerConfig> l("The NLopt solve of the band.");
    l.choice("algorithm", &OptimizerConfig::algorithm, optimizerAlgorithmNames())
        .means("NLopt gradient algorithm (bench/RESULTS.md compares them)")
        .from(FieldSource::Measured, "bench/planner_teb_bench");
    l.integer("lbfgs_storage", &OptimizerConfig::lbfgs_storage, between(1, 1000))
        .means("L-BFGS vector storage (NLopt's set_vector_storage)");
    l.integer("outer_iterations", &OptimizerConfig::outer_iterations, between(1, 100))
        .means("outer iterations per cycle, each a resize of the band then a solve")
        .from(FieldSource::ReferenceCode, "TEB's no_outer_iterations");
    l.integer("max_evaluations", &OptimizerConfig::max_evaluations, between(1, 100000))
        .means("cost evaluations per solve, at most");
    l.number("ftol_rel", &OptimizerConfig::ftol_rel, between(0.0, 1.0))
        .means("relative cost tolerance that ends a solve; 0 is NLopt's \"off\"");
    l.number("xtol_rel", &OptimizerConfig::xtol_rel, between(0.0, 1.0))
        .means("relative step tolerance that ends a solve; 0 is NLopt's \"off\"");
    l.number("max_time_ms", &OptimizerConfig::max_time_ms, between(0.0, 60000.0)).unitIs("ms")
        .means("wall time per solve (NLopt's maxtime); 0 = no limit: a time limit makes runs depend on the "
               "machine");
    return l;
  }();
  return list;
}

const FieldListOf<ModeConfig>& modeFields() {
  static const FieldListOf<ModeConfig> list = [] {
    FieldListOf<ModeConfig> l("Pass Through and Approaching Goal (paper section III).");
    l.number("pass_through_speed", &ModeConfig::pass_through_speed, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("speed cap while passing through a passage")
        .from(FieldSource::Paper, "0.3; reference code 0.2");
    l.number("pass_through_distance", &ModeConfig::pass_through_distance, sim::upToInfinity(0.0)).unitIs("m")
        .means("within this distance of the passage's invisible humans the robot is held to pass_through_speed; "
               "farther, on a braking curve that reaches it there; .inf: the cap at every distance (the paper)");
    l.number("pass_through_braking", &ModeConfig::pass_through_braking, aboveUpTo(0.0, 20.0)).unitIs("m/s^2")
        .means("deceleration of the braking curve outside pass_through_distance")
        .from(FieldSource::Lookout, "the robot's default max_linear_accel, so that it can follow the curve");
    l.boolean("invisible_cost_in_pass_through", &ModeConfig::invisible_cost_in_pass_through)
        .means("keep the invisible-human cost on in Pass Through (the paper: off)");
    l.number("hold_time", &ModeConfig::hold_time, between(0.0, 600.0)).unitIs("s")
        .means("Pass Through is held this long after the last passage detection")
        .from(FieldSource::ReferenceCode);
    l.number("approaching_goal_distance", &ModeConfig::approaching_goal_distance, between(0.0, 100.0)).unitIs("m")
        .means("nearer the goal, the invisible-human cost is off").from(FieldSource::Paper);
    return l;
  }();
  return list;
}

const FieldListOf<FallbackConfig>& fallbackFields() {
  static const FieldListOf<FallbackConfig> list = [] {
    FieldListOf<FallbackConfig> l("What to do when a solve fails or gives a non-finite band.");
    l.number("max_age", &FallbackConfig::max_age, between(0.0, 60.0)).unitIs("s")
        .means("the last good trajectory, shifted, is used this long after it was planned");
    l.integer("check_poses", &FallbackConfig::check_poses, between(0, 1000))
        .means("a solution whose first poses after the robot's overlap the static map is rejected")
        .from(FieldSource::ReferenceCode, "TEB's feasibility check");
    l.number("wall_margin", &FallbackConfig::wall_margin, between(0.0, 1.0)).unitIs("m")
        .means("the shifted trajectory is replayed, and a solved command's speed kept, only while braking to "
               "rest from it keeps this clearance beyond the radius")
        .from(FieldSource::Measured, "l_corner.yaml");
    l.boolean("admissible_speed", &FallbackConfig::admissible_speed)
        .means("the solved command's speed is lowered until braking to rest from it keeps the robot off the "
               "walls (DWA's admissible velocities)");
    l.number("people_margin", &FallbackConfig::people_margin, between(0.0, 1.0)).unitIs("m")
        .means("surface to surface: the solved command's speed is lowered until braking to rest from it comes "
               "no nearer a person it sees than this, or than braking at once does (0: no such check)");
    l.number("people_prediction", &FallbackConfig::people_prediction, between(0.0, 10.0)).unitIs("s")
        .means("in that check, people walk on at their tracked velocity this long, then stand");
    return l;
  }();
  return list;
}

}  // namespace

const sim::FieldListOf<TebConfig>& tebConfigFields() {
  static const FieldListOf<TebConfig> list = [] {
    FieldListOf<TebConfig> l("The timed-elastic-band planner of the smb, cohan and cohan-invisible profiles. The "
                             "robot's limits come from robot.limits.");
    l.block("band", &TebConfig::band, bandFields());
    l.block("optimizer", &TebConfig::optimizer, optimizerFields());
    l.block("modes", &TebConfig::modes, modeFields());
    l.block("fallback", &TebConfig::fallback, fallbackFields());
    l.block("patience", &TebConfig::patience, patienceFields());
    l.block("keep_right", &TebConfig::keep_right, keepRightFields());
    l.block("pull_over", &TebConfig::pull_over, bandPullOverFields());
    // One block per cost term, from the term's own list, in the registry's order.
    for (const CostTermEntry& term : costTermRegistry()) term.add_fields(l);
    return l;
  }();
  return list;
}

void validateTebConfig(const TebConfig& config) {
  if (!(std::isfinite(config.control_period) && config.control_period > 0.0)) {
    throw sim::ConfigError("control_period", "must be greater than 0");
  }
  sim::checkFields(tebConfigFields(), config);
}

}  // namespace lookout::planner
