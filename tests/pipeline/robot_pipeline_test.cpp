// The chain on the simulated world: RobotPipeline::step is MappingStage::step, then
// GazeStage::step on gazeInputsOf(its outputs), nothing more; and the team in one process
// (PipelineTeam with ShareExchange) sees its teammates through their shares.
#include "pipeline/robot_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>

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

// services-test.yaml: every robot stands 1.3-1.5 m behind a pole of its own while its gaze
// explores, the head sweeping at up to 4 rad/s. The pole is in the robot's OccupancyGridMap
// (within 2 cells of its centre) in 52, 43 and 40 % of the compositions of the first 30 s for
// robots 1-3; with the thesis' full-count beams (free-beam-lateral-scaling off) in 17, 15 and
// 15 %, the beams of images turned by the pan clearing it while its own percepts were refused
// as uncertain. (Scaling a whole beam by the factor at its end reached 68-92 %, but left a
// smeared cell in figure 7.2's map.)
double ownPolePresence(bool lateralScaling, int robot) {
  // (The presence bounds were measured on the world's idealised camera, issue 15.)
  world::Scenario scenario = world::loadScenario(kScenarios + "/services-test.yaml");
  scenario.parameters.camera = world::CameraParameters::idealised();
  world::World w(scenario);
  MappingStageParameters mapping;
  mapping.mapping.freeBeamLateralScaling = lateralScaling;
  eval::PipelineTeam team(w, 1, mapping, GazeStageParameters{});
  Eigen::Vector2d pole = Eigen::Vector2d::Zero();
  for (const auto& object : w.objects()) {
    if (object.name == "pole-" + std::to_string(robot)) {
      pole = object.footprint.centre;
    }
  }
  std::size_t member = team.size();
  for (std::size_t k = 0; k < team.size(); ++k) {
    member = team.pipeline(k).identity().robot == robot ? k : member;
  }
  EXPECT_LT(member, team.size());
  int compositions = 0;
  int present = 0;
  while (w.time() < 30.0 && member < team.size()) {
    w.step();
    team.step(w);
    const grid::OccupancyGridMap* map = team.last(member).mapping.occupancyMap;
    if (map == nullptr) {
      continue;
    }
    float best = 0.0F;
    const grid::CellIndex c0 = map->worldToCell(pole);
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const grid::CellIndex c = c0 + grid::CellIndex(dx, dy);
        best = map->contains(c) ? std::max(best, map->cell(c).getValue()) : best;
      }
    }
    ++compositions;
    present += best > grid::kOccupiedThreshold ? 1 : 0;
  }
  return compositions > 0 ? static_cast<double>(present) / compositions : 0.0;
}

TEST(PipelineTeam, EveryRobotKeepsItsOwnPoleInItsMapWhileItsGazeExplores) {
  for (int robot = 1; robot <= 3; ++robot) {
    const double presence = ownPolePresence(true, robot);
    std::cout << "robot " << robot << ": own pole in " << 100.0 * presence
              << " % of compositions\n";
    EXPECT_GT(presence, 0.3) << "robot " << robot;
  }
}

}  // namespace
}  // namespace pipeline
