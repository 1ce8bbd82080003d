// Record a team run, replay it offline (issue 21, item 3): gridgaze-record takes a three-robot
// team's traffic (lockstep world, mappers sharing maps, gazes) into a bag; OfflineReplay feeds
// each robot's recorded inputs and teammates' shares into the stages in one process and must
// reproduce every recorded ObstacleGridMap cell and gaze command of the frames it replayed.
//
// What could make the live result depend on timing, and why it does not here:
//   - a frame's percepts, ball and state: the lockstep world sends them reliably and waits for
//     every gaze's command before the next frame, so the mapper sees each frame whole and in
//     order; the bag orders them by the writers' source timestamps, the order they were sent in;
//   - teammates' shares: the stage fuses each at the first frame after its source time
//     (MappingInputs::shares), so only their order relative to the frames matters, which the
//     lockstep fixes and the source timestamps record;
//   - the gaze decides on every feed in lockstep (no burst to skip), on the map as it crossed DDS
//     (uint8-zstd), which the replay reproduces with the same conversion functions.
// Not covered: a live run whose best-effort frames were lost (they are absent from the bag too,
// but the live mapper may have seen a frame the recorder lost, or the reverse).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "bag/bag_file.hpp"
#include "bag/bag_topics.hpp"
#include "bag/offline_replay.hpp"
#include "eval/bag_evaluation.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr std::uint32_t kDomain = 110;
constexpr int kRobots = 3;
constexpr double kSeconds = 3.0;

TEST(RecordReplay, OfflineReplayReproducesTheRecordedMapsAndGazeTargets) {
  LoopbackTeam team(LoopbackTeam::Options{.domain = kDomain, .robots = kRobots, .name = "bag"});
  const fs::path bagDir =
      fs::temp_directory_path() / ("gridgaze-bag-run-" + std::to_string(::getpid()));
  fs::remove_all(bagDir);
  team.addFlags("world", {"--lockstep", "--lockstep-timeout", "30", "--seconds",
                          std::to_string(kSeconds), "--speed", "4"});
  team.addFlags("mapper", {"--lockstep"});
  const fs::path recorderLogPath =
      fs::temp_directory_path() / ("gridgaze-bag-record-" + std::to_string(::getpid()) + ".log");
  ChildProcess recorder("record",
                        {(kBin / "gridgaze-record").string(), "--domain", std::to_string(kDomain),
                         "--team", "1", "--out", bagDir.string()},
                        recorderLogPath.string());
  for (int r = 1; r <= kRobots; ++r) {
    team.start("mapper", r);
    team.start("gaze", r);
  }
  Statuses statuses;
  ASSERT_TRUE(team.waitForStatus(statuses, 60s, [](const Statuses& s) {
    for (int r = 1; r <= kRobots; ++r) {
      const auto mapper = s.find({r, "mapper"});
      if (mapper == s.end() ||
          statusExtra(*mapper->second, "share_readers_matched") < kRobots - 1) {
        return false;
      }
    }
    return true;
  })) << team.allLogs();
  // The world's first frame a few seconds ahead: its writers exist from its start, so the
  // recorder has matched them before the first frame is sent (a frame the mappers get and the
  // recorder misses would part the runs for good).
  const double startAt =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() +
      3.0;
  team.addFlags("world", {"--start-at", std::to_string(startAt)});
  ChildProcess& world = team.start("world");
  // The world stops by itself after kSeconds of simulated time.
  const auto deadline = std::chrono::steady_clock::now() + 90s;
  while (world.running() && std::chrono::steady_clock::now() < deadline) {
    team.waitForStatus(statuses, 200ms, [](const Statuses&) { return false; });
  }
  ASSERT_FALSE(world.running()) << "the world did not finish its " << kSeconds << " s\n"
                                << team.allLogs();
  // The last frame's outputs reach the recorder within a status period or so; the mappers and
  // gazes are still up, so wait for the recorder to have the last gaze commands: bounded by the
  // status of each gaze reporting the world's last source time.
  team.waitForStatus(statuses, 10s, [](const Statuses& s) {
    for (int r = 1; r <= kRobots; ++r) {
      const auto gaze = s.find({r, "gaze"});
      if (gaze == s.end() || gaze->second->source_time < kSeconds - 0.05) {
        return false;
      }
    }
    return true;
  });
  const auto recorded = recorder.stop(SIGTERM, 20s);
  const std::string recorderLog = recorder.log();
  ASSERT_TRUE(recorded && *recorded == 0) << recorderLog;
  std::cout << recorderLog;
  std::string why;
  EXPECT_TRUE(team.stopAll(&why)) << why;

  bag::BagReader reader(bagDir);
  for (int r = 1; r <= kRobots; ++r) {
    bag::OfflineReplay replay({.team = 1,
                               .robot = static_cast<std::uint16_t>(r),
                               .teamSharing = true,
                               .onlyRecordedFrames = true,
                               .mappingYaml = (kConfig / "mapping.yaml").string(),
                               .teamYaml = (kConfig / "team.yaml").string(),
                               .gazeYaml = (kConfig / "gaze.yaml").string(),
                               .overrides = {}});
    const bag::OfflineReplayReport report = replay.run(reader);
    std::cout << "robot " << r << ": " << report.frames << " frames, " << report.shares
              << " shares, " << report.mapsCompared << " maps compared (" << report.mapsDiffering
              << " differ, " << report.cellsDiffering << " cells), " << report.mapsUnmatched
              << " unmatched, " << report.commandsCompared << " commands compared ("
              << report.commandsDiffering << " differ), " << report.recordedSeconds
              << " s replayed in " << report.wallSeconds << " s\n";
    for (const std::string& p : report.problems) {
      std::cout << "  " << p << "\n";
    }
    EXPECT_TRUE(report.foreignTopics.empty());
    EXPECT_EQ(report.undecodable + report.invalid, 0U);
    // 3 s at 30 Hz: 90 frames; not a trivial comparison.
    EXPECT_GE(report.frames, 80U) << recorderLog;
    EXPECT_GE(report.mapsCompared, 60U);
    EXPECT_GE(report.commandsCompared, 60U);
    EXPECT_GT(report.shares, 0U) << "robot " << r << " fused no teammate's share";
    EXPECT_EQ(report.mapsUnmatched, 0U) << "maps recorded of frames whose inputs were not";
    EXPECT_EQ(report.mapsDiffering, 0U) << "first at " << report.firstDifference.value_or(-1);
    EXPECT_EQ(report.commandsDiffering, 0U) << "first at " << report.firstDifference.value_or(-1);
  }

  // gridgaze-eval --bag on the same recording (issue 21 item 4): per robot the runtime, the
  // staring measure, the shares and the map statistics, and a replay that reproduced the run.
  const fs::path evalDir = bagDir.string() + "-eval";
  const eval::Report evaluated =
      eval::evaluateBag({.bag = bagDir,
                         .out = evalDir,
                         .mappingYaml = (kConfig / "mapping.yaml").string(),
                         .teamYaml = (kConfig / "team.yaml").string(),
                         .gazeYaml = (kConfig / "gaze.yaml").string(),
                         .commandLine = "record_replay_test",
                         .progress = &std::cout});
  EXPECT_TRUE(fs::exists(evalDir / "report.md"));
  EXPECT_TRUE(fs::exists(evalDir / "report.json"));
  for (int r = 1; r <= kRobots; ++r) {
    const std::string p = "bag.team1.robot" + std::to_string(r) + ".";
    EXPECT_GE(evaluated.mean(p + "frames"), 80.0);
    EXPECT_NEAR(evaluated.mean(p + "recorded_seconds"), kSeconds, 0.2);
    EXPECT_GT(evaluated.mean(p + "mapping_ms"), 0.0);
    EXPECT_GT(evaluated.mean(p + "gaze_ms"), 0.0);
    // A share of frames in a 20-degree window: in (0, 1], 1 only for a head that never moved.
    EXPECT_GT(evaluated.mean(p + "staring"), 0.0);
    EXPECT_LE(evaluated.mean(p + "staring"), 1.0);
    EXPECT_GT(evaluated.mean(p + "shares_per_second"), 0.0);
    EXPECT_GT(evaluated.mean(p + "share_payload_mean"), 0.0);
    EXPECT_LE(evaluated.mean(p + "share_payload_mean"), evaluated.mean(p + "share_payload_max"));
    EXPECT_GT(evaluated.mean(p + "map_known"), 0.0);
    EXPECT_LT(evaluated.mean(p + "map_occupied"), evaluated.mean(p + "map_known"));
    ASSERT_NE(evaluated.find(p + "maps_differing"), nullptr);  // mean() is 0 for a missing one
    EXPECT_EQ(evaluated.mean(p + "maps_differing"), 0.0);
    EXPECT_EQ(evaluated.mean(p + "commands_differing"), 0.0);
  }
  fs::remove_all(evalDir);
  fs::remove_all(bagDir);
  fs::remove(recorderLogPath);
}

}  // namespace
}  // namespace gridgaze::test
