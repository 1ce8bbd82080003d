// The chain on the simulated world: RobotPipeline::step is MappingStage::step, then
// GazeStage::step on gazeInputsOf(its outputs), nothing more; and the team in one process
// (PipelineTeam with ShareExchange) sees its teammates through their shares.
#include "pipeline/robot_pipeline.hpp"

#include <gtest/gtest.h>

#include "eval/world_pipeline.hpp"
#include "world/scenario.hpp"

namespace pipeline {
namespace {

const std::string kScenarios = GRIDGAZE_SCENARIO_DIR;

TEST(RobotPipeline, IsTheMappingStageThenTheGazeStageOnItsOutputs) {
  const world::Scenario scenario = world::loadScenario(kScenarios + "/experiment-2.yaml");
  world::World a(scenario);
  world::World b(scenario);
  RobotPipeline chained(MappingStageParameters{}, GazeStageParameters{}, {1, 1});
  MappingStage mapping(MappingStageParameters{}, {1, 1});
  GazeStage gaze(GazeStageParameters{}, {1, 1});
  for (int i = 0; i < 90; ++i) {
    a.step();
    b.step();
    const RobotStepOutputs out = chained.step(eval::mappingInputsOf(a.frame(0)));
    RobotStepOutputs byHand;
    byHand.mapping = mapping.step(eval::mappingInputsOf(b.frame(0)));
    const std::optional<GazeInputs> in = gazeInputsOf(byHand.mapping);
    ASSERT_TRUE(in.has_value());
    byHand.gaze = gaze.step(*in);
    ASSERT_TRUE(out.gaze.has_value());
    EXPECT_EQ(out.gaze->head.pan, byHand.gaze->head.pan) << "frame " << i;
    EXPECT_EQ(out.gaze->head.tilt, byHand.gaze->head.tilt) << "frame " << i;
    eval::commandHead(a, 0, out);
    eval::commandHead(b, 0, byHand);
  }
  const auto cellsA = chained.mapping().obstacleMap().cells();
  const auto cellsB = mapping.obstacleMap().cells();
  for (std::size_t i = 0; i < cellsA.size(); ++i) {
    ASSERT_EQ(cellsA[i].getValue(), cellsB[i].getValue()) << "cell " << i;
  }
}

TEST(PipelineTeam, TeammatesSeeEachOtherThroughTheirShares) {
  const world::Scenario scenario = world::loadScenario(kScenarios + "/team.yaml");
  world::World w(scenario);
  eval::PipelineTeam team(w, 1, MappingStageParameters{}, GazeStageParameters{});
  ASSERT_GE(team.size(), 2U);
  for (int i = 0; i < 60; ++i) {  // two seconds: several shares at 2 Hz
    w.step();
    team.step(w);
  }
  for (std::size_t k = 0; k < team.size(); ++k) {
    const MappingStage& m = team.pipeline(k).mapping();
    EXPECT_EQ(m.teammatesAlive(), static_cast<int>(team.size()) - 1) << "robot " << k;
    EXPECT_GE(m.sharesFused(), 2 * (team.size() - 1)) << "robot " << k;
    EXPECT_GT(team.bytesSent(k), 0U);
    // The teammates reach the gaze as objects of the feed.
    int teammates = 0;
    for (const MapObjectState& o : team.last(k).mapping.gaze->objects) {
      teammates += grid::guidKind(o.guid) == grid::MapObjectKind::Teammate ? 1 : 0;
    }
    EXPECT_EQ(teammates, static_cast<int>(team.size()) - 1);
  }
}

}  // namespace
}  // namespace pipeline
