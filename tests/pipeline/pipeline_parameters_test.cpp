// Every default is stated once (issue "One robot pipeline"): what each stage runs with, loaded
// from the shipped YAML files, equals its built-in defaults key by key, and the option structs the
// stages derive take their values from the parameters structs, not from defaults of their own.
#include "pipeline/pipeline_parameters.hpp"

#include <gtest/gtest.h>

#include "pipeline/gaze_stage.hpp"
#include "pipeline/mapping_stage.hpp"
#include "team/bandwidth.hpp"

namespace pipeline {
namespace {

const std::string kConfig = GRIDGAZE_CONFIG_DIR;

void expectSameTables(const std::vector<grid::ParameterTable*>& running,
                      const std::vector<grid::ParameterTable*>& reference) {
  ASSERT_EQ(running.size(), reference.size());
  for (std::size_t t = 0; t < running.size(); ++t) {
    EXPECT_EQ(running[t]->names(), reference[t]->names());
    for (const std::string& name : reference[t]->names()) {
      EXPECT_EQ(running[t]->valueText(name), reference[t]->valueText(name)) << name;
    }
  }
}

TEST(PipelineParameters, TheMappingStageRunsWithTheShippedYamlAtTheDefaults) {
  MappingStage shipped(
      loadMappingStageParameters(kConfig + "/mapping.yaml", kConfig + "/team.yaml"), {1, 2});
  MappingStage defaults(MappingStageParameters{}, {1, 2});
  expectSameTables(shipped.parameterTables(), defaults.parameterTables());
}

TEST(PipelineParameters, TheGazeStageRunsWithTheShippedYamlAtTheDefaults) {
  GazeStage shipped(loadGazeStageParameters(kConfig + "/gaze.yaml"), {1, 2});
  GazeStage defaults(GazeStageParameters{}, {1, 2});
  expectSameTables(shipped.parameterTables(), defaults.parameterTables());
}

TEST(PipelineParameters, ANonDefaultFileReachesTheRunningStage) {
  // The control for the two tests above: a changed value does show.
  MappingStageParameters p;
  p.mapping.maxAge = 8.0;
  p.team.shareRate = 1.0;
  MappingStage changed(p, {1, 2});
  EXPECT_EQ(changed.parameterTables()[0]->valueText("max-age"), "8000");
  EXPECT_EQ(changed.parameterTables()[1]->valueText("share-rate"), "1");
}

TEST(PipelineParameters, DerivedTeamSettingsHaveNoDefaultsOfTheirOwn) {
  const team::FusionSettings fusion;
  EXPECT_EQ(fusion, team::FusionSettings::from(team::TeamParameters{}, grid::MappingParameters{},
                                               fusion.team, fusion.robot));
  const team::BandwidthSettings bandwidth;
  const team::BandwidthSettings derived = team::BandwidthSettings::from(team::TeamParameters{});
  EXPECT_EQ(bandwidth.budget, derived.budget);
  EXPECT_EQ(bandwidth.maxRate, derived.maxRate);
  EXPECT_EQ(bandwidth.minFactor, derived.minFactor);
  EXPECT_EQ(bandwidth.maxFactor, derived.maxFactor);
}

TEST(PipelineParameters, TheMappingStageDerivesItsFusionFromItsParameters) {
  MappingStageParameters p;
  p.mapping.maxTeammodelAge = 1.5;
  p.mapping.teammateDiameter = 0.3;
  p.team.shareMinReliability = 0.6;
  MappingStage stage(p, {3, 4});
  ASSERT_NE(stage.fusion(), nullptr);
  const team::FusionSettings& s = stage.fusion()->settings();
  EXPECT_EQ(s, team::FusionSettings::from(p.team, p.mapping, 3, 4));
  EXPECT_DOUBLE_EQ(s.maxTeammodelAge, 1.5);
  EXPECT_DOUBLE_EQ(s.teammateDiameter, 0.3);
  EXPECT_DOUBLE_EQ(s.minReliability, 0.6);
  // A live change of a table 6.1 key the fusion depends on rebuilds it at the next step.
  ASSERT_FALSE(stage.parameterTables()[0]->set("max-teammodel-age", 2000.0));
  grid::RobotState robot;
  robot.time = 1.0;
  robot.localizationReliability = 1.0;
  stage.step({robot, nullptr, std::nullopt, {}, {}});
  EXPECT_DOUBLE_EQ(stage.fusion()->settings().maxTeammodelAge, 2.0);
}

TEST(PipelineParameters, WithoutTheTeamTheMappingStageHasNoTeamTable) {
  MappingStageParameters p;
  p.shareWithTeam = false;
  MappingStage stage(p, {1, 1});
  EXPECT_EQ(stage.parameterTables().size(), 1U);
  EXPECT_EQ(stage.fusion(), nullptr);
}

}  // namespace
}  // namespace pipeline
