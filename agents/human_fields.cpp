// A human's field lists: the social force's parameters, the reaction block
// and the human's own scalar keys, each with its rule, unit, source and
// meaning. The structs (human.hpp) hold the defaults.

#include "lookout/agents/human.hpp"

namespace lookout::agents {

namespace {

constexpr const char* kSocialForceSources =
    "Helbing and Molnar (1995), Moussaid et al. (2009), scaled for 0.3 m discs";

}  // namespace

const sim::FieldListOf<SocialForceParams>& socialForceFields() {
  using sim::FieldSource;
  using sim::aboveUpTo;
  using sim::between;
  using P = SocialForceParams;
  static const sim::FieldListOf<P> list = [] {
    sim::FieldListOf<P> l("Helbing and Molnar's social force model: a driving term towards the desired velocity, "
                          "the repulsion A exp((r_self + r_other - b) / B) of other humans and of the robot once "
                          "seen, and the repulsion of the walls.");
    l.number("relaxation_time", &P::relaxation_time, aboveUpTo(0.0, 10.0)).unitIs("s")
        .means("tau: the velocity relaxes towards the desired one in about this")
        .from(FieldSource::Literature, kSocialForceSources);
    l.number("human_strength", &P::human_strength, between(0.0, 100.0)).unitIs("m/s^2")
        .means("A for other humans").from(FieldSource::Literature, kSocialForceSources);
    l.number("human_range", &P::human_range, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("B for other humans").from(FieldSource::Literature, kSocialForceSources);
    l.number("robot_strength", &P::robot_strength, between(0.0, 100.0)).unitIs("m/s^2")
        .means("A for the robot, only once the human sees it")
        .from(FieldSource::Lookout, "the form of Helbing and Molnar (1995); no source names a value for a robot");
    l.number("robot_range", &P::robot_range, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("B for the robot")
        .from(FieldSource::Lookout, "the form of Helbing and Molnar (1995); no source names a value for a robot");
    l.number("wall_strength", &P::wall_strength, between(0.0, 100.0)).unitIs("m/s^2")
        .means("A for walls, along the distance field's way out")
        .from(FieldSource::Literature, "Helbing et al. (2000): 2000 N / 80 kg");
    l.number("wall_range", &P::wall_range, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("B for walls: short, so that two humans still pass each other in a 2 m corridor")
        .from(FieldSource::Literature, "Helbing et al. (2000)");
    l.number("anisotropy", &P::anisotropy, sim::between(0.0, 1.0))
        .means("lambda: the weight of forces from behind (1: as from ahead)")
        .from(FieldSource::Literature, kSocialForceSources);
    l.number("human_cutoff", &P::human_cutoff, between(0.0, 100.0)).unitIs("m")
        .means("0: every other human pushes; > 0: only those within this centre distance, found through a "
               "grid (O(N)). 5 m bounds a dropped push by 2e-3 m/s^2 at closing speeds up to 3.4 m/s "
               "(agents/crowd.cpp)")
        .from(FieldSource::Lookout);
    l.number("wall_cutoff", &P::wall_cutoff, between(0.0, 100.0)).unitIs("m")
        .means("0: the walls always push; > 0: not when the clearance is beyond this, told in constant "
               "time (the exact search costs more the farther the walls). 1.5 m drops at most "
               "25 exp(-1.2 / 0.08) = 8e-6 m/s^2 with the default wall_strength and wall_range")
        .from(FieldSource::Lookout);
    l.number("step_time", &P::step_time, between(0.0, 10.0)).unitIs("s")
        .means("Delta t of Helbing and Molnar's elliptical potential, here on the relative velocity; 0: circular")
        .from(FieldSource::Literature, "Johansson et al. (2007)");
    l.number("evasion", &P::evasion, between(0.0, 10.0))
        .means("sideways share of a disc's repulsion, to pass it on the right: breaks the head-on standstill of "
               "the pure model")
        .from(FieldSource::Lookout, "not in Helbing and Molnar (1995)");
    l.number("max_speed_factor", &P::max_speed_factor, sim::between(1.0, 3.0))
        .means("the speed never exceeds this times the preferred speed (below 1 the human could never walk "
               "its own speed)")
        .from(FieldSource::Literature, kSocialForceSources);
    return l;
  }();
  return list;
}

const sim::FieldListOf<HumanConfig>& humanReactionFields() {
  using H = HumanConfig;
  static const sim::FieldListOf<H> list = [] {
    sim::FieldListOf<H> l("How a human reacts: whether it sees the robot (field of view and line of sight), and "
                          "the social force that moves it.");
    l.angle("field_of_view_deg", &H::field_of_view, sim::aboveUpTo(0.0, 360.0)).unitIs("deg")
        .means("full angle, centred on the human's heading: the robot is seen inside it (with a line of sight)");
    l.number("sight_range", &H::sight_range, sim::aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the robot is seen only this close, centre to centre");
    l.fieldsOf(&H::social, socialForceFields());
    return l;
  }();
  return list;
}

const sim::FieldListOf<HumanConfig>& humanFields() {
  using sim::FieldSource;
  using H = HumanConfig;
  static const sim::FieldListOf<H> list = [] {
    sim::FieldListOf<H> l("A scripted human: a disc that walks a route of waypoints at a preferred speed, starts "
                          "on a trigger and reacts to the robot once it sees it.");
    l.text("name", &H::name).means("unique among the humans; default h<index>");
    l.point("start", &H::start).unitIs("m")
        .means("where the disc's centre starts (required, unless the human has a track: where it starts playing)");
    l.number("radius", &H::radius, sim::between(0.05, 2.0)).unitIs("m")
        .means("the disc, in the physics and for every sensor (at least ten times Box2D's 0.5 cm linear slop)")
        .from(FieldSource::Paper, "0.3 m");
    l.number("speed", &H::preferred_speed, sim::between(0.0, 5.0)).unitIs("m/s")
        .means("the preferred walking speed; 0: the human stands")
        .from(FieldSource::Paper, "1.3 m/s");
    l.boolean("loop", &H::loop).means("after the last waypoint, back to the first (needs two waypoints)");
    l.block("reaction", humanReactionFields());
    return l;
  }();
  return list;
}

}  // namespace lookout::agents
