// Lossy links (issue "Reliability and security"): every process of the team drops a fraction of
// its outgoing packets through Cyclone's own fault injection (Internal/Test/XmitLossiness, per
// mille, in each process's XML: the loopback XML plus that element), since the kernel's netem is
// not available here. At 10 % and 30 % the team map still converges — each robot finds its
// pole, robot 1 sees pole-3 through robot 3's shares — the best-effort sensor topics degrade by
// about the loss, and the reliable topics stay complete (no gap in the gaze commands' sequence).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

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
  std::uint64_t commandGaps = 0;  // missing sequence numbers of robot 1's gaze commands
};

class LossyLinks : public ::testing::TestWithParam<int> {};

TEST_P(LossyLinks, TheTeamMapConvergesAndReliableTopicsStayComplete) {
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

    // 5 s of robot 1's percepts (best effort) and gaze commands (reliable).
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
    std::string why;
    EXPECT_TRUE(team.stopAll(&why)) << why;
  }
  std::filesystem::remove(xml);
  std::cout << perMille / 10 << " % loss: own poles after " << f.ownPoles
            << " s, pole-3 via the share after " << f.sharedPole << " s (p = " << f.sharedP
            << "), percepts received " << 100.0 * f.perceptRate << " %, " << f.commands
            << " gaze commands with " << f.commandGaps << " missing\n";
  const double loss = perMille / 1000.0;
  // Best effort degrades by about the loss (one packet per percepts sample), never to nothing.
  EXPECT_LT(f.perceptRate, 1.0 - 0.3 * loss);
  EXPECT_GT(f.perceptRate, 1.0 - 2.5 * loss);
  // Reliable: every command arrives, late at worst. The gaze decides once per obstacle map, a
  // reliable 16 kB sample of a dozen fragments that needs repairs at this loss, so it slows
  // down (measured: about 25 Hz at 10 %, 10 Hz at 30 %) but keeps deciding at 5 Hz or more.
  EXPECT_GE(f.commands, 25U);
  EXPECT_EQ(f.commandGaps, 0U);
}

INSTANTIATE_TEST_SUITE_P(PerMille, LossyLinks, ::testing::Values(100, 300));

}  // namespace
}  // namespace gridgaze::test
