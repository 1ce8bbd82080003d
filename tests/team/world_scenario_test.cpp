// Team map sharing on the simulated world (issue 3) with two mapping pipelines (issue 4) in one
// process: robot B sees a box that a wall hides from robot A; B's share, sent at the share rate
// through encoder, decoder and fusion, puts it into A's OccupancyGridMap (thesis 8.1: "regions
// a robot cannot see are covered by its teammates"). The DDS transport is the services' job.
#include <gtest/gtest.h>

#include "grid/obstacle_map_modeling.hpp"
#include "team/bandwidth.hpp"
#include "team/team_fusion.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace team {
namespace {

// A at (−2, 0) looks along +x at a 0.5 m high wall 0.9 m ahead; the box behind it at (0, 0)
// is out of A's sight. B at (0, 1.8) looks down at the box from the side.
constexpr const char* kScenario = R"(
name: team-hidden-box
seed: 3
objects:
  - {type: box, name: wall, position: [-1100, 0], size: [200, 900], height: 500}
  - {type: box, name: hidden, position: [0, 0], size: [300, 300], height: 300}
robots:
  - {name: a, team: 1, id: 1, pose: [-2000, 0, 0], motion: {type: standing}}
  - {name: b, team: 1, id: 2, pose: [0, 1800, -1.5708], motion: {type: standing}}
)";

TEST(TeamOnSimulatedWorld, BoxHiddenFromASeenByBEndsUpInAsOccupancyMap) {
  world::World sim(world::parseScenario(kScenario));
  const std::size_t a = *sim.findRobot("a");
  const std::size_t b = *sim.findRobot("b");
  sim.setGazeCommand(a, world::GazeCommand::worldPoint({-0.3, 0.0}));
  sim.setGazeCommand(b, world::GazeCommand::worldPoint({0.0, 0.3}));
  grid::ObstacleMapModeling mappingA(sim.field(), sim.camera());
  grid::ObstacleMapModeling mappingB(sim.field(), sim.camera());
  const grid::GridMapBase& geometry = mappingA.obstacleMap();

  const TeamParameters parameters;
  FusionSettings settings = FusionSettings::from(parameters, mappingA.parameters(), 1, 2);
  settings.robot = 1;
  TeamFusion fusionA(settings, geometry);
  ShareEncoder encoderB;
  BandwidthController bandwidthB(BandwidthSettings::from(parameters), mappingB.obstacleMap());

  std::size_t sent = 0;
  grid::ObstacleGridMap lastShared = mappingB.obstacleMap();  // B's map as it was last sent
  for (int step = 0; step < 90; ++step) {                     // 3 s at 30 Hz
    sim.step();
    for (const auto& [robot, mapping] : {std::pair{a, &mappingA}, std::pair{b, &mappingB}}) {
      const world::RobotFrame& f = sim.frame(robot);
      if (f.perceived) {
        mapping->update(f.camera, f.state);
      } else {
        mapping->update(f.state);
      }
    }
    // B shares at the rate its bandwidth plan allows; A fuses what arrives and recomposes.
    const world::RobotFrame& fb = sim.frame(b);
    if (bandwidthB.due(sim.time())) {
      ShareSender sender;
      sender.team = 1;
      sender.robot = 2;
      sender.sourceTime = fb.state.time;
      sender.pose = fb.state.pose;
      sender.localizationReliability = fb.state.localizationReliability;
      const SharePlan plan = bandwidthB.plan();
      const TeamShare share = encoderB.encode(mappingB.obstacleMap(), plan.factor, sender);
      lastShared = mappingB.obstacleMap();
      bandwidthB.recordSent(sim.time(), plan.factor, share.wireSize());
      const FusionResult r = fusionA.receive(share, sim.time(), mappingA.dynamicObjects());
      EXPECT_TRUE(r.reason == RejectReason::None || r.reason == RejectReason::UnreliableSender)
          << toString(r.reason) << ": " << r.detail;
      ++sent;
    }
    fusionA.refresh(sim.time(), mappingA.dynamicObjects());
    mappingA.composeOccupancyMap();
  }
  EXPECT_GE(sent, 5U);  // 2 Hz for 3 s
  EXPECT_LT(bandwidthB.bytesPerSecond(sim.time()), parameters.bandwidthBudget);

  // Cells of the hidden box's face that B saw occupied in its last share and A does not know.
  std::vector<grid::CellIndex> face;
  for (int y = 0; y < geometry.sizeY(); ++y) {
    for (int x = 0; x < geometry.sizeX(); ++x) {
      const Eigen::Vector2d c = geometry.cellCentreToWorld({x, y});
      if (c.cwiseAbs().maxCoeff() < 0.3 && lastShared.cell(x, y).isOccupied() &&
          !mappingA.obstacleMap().cell(x, y).isOccupied()) {
        face.emplace_back(x, y);
      }
    }
  }
  ASSERT_GE(face.size(), 3U) << "B must see the box that A cannot";
  int shown = 0;
  for (const grid::CellIndex& c : face) {
    shown += mappingA.occupancyMap().cell(c).isOccupied() ? 1 : 0;
  }
  EXPECT_EQ(shown, static_cast<int>(face.size()));
}

}  // namespace
}  // namespace team
