// The evaluation and the services chain the same stages (issue "One robot pipeline"): one scenario
// run through pipeline::RobotPipeline in one process (eval::PipelineTeam, as gridgaze-eval runs
// it) and through the real gridgaze-world, -mapper and -gaze processes on loopback gives the same
// ObstacleGridMaps, cell for cell. The world runs in lockstep (each frame waits for every gaze
// command on the last, as the in-process loop does) and the mappers hand their maps and team
// coverage to the gazes as FLOAT32 (zstd-compressed, exact), so that nothing but the transport
// differs; the shares travel as always (eleven levels), the same bytes in both runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "dds/convert.hpp"
#include "eval/world_pipeline.hpp"
#include "pipeline/pipeline_parameters.hpp"
#include "team_harness.hpp"
#include "world/world.hpp"

namespace gridgaze::test {
namespace {

using namespace std::chrono_literals;
constexpr std::uint32_t kDomain = 68;
constexpr int kRobots = 3;
constexpr double kSeconds = 6.0;

struct InProcess {
  double time = 0.0;                            // of the last frame
  std::map<int, std::vector<float>> obstacles;  // by robot id
};

// The same scenario and shipped parameters as the services get, chained by PipelineTeam.
InProcess runInProcess(const std::filesystem::path& scenario) {
  world::World w(world::loadScenario(scenario));
  const pipeline::MappingStageParameters mapping = pipeline::loadMappingStageParameters(
      (kConfig / "mapping.yaml").string(), (kConfig / "team.yaml").string());
  const pipeline::GazeStageParameters gaze =
      pipeline::loadGazeStageParameters((kConfig / "gaze.yaml").string());
  eval::PipelineTeam team(w, 1, mapping, gaze);
  // As gridgaze-world --seconds: step, publish, stop once the time is reached.
  while (w.time() < kSeconds) {
    w.step();
    team.step(w);
  }
  InProcess result;
  result.time = w.time();
  for (std::size_t k = 0; k < team.size(); ++k) {
    const std::span<const float> values = team.last(k).mapping.obstacleValues;
    result.obstacles[team.pipeline(k).identity().robot].assign(values.begin(), values.end());
  }
  return result;
}

TEST(PipelineEquivalence, TheServicesComputeWhatOneProcessChainingTheStagesComputes) {
  LoopbackTeam team(
      LoopbackTeam::Options{.domain = kDomain, .robots = kRobots, .name = "equivalence"});
  // A frame that waits out the lockstep timeout goes without a command and the runs part; the
  // sanitizer build on a loaded two-core CI machine once took over 2 s (the default) for one
  // frame, so the bound here only catches a service that is gone.
  team.addFlags("world", {"--lockstep", "--lockstep-timeout", "30", "--seconds",
                          std::to_string(kSeconds), "--speed", "4"});
  // Reliable sensor topics: a frame lost on loopback (a loaded sanitizer run lost one) would part
  // the runs and stall the lockstep world.
  team.addFlags("mapper", {"--map-encoding", "float32-zstd", "--lockstep"});
  const InProcess expected = runInProcess(team.scenarioPath());
  ASSERT_EQ(expected.obstacles.size(), static_cast<std::size_t>(kRobots));

  // Mappers and gazes first, and the world once every mapper's share reaches its teammates (a
  // share sent before a teammate matched would reach it late, through transient local): the
  // lockstep world itself starts once every gaze is alive and every mapper reads its percepts, so
  // that no frame is lost to discovery.
  for (int r = 1; r <= kRobots; ++r) {
    team.start("mapper", r);
    team.start("gaze", r);
  }
  Statuses statuses;
  ASSERT_TRUE(team.waitForStatus(statuses, 60s,
                                 [](const Statuses& s) {
                                   for (int r = 1; r <= kRobots; ++r) {
                                     const auto mapper = s.find({r, "mapper"});
                                     if (mapper == s.end() ||
                                         statusExtra(*mapper->second, "share_readers_matched") <
                                             kRobots - 1) {
                                       return false;
                                     }
                                   }
                                   return true;
                                 }))
      << "the mappers never matched each other's shares\n"
      << team.allLogs();
  team.start("world");
  for (int r = 1; r <= kRobots; ++r) {
    std::vector<float> values;
    double time = -1.0;
    ASSERT_TRUE(team.waitForGrid(false, r, 120s,
                                 [&](const gridgaze_Grid& g) {
                                   time = g.source_time;
                                   return std::abs(g.source_time - expected.time) < 1e-9 &&
                                          !dds::gridValues(g, values);
                                 }))
        << "robot " << r << "'s obstacle map of t = " << expected.time
        << " s never came (last: " << time << " s)\n"
        << team.allLogs();
    const std::vector<float>& own = expected.obstacles.at(r);
    ASSERT_EQ(values.size(), own.size());
    // Not a trivial agreement: each robot has mapped a good part of its surroundings.
    const auto known = std::count_if(own.begin(), own.end(), [](float v) { return v != 0.5F; });
    EXPECT_GT(known, 1000) << "robot " << r;
    std::size_t differing = 0;
    double largest = 0.0;
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (values[i] != own[i]) {
        ++differing;
        largest = std::max(largest, static_cast<double>(std::abs(values[i] - own[i])));
      }
    }
    std::cout << "robot " << r << ": " << differing << " of " << own.size()
              << " cells differ between the services and one process (largest " << largest << ")\n";
    EXPECT_EQ(differing, 0U) << "robot " << r << "\n" << team.allLogs();
  }
  team.waitForStatus(statuses, 10s, [](const Statuses& s) { return s.count({0, "world"}) > 0; });
  if (statuses.count({0, "world"}) > 0) {
    const gridgaze_ServiceStatus& world = *statuses.at({0, "world"});
    for (const auto& r : dds::elements(world.rejections)) {
      EXPECT_NE(dds::stringOf(r.reason), "lockstep_timeout") << "a frame went without a command";
    }
  }
  std::string why;
  EXPECT_TRUE(team.stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
