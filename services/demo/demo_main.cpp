// gridgaze-demo: the smallest end-to-end run of the deployed pipeline in one process. A scenario
// of the simulated world (default config/scenarios/team.yaml) is played for a few seconds; every
// perceiving robot of team 1 runs its MappingStage and GazeStage, chained exactly as the services
// chain them (pipeline::RobotPipeline, shares through pipeline::ShareExchange, eval::PipelineTeam),
// and each robot's OccupancyGridMap (6.2: its ObstacleGridMap, the teammates' shares, the static
// objects) is written as a PNG with the robots' true poses. services/run-team runs the same
// stages as separate DDS services.
//   gridgaze-demo [--out DIR] [--scenario FILE] [--seconds S]
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "eval/world_pipeline.hpp"
#include "grid/map_rendering.hpp"
#include "service/command_line.hpp"
#include "world/scenario.hpp"

namespace {

namespace service = gridgaze::service;

struct Arguments {
  std::string out = "out/demo";
  std::string scenario = std::string(GRIDGAZE_SCENARIO_DIR) + "/team.yaml";
  double seconds = 10.0;
};

Arguments parse(int argc, char** argv) {
  service::CommandLineSpec spec;
  spec.program = "gridgaze-demo";
  spec.flags = {{"out", true, "where the PNGs go (default out/demo)"},
                {"scenario", true, "scenario YAML (default config/scenarios/team.yaml)"},
                {"seconds", true, "simulated seconds, up to 3600 (default 10)"}};
  const service::Arguments arguments = service::parseCommandLine(argc, argv, spec);
  Arguments a;
  a.out = arguments.value("out").value_or(a.out);
  a.scenario = arguments.value("scenario").value_or(a.scenario);
  a.seconds = arguments.number("seconds", a.seconds, 0.1, 3600.0);
  return a;
}

int run(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  std::filesystem::create_directories(args.out);
  world::World w(world::loadScenario(args.scenario));
  eval::PipelineTeam team(w, 1, pipeline::MappingStageParameters{},
                          pipeline::GazeStageParameters{});
  while (w.time() < args.seconds) {
    w.step();
    team.step(w);
  }
  int total = 0;
  for (std::size_t k = 0; k < team.size(); ++k) {
    pipeline::MappingStage& mapping = team.pipeline(k).mapping();
    int occupied = 0;
    for (const auto& cell : mapping.obstacleMap().cells()) {
      occupied += cell.isOccupied() ? 1 : 0;
    }
    total += occupied;
    grid::MapImage image = grid::renderMap(mapping.composeOccupancyMap());
    grid::drawFieldLines(image, mapping.modeling().field());
    for (std::size_t j = 0; j < team.size(); ++j) {
      grid::drawRobot(image, w.frame(team.worldIndex(j)).truth.pose);
    }
    const int robot = team.pipeline(k).identity().robot;
    grid::drawCaption(image, "robot " + std::to_string(robot) +
                                 " at t = " + std::to_string(w.time()) + " s: OccupancyGridMap");
    const std::string path = args.out + "/robot" + std::to_string(robot) + "-occupancy.png";
    if (!grid::writeImage(image.image(), path)) {
      std::cerr << "gridgaze-demo: could not write " << path << "\n";
      return 1;
    }
    std::cout << "gridgaze-demo: robot " << robot << ": " << occupied
              << " occupied cells of its own, " << mapping.sharesFused()
              << " teammates' shares fused; wrote " << path << "\n";
  }
  return total > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return service::commandLineMain("gridgaze-demo", argc, argv, run);
}
