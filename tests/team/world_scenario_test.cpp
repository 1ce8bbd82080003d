// Team map sharing on the simulated world (issue 3) with two robots' MappingStages (the deployed
// pipeline, services/pipeline) in one process: robot B sees a box that a wall hides from robot A;
// B's share, sent at the share rate through encoder, the ShareExchange (the team_share topic in one
// process), decoder and fusion, puts it into A's OccupancyGridMap (thesis 8.1: "regions a robot
// cannot see are covered by its teammates"). The heads are scripted; the gaze plays no part.
#include <gtest/gtest.h>

#include "eval/world_pipeline.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace team {
namespace {

// A at (−2, 0) looks along +x at a 0.5 m high wall 0.9 m ahead; the box behind it at (0, 0)
// is out of A's sight. B at (0, 1.8) looks down at the box from the side.
constexpr const char* kScenario = R"(
name: team-hidden-box
seed: 3
camera: idealised   # the idealised camera this was worked out for (issue 15)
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
  pipeline::MappingStage mappingA(pipeline::MappingStageParameters{}, {1, 1});
  pipeline::MappingStage mappingB(pipeline::MappingStageParameters{}, {1, 2});
  const grid::GridMapBase& geometry = mappingA.obstacleMap();
  pipeline::ShareExchange exchange(2);

  std::size_t sent = 0;
  grid::ObstacleGridMap lastShared = mappingB.obstacleMap();  // B's map as it was last sent
  for (int step = 0; step < 90; ++step) {                     // 3 s at 30 Hz
    sim.step();
    const pipeline::MappingOutputs outA =
        mappingA.step(eval::mappingInputsOf(sim.frame(a), exchange.inbox(0)));
    const pipeline::MappingOutputs outB =
        mappingB.step(eval::mappingInputsOf(sim.frame(b), exchange.inbox(1)));
    for (const pipeline::Rejection& r : outA.rejections) {
      EXPECT_EQ(r.reason, "team_share_unreliable_sender") << r.detail;
    }
    if (outA.share != nullptr) {
      exchange.send(0, *outA.share);
    }
    if (outB.share != nullptr) {
      exchange.send(1, *outB.share);
      lastShared = mappingB.obstacleMap();
      ++sent;
    }
  }
  EXPECT_GE(sent, 5U);  // 2 Hz for 3 s
  EXPECT_LT(mappingB.shareBytesPerSecond(sim.time()), TeamParameters{}.bandwidthBudget);
  // A fuses B's shares at its next frame: all but the last one sent.
  EXPECT_GE(mappingA.sharesFused(), sent - 1);
  const grid::OccupancyGridMap& occupancyA = mappingA.composeOccupancyMap();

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
    shown += occupancyA.cell(c).isOccupied() ? 1 : 0;
  }
  EXPECT_EQ(shown, static_cast<int>(face.size()));
}

}  // namespace
}  // namespace team
