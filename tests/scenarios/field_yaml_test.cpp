// The reader generated from a field list: the same list's rule is what the
// reader, the validator and the reference say, and what the writer writes
// reads back to the same values.

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "lookout/planner/band/teb_config.hpp"
#include "lookout/scenarios/field_yaml.hpp"
#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/field_text.hpp"

namespace lookout::scenarios {
namespace {

using planner::BandConfig;

const sim::FieldListOf<BandConfig>& bandList() {
  return static_cast<const sim::FieldListOf<BandConfig>&>(*planner::tebConfigFields().find("band")->block);
}

// The reader's error for `text` read as the band block, or "ok".
std::string readError(const sim::FieldListOf<BandConfig>& list, const std::string& text, BandConfig& band) {
  try {
    readBlock(YAML::Load(text), "band.yaml", "planner.teb.band", list, band);
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "ok";
}

TEST(FieldYaml, OneRuleChangedInTheListChangesTheReaderTheValidatorAndTheReference) {
  // min_poses is "whole number in [3, 1000]" in the band's list. A copy of
  // the list with the rule raised to [5, 1000], and nothing else changed:
  sim::FieldListOf<BandConfig> raised = bandList();
  raised.find("min_poses")->range = sim::between(5, 1000);

  // The reader: 4 passes the list as it is, not the raised one, which
  // reports the file, the line (the key is on line 2) and the dotted key.
  BandConfig band;
  EXPECT_EQ(readError(bandList(), "dt_ref: 0.3\nmin_poses: 4\n", band), "ok");
  EXPECT_EQ(band.min_poses, 4);
  BandConfig other;
  EXPECT_EQ(readError(raised, "dt_ref: 0.3\nmin_poses: 4\n", other),
            "band.yaml:2: planner.teb.band.min_poses: must be between 5 and 1000, got 4");

  // The validator, on a struct built in code.
  EXPECT_NO_THROW(sim::checkFields(bandList(), band));
  EXPECT_THROW(sim::checkFields(raised, band), sim::ConfigError);

  // The reference.
  EXPECT_NE(sim::writeFieldsReference(bandList(), "").find("| `min_poses` | integer | 3 | whole number in [3, 1000] |"),
            std::string::npos);
  EXPECT_NE(sim::writeFieldsReference(raised, "").find("| `min_poses` | integer | 3 | whole number in [5, 1000] |"),
            std::string::npos);

  // --set goes through the same reader: the scenario's list says [3, 1000].
  testing::TempDir dir;
  const std::string file = dir.write("room.yaml", testing::validScenario());
  EXPECT_EQ(loadScenario(file, {{"planner.teb.band.min_poses", "4", "--set", 0}}).planner.params.teb.band.min_poses,
            4);
  try {
    loadScenario(file, {{"planner.teb.band.min_poses", "2", "--set", 0}});
    ADD_FAILURE() << "min_poses 2 accepted";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), "planner.teb.band.min_poses");
    EXPECT_NE(e.rule().find("must be between 3 and 1000, got 2"), std::string::npos) << e.what();
  }
}

TEST(FieldYaml, ARelationIsReportedAtItsKeysLineOrTheBlocksLine) {
  // dt_min < dt_ref - dt_hysteresis: with dt_ref 0.3 and dt_hysteresis 0.1,
  // dt_min 0.25 breaks it. Written in the block, the error is at dt_min's
  // line (3); when only dt_ref makes it fail (dt_ref 0.12: 0.12 - 0.1 = 0.02
  // = dt_min, not less), at the block's first line.
  BandConfig band;
  EXPECT_EQ(readError(bandList(), "dt_ref: 0.3\ndt_hysteresis: 0.1\ndt_min: 0.25\n", band),
            "band.yaml:3: planner.teb.band.dt_min: must be less than dt_ref - dt_hysteresis");
  BandConfig other;
  EXPECT_EQ(readError(bandList(), "dt_ref: 0.12\n", other),
            "band.yaml:1: planner.teb.band.dt_min: must be less than dt_ref - dt_hysteresis");
}

TEST(FieldYaml, WhatTheWriterWritesReadsBackToTheSameValues) {
  // Every TEB key, some off their defaults: 0.1 + 0.2 needs 17 digits,
  // 270 degrees goes through radians and back, a choice and a whole number.
  planner::TebConfig config;
  config.band.lookahead = 0.1 + 0.2;
  config.visibility.fov = 270.0 * sim::kPi / 180.0;
  config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  config.optimizer.max_evaluations = 77;
  const std::string text = sim::writeFieldsYaml(planner::tebConfigFields(), &config);
  planner::TebConfig read;
  readBlock(YAML::Load(text), "teb.yaml", "planner.teb", planner::tebConfigFields(), read);
  EXPECT_EQ(read.band.lookahead, config.band.lookahead);
  EXPECT_EQ(read.visibility.fov, config.visibility.fov);
  EXPECT_EQ(read.invisible_human.formulation, planner::InvisibleHumanFormulation::Stopping);
  EXPECT_EQ(read.optimizer.max_evaluations, 77);
  EXPECT_EQ(sim::writeFieldsYaml(planner::tebConfigFields(), &read), text);
}

}  // namespace
}  // namespace lookout::scenarios
