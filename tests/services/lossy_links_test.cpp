// Lossy links (issue "Reliability and security"): every process of the team drops a fraction of
// its outgoing packets through Cyclone's own fault injection (Internal/Test/XmitLossiness, per
// mille, in each process's XML: the loopback XML plus that element), since the kernel's netem is
// not available here. At 10 % and 30 % the team map still converges — each robot finds its
// pole, robot 1 sees pole-3 through robot 3's shares — the best-effort sensor topics degrade by
// about the loss, and the head follows the newest gaze command within a bound (setpoint QoS).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kRobots = 3;

// config/cyclonedds-loopback.xml with XmitLossiness added, written next to the test's logs.
fs::path lossyXml(int perMille) {
  std::ifstream in(kConfig / "cyclonedds-loopback.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string anchor = "</Discovery>";
  const std::size_t at = xml.find(anchor);
  if (at == std::string::npos) {
    throw std::runtime_error("no </Discovery> in the loopback XML");
  }
  xml.insert(at + anchor.size(), "\n    <Internal><Test><XmitLossiness>" +
                                     std::to_string(perMille) +
                                     "</XmitLossiness></Test></Internal>");
  const fs::path path = fs::temp_directory_path() / ("gridgaze-lossy-" + std::to_string(perMille) +
                                                     "-" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << xml;
  return path;
}

struct Figures {
  double ownPoles = 0.0;     // s until every robot's map shows its pole
  double sharedPole = 0.0;   // s until robot 1's map shows pole-3 (robot 3's share)
  double sharedP = 0.0;      // its probability then
  double perceptRate = 0.0;  // fraction of robot 1's percepts frames the test received
  std::uint64_t commands = 0;
  std::uint64_t commandGaps = 0;  // sequence numbers of robot 1's commands the test never saw
  // The world's percept-to-command latency (its status' latency_us_*: a frame's percepts sent to
  // the gaze command answering that frame applied to the head), the middle of three reports
  // (each covers one second), so that one report's burst of repairs does not decide alone.
  double latencyMedian = 0.0;  // s
  double latencyP99 = 0.0;     // s
};

class LossyLinks : public ::testing::TestWithParam<int> {};

TEST_P(LossyLinks, TheTeamMapConvergesAndTheHeadFollowsTheNewestCommand) {
  const int perMille = GetParam();
  const fs::path xml = lossyXml(perMille);
  Figures f;
  {
    LoopbackTeam team(
        LoopbackTeam::Options{.domain = 63U + static_cast<std::uint32_t>(perMille / 100),
                              .robots = kRobots,
                              .xml = xml.string(),
                              .name = "lossy" + std::to_string(perMille)});
    const auto started = Clock::now();
    team.startAll();
    for (int r = 1; r <= kRobots; ++r) {
      const Eigen::Vector2d pole = objectCentre(team.scenarioPath(), "pole-" + std::to_string(r));
      ASSERT_TRUE(team.waitForGrid(
          true, r, 60s,
          [&](const gridgaze_Grid& g) { return maxNear(g, pole) > grid::kOccupiedThreshold; }))
          << "robot " << r << " never found its pole at " << perMille << " per mille\n"
          << team.allLogs();
    }
    f.ownPoles = std::chrono::duration<double>(Clock::now() - started).count();
    const Eigen::Vector2d pole3 = objectCentre(team.scenarioPath(), "pole-3");
    ASSERT_TRUE(team.waitForGrid(true, 1, 60s,
                                 [&](const gridgaze_Grid& g) {
                                   f.sharedP = maxNear(g, pole3);
                                   return f.sharedP > grid::kOccupiedThreshold;
                                 }))
        << "robot 3's share never showed in robot 1's map\n"
        << team.allLogs();
    f.sharedPole = std::chrono::duration<double>(Clock::now() - started).count();

    // 5 s of robot 1's percepts (best effort) and gaze commands (setpoint: the test's keep-last-1
    // reader sees fewer of them than the world applies when two arrive between takes).
    auto percepts = gdds::makeReader<gdds::TopicId::Percepts>(team.participant(), {1, 1});
    auto commands = gdds::makeReader<gdds::TopicId::GazeCommand>(team.participant(), {1, 1});
    // Discovery of these new readers needs repairs too at this loss: count from the match on.
    ASSERT_TRUE(percepts.waitForWriters(1, 30s)) << "the world's percepts writer never matched";
    ASSERT_TRUE(commands.waitForWriters(1, 30s)) << "gaze 1's command writer never matched";
    gdds::WaitSet waitset(team.participant());
    waitset.attach(percepts.dataCondition(), 1);
    waitset.attach(commands.dataCondition(), 2);
    std::uint64_t perceptCount = 0;
    std::optional<std::uint32_t> firstFrame;
    std::uint32_t lastFrame = 0;
    std::optional<std::uint32_t> lastSequence;
    const auto deadline = Clock::now() + 5s;
    while (Clock::now() < deadline) {
      waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
      for (auto& r : percepts.take()) {
        if (r.valid()) {
          ++perceptCount;
          firstFrame = firstFrame.value_or(r.sample->frame);
          lastFrame = r.sample->frame;
        }
      }
      for (auto& r : commands.take()) {
        if (!r.valid()) {
          continue;
        }
        const std::uint32_t sequence = r.sample->sequence_number;
        if (lastSequence && sequence > *lastSequence + 1) {
          f.commandGaps += sequence - *lastSequence - 1;
        }
        lastSequence = sequence;
        ++f.commands;
      }
    }
    ASSERT_TRUE(firstFrame.has_value()) << "no percepts at all";
    f.perceptRate =
        static_cast<double>(perceptCount) / static_cast<double>(lastFrame - *firstFrame + 1);
    Statuses statuses;
    std::optional<std::uint64_t> lastCycles;
    std::vector<double> medians;
    std::vector<double> p99s;
    ASSERT_TRUE(team.waitForStatus(statuses, 20s, [&](const Statuses& all) {
      const auto it = all.find({0, "world"});
      if (it == all.end() || it->second->cycles == lastCycles) {
        return false;
      }
      lastCycles = it->second->cycles;
      medians.push_back(1e-6 * static_cast<double>(statusExtra(*it->second, "latency_us_median")));
      p99s.push_back(1e-6 * static_cast<double>(statusExtra(*it->second, "latency_us_p99")));
      return medians.size() >= 3;
    })) << "fewer than three status reports of the world";
    std::sort(medians.begin(), medians.end());
    std::sort(p99s.begin(), p99s.end());
    f.latencyMedian = medians[1];
    f.latencyP99 = p99s[1];
    std::string why;
    EXPECT_TRUE(team.stopAll(&why)) << why;
  }
  std::filesystem::remove(xml);
  std::cout << perMille / 10 << " % loss: own poles after " << f.ownPoles
            << " s, pole-3 via the share after " << f.sharedPole << " s (p = " << f.sharedP
            << "), percepts received " << 100.0 * f.perceptRate << " %, " << f.commands
            << " gaze commands with " << f.commandGaps << " never seen, world's latency median "
            << 1e3 * f.latencyMedian << " ms, p99 " << 1e3 * f.latencyP99 << " ms\n";
  const double loss = perMille / 1000.0;
  // Best effort degrades by about the loss (one packet per percepts sample), never to nothing.
  EXPECT_LT(f.perceptRate, 1.0 - 0.3 * loss);
  EXPECT_GT(f.perceptRate, 1.0 - 2.5 * loss);
  // Gaze commands are a setpoint stream (QosPreset::Setpoint): a lost command is not repaired
  // once a newer one exists, so some never arrive (commandGaps), and the newest one never waits
  // behind repairs. What matters is that the head follows the newest command: the world's
  // percept-to-command latency. Measured on a loaded machine (load 10), middle of three reports:
  // median 3.7-5.1 ms, p99 63-150 ms at 10 and 30 % loss; with the reliable keep-last-64 stream of
  // before, median 12 / 238 ms and p99 318 / 838 ms at 10 / 30 %, which these bounds refuse.
  // The sanitizer build's services run about 5x slower, beside the hostile suite's floods: its
  // median was 68-71 ms in a fresh-clone CI run, still far below the old stream's 238 ms at 30 %.
#ifdef GRIDGAZE_SANITIZER_BUILD
  constexpr double kMedianBound = 0.15;
#else
  constexpr double kMedianBound = 0.05;
#endif
  EXPECT_LT(f.latencyMedian, kMedianBound);
  EXPECT_LT(f.latencyP99, 0.25);
  // The gaze decides once per gaze feed, a reliable sample of a few fragments that needs repairs
  // at this loss, so it slows down but keeps deciding at 5 Hz or more.
  EXPECT_GE(f.commands, 25U);
}

INSTANTIATE_TEST_SUITE_P(PerMille, LossyLinks, ::testing::Values(100, 300));

}  // namespace
}  // namespace gridgaze::test
