// Field lists: one declaration of a struct's fields gives the validator, the
// YAML text and the reference rows.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/field_text.hpp"

namespace lookout::sim {
namespace {

enum class Colour { Red, Green };

const NameTable<Colour>& colourNames() {
  static const NameTable<Colour> table = {{Colour::Red, "red"}, {Colour::Green, "green"}};
  return table;
}

struct Inner {
  double gain = 0.5;
};

struct Probe {
  double speed = 1.25;
  double fov = kPi / 2.0;  // 90 degrees
  int count = 3;
  bool on = true;
  Colour colour = Colour::Green;
  std::optional<double> noise;
  Pose2 mount{1.0, -2.0, 0.5};
  double limit = std::numeric_limits<double>::infinity();
  Inner inner;
  double low = 1.0;
  double high = 2.0;
};

const FieldListOf<Inner>& innerFields() {
  static const FieldListOf<Inner> list = [] {
    FieldListOf<Inner> l("An inner block.");
    l.number("gain", &Inner::gain, between(0.0, 1.0)).means("a gain");
    return l;
  }();
  return list;
}

FieldListOf<Probe> probeFields() {
  FieldListOf<Probe> l("A probe.");
  l.number("speed", &Probe::speed, positive()).unitIs("m/s").means("how fast").from(FieldSource::Paper, "Table I");
  l.angle("fov_deg", &Probe::fov, aboveUpTo(0.0, 360.0)).unitIs("deg");
  l.integer("count", &Probe::count, between(1, 10));
  l.boolean("on", &Probe::on);
  l.choice("colour", &Probe::colour, colourNames()).means("a | pipe");
  l.optionalNumber("noise", &Probe::noise, between(0.0, 1.0));
  l.pose("mount", &Probe::mount, true);
  l.number("limit", &Probe::limit, upToInfinity(0.0));
  l.block("inner", &Probe::inner, innerFields());
  l.number("low", &Probe::low, nonNegative());
  l.number("high", &Probe::high, nonNegative());
  l.relation("low", "must not exceed high", [](const Probe& p) { return p.low <= p.high; });
  return l;
}

TEST(Range, TextAndRuleSayTheInterval) {
  EXPECT_EQ(positive().text(), "> 0");
  EXPECT_EQ(positive().rule(), "must be greater than 0");
  EXPECT_EQ(nonNegative().rule(), "must not be negative");
  EXPECT_EQ(between(0.5, 100).rule(), "must be between 0.5 and 100");
  EXPECT_EQ(aboveUpTo(0, 360).text(), "in (0, 360]");
  EXPECT_EQ(atLeast(3).text(), ">= 3");
  EXPECT_EQ(upToInfinity(0).text(), "in (0, inf]");
  // Infinity only where the interval closes on it; NaN never.
  EXPECT_TRUE(upToInfinity(0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(positive().contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(nonNegative().contains(std::nan("")));
  EXPECT_FALSE(positive().contains(0.0));
  EXPECT_TRUE(nonNegative().contains(0.0));
}

TEST(FieldList, TheDefaultsPassAndEachBrokenRuleNamesItsField) {
  const FieldListOf<Probe> list = probeFields();
  Probe probe;
  EXPECT_NO_THROW(checkFields(list, probe));

  auto fieldOf = [&](const Probe& p) {
    try {
      checkFields(list, p, "probe.");
    } catch (const ConfigError& e) {
      return e.field() + ": " + e.rule();
    }
    return std::string("ok");
  };
  Probe p = probe;
  p.speed = 0.0;
  EXPECT_EQ(fieldOf(p), "probe.speed: must be greater than 0, got 0");
  p = probe;
  p.count = 11;
  EXPECT_EQ(fieldOf(p), "probe.count: must be between 1 and 10, got 11");
  p = probe;
  p.fov = 2.0 * kPi;  // 360 degrees, the closed end, reached through radians
  EXPECT_EQ(fieldOf(p), "ok");
  p.fov = 0.0;
  EXPECT_EQ(fieldOf(p), "probe.fov_deg: must be in (0, 360] (degrees), got 0");
  p = probe;
  p.noise = 1.5;
  EXPECT_EQ(fieldOf(p), "probe.noise: must be between 0 and 1, got 1.5");
  p = probe;
  p.mount.yaw = std::nan("");
  EXPECT_EQ(fieldOf(p), "probe.mount: must be a finite pose");
  p = probe;
  p.inner.gain = 2.0;
  EXPECT_EQ(fieldOf(p), "probe.inner.gain: must be between 0 and 1, got 2");
  p = probe;
  p.low = 3.0;  // high is 2
  EXPECT_EQ(fieldOf(p), "probe.low: must not exceed high");
}

TEST(FieldList, YamlTextIsShortestAndNested) {
  const FieldListOf<Probe> list = probeFields();
  Probe probe;
  probe.speed = 0.1 + 0.2;  // 0.30000000000000004: the shortest text that reads back is all 17 digits
  // fov: pi / 2 rad is 90 degrees, written with twelve digits as "90".
  EXPECT_EQ(writeFieldsYaml(list, &probe),
            "speed: 0.30000000000000004\n"
            "fov_deg: 90\n"
            "count: 3\n"
            "on: true\n"
            "colour: green\n"
            "mount: [1, -2, 0.5]\n"
            "limit: .inf\n"
            "inner:\n"
            "  gain: 0.5\n"
            "low: 1\n"
            "high: 2\n");
  probe.noise = 0.25;  // an optional field appears once set
  EXPECT_NE(writeFieldsYaml(list, &probe).find("noise: 0.25\n"), std::string::npos);
}

TEST(FieldList, ReferenceRowsCarryDefaultRuleUnitSourceAndMeaning) {
  const FieldListOf<Probe> list = probeFields();
  const std::string rows = writeFieldsReference(list, "probe.");
  EXPECT_NE(rows.find("| `probe.speed` | number | 1.25 | > 0 | m/s | paper: Table I | how fast |\n"), std::string::npos)
      << rows;
  EXPECT_NE(rows.find("| `probe.colour` | choice | green | one of: red, green |  | Lookout | a \\| pipe |\n"),
            std::string::npos)
      << rows;
  EXPECT_NE(rows.find("| `probe.inner.gain` | number | 0.5 | in [0, 1] |"), std::string::npos) << rows;
  EXPECT_NE(rows.find("| `probe.noise` | number, optional | unset |"), std::string::npos) << rows;
  EXPECT_NE(rows.find("| `probe.count` | integer | 3 | whole number in [1, 10] |"), std::string::npos) << rows;
}

TEST(FieldList, ACopiedListIsIndependent) {
  // A test may change a rule in a copy; the original keeps its own.
  const FieldListOf<Probe> original = probeFields();
  FieldListOf<Probe> copy = original;
  copy.find("count")->range = between(5, 10);
  Probe probe;  // count 3
  EXPECT_NO_THROW(checkFields(original, probe));
  EXPECT_THROW(checkFields(copy, probe), ConfigError);
}

// A segment, and the flow text of a list with a block.
struct Gate {
  Segment line{Vec2(0.0, 0.0), Vec2(1.5, 0.0)};
  std::optional<double> noise;
  Inner inner;
};

FieldListOf<Gate> gateFields() {
  FieldListOf<Gate> l("A gate.");
  l.segment("line", &Gate::line).unitIs("m");
  l.optionalNumber("noise", &Gate::noise, between(0.0, 1.0));
  l.block("inner", &Gate::inner, innerFields());
  return l;
}

TEST(FieldList, ASegmentIsTwoFiniteDifferentEnds) {
  const FieldListOf<Gate> list = gateFields();
  Gate gate;
  EXPECT_NO_THROW(checkFields(list, gate));
  auto ruleOf = [&](const Gate& g) {
    try {
      checkFields(list, g, "gate.");
    } catch (const ConfigError& e) {
      return e.field() + ": " + e.rule();
    }
    return std::string("ok");
  };
  Gate g = gate;
  g.line.b = g.line.a;
  EXPECT_EQ(ruleOf(g), "gate.line: the line needs two different end points");
  g.line.b.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ruleOf(g), "gate.line: must be a line of two finite points");

  EXPECT_EQ(writeFieldsYaml(list, &gate), "line: [[0, 0], [1.5, 0]]\ninner:\n  gain: 0.5\n");
  // On one line: the unset optional left out, the block as a nested mapping.
  EXPECT_EQ(writeFieldsFlow(list, &gate), "{line: [[0, 0], [1.5, 0]], inner: {gain: 0.5}}");
  const std::string rows = writeFieldsReference(list, "gate.");
  EXPECT_NE(rows.find("| `gate.line` | segment | [[0, 0], [1.5, 0]] | [[x1, y1], [x2, y2]], two different ends | m |"),
            std::string::npos)
      << rows;
}

}  // namespace
}  // namespace lookout::sim
