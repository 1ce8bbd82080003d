// Simulated robot-frames per second (issue 3): the team scenario, three perceiving robots with
// 60 scanlines each plus three scripted opponents, stepped at 30 Hz with moving heads.
#include <benchmark/benchmark.h>

#include <cmath>

#include "world/world.hpp"

namespace {

void teamScenario(benchmark::State& state) {
  world::Scenario scenario =
      world::loadScenario(std::filesystem::path(GRIDGAZE_SCENARIO_DIR) / "team.yaml");
  scenario.parameters.obstaclePerceptor.scanlineCount = static_cast<int>(state.range(0));
  world::World w(scenario);
  std::size_t perceiving = 0;
  for (std::size_t r = 0; r < w.robotCount(); ++r) {
    perceiving += w.robot(r).perceive ? 1 : 0;
  }
  std::int64_t frames = 0;
  for (auto _ : state) {
    // A head that keeps moving, as under gaze control.
    const double t = w.time();
    for (std::size_t r = 0; r < w.robotCount(); ++r) {
      w.setGazeCommand(r, world::GazeCommand::headAngles(
                              1.2 * std::sin(1.3 * t + static_cast<double>(r)), 0.45));
    }
    w.step();
    benchmark::DoNotOptimize(w.frame(0).camera.scanlines.data());
    frames += static_cast<std::int64_t>(perceiving);
  }
  state.counters["robot_frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(perceiving);
}
BENCHMARK(teamScenario)->Arg(60)->Arg(120)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
