// The DDS services as separate processes on loopback (issue "DDS services"): gridgaze-world and
// three robots' gridgaze-mapper and gridgaze-gaze in their own domain with the loopback XML.
// One test program, run as one ctest test, so the team starts once: the checks run in order on
// the same team, and every wait is bounded (a deadline on a DDS waitset, never a fixed sleep).
// A second team (gridgaze-world --team 2 and one mapper) runs on the same domain at the same
// time, with the same robot id as team 1's robot 1, to show that two teams never mix.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "process.hpp"
#include "team_harness.hpp"
#include "world/world.hpp"

namespace gridgaze::test {
namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 61;
constexpr int kRobots = 3;

class TeamOnLoopback : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    team_ = std::make_unique<LoopbackTeam>(
        LoopbackTeam::Options{.domain = kDomain, .team = 1, .robots = kRobots, .name = "team1"});
    team_->startAll();
    // The other team: same scenario, same domain, robot id 1 again.
    team2_ = std::make_unique<LoopbackTeam>(
        LoopbackTeam::Options{.domain = kDomain, .team = 2, .robots = 1, .name = "team2"});
    team2_->start("world");
    team2_->start("mapper", 1);
  }

  static void TearDownTestSuite() {
    team2_.reset();
    team_.reset();
  }

  static ChildProcess& child(const std::string& name) { return team_->child(name); }
  static std::string allLogs() { return team_->allLogs() + team2_->allLogs(); }
  static gdds::Participant& participant() { return team_->participant(); }

  template <class Done>
  static bool waitForStatus(Statuses& statuses, std::chrono::seconds timeout, Done done) {
    return team_->waitForStatus(statuses, timeout, done);
  }

  static std::uint64_t extra(const gridgaze_ServiceStatus& s, const std::string& key) {
    return statusExtra(s, key);
  }

  static Eigen::Vector2d objectCentre(const std::string& name) {
    return test::objectCentre(team_->scenarioPath(), name);
  }

  // Waits until robot 1's OccupancyGridMap shows pole-3 occupied (`shown`) or not; returns the
  // value seen near it, or nothing when the deadline passed first.
  static std::optional<float> waitForPole3InRobot1(bool shown, std::chrono::seconds timeout) {
    const Eigen::Vector2d pole = objectCentre("pole-3");
    std::optional<float> seen;
    team_->waitForGrid(true, 1, timeout, [&](const gridgaze_Grid& g) {
      const float p = maxNear(g, pole);
      if ((p > grid::kOccupiedThreshold) != shown) {
        return false;
      }
      seen = p;
      return true;
    });
    return seen;
  }

  static int runParam(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {(kBin / "gridgaze-param").string(), "--team", "1", "--domain",
                                     std::to_string(kDomain)};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess param("param", argv,
                       (std::filesystem::temp_directory_path() /
                        ("gridgaze-param-" + std::to_string(getpid()) + ".log"))
                           .string());
    const std::optional<int> code = param.stop(0, 20s);  // signal 0: just wait for the exit
    return code.value_or(-1);
  }

  static inline std::unique_ptr<LoopbackTeam> team_;
  static inline std::unique_ptr<LoopbackTeam> team2_;
};

TEST_F(TeamOnLoopback, EveryServiceRunsAndReports) {
  Statuses statuses;
  const bool all = waitForStatus(statuses, 60s, [](const Statuses& s) {
    int running = 0;
    for (const auto& [key, status] : s) {
      running += status->cycles > 30 ? 1 : 0;
    }
    return running == 1 + 2 * kRobots;
  });
  ASSERT_TRUE(all) << "not every service reported 30 cycles\n" << allLogs();
}

TEST_F(TeamOnLoopback, EveryRobotsOccupancyMapFindsItsObstacle) {
  const world::World truthWorld(world::loadScenario(team_->scenarioPath()));
  auto maps = gdds::makeTeamReader<gdds::TopicId::OccupancyMap>(participant());
  gdds::WaitSet waitset(participant());
  waitset.attach(maps.dataCondition(), 1);
  // The pole in front of each robot, from the scenario (world frame).
  std::map<int, Eigen::Vector2d> poles;
  for (const auto& object : truthWorld.objects()) {
    if (object.name == "pole-1" || object.name == "pole-2" || object.name == "pole-3") {
      poles[object.name.back() - '0'] = object.footprint.centre;
    }
  }
  ASSERT_EQ(poles.size(), 3U);
  std::set<int> found;
  std::map<int, std::string> last;
  const auto deadline = Clock::now() + 60s;
  while (Clock::now() < deadline && found.size() < kRobots) {
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
    for (auto& r : maps.take()) {
      if (!r.valid() || gdds::validate(*r.sample)) {
        continue;
      }
      const grid::GridMapBase geometry = gdds::gridGeometry(*r.sample);
      const std::vector<float> values = gdds::gridValues(*r.sample);
      const int robot = r.sample->robot;
      const grid::CellIndex centre = geometry.worldToCell(poles[robot]);
      float best = 0.0F;
      for (int dy = -4; dy <= 4; ++dy) {
        for (int dx = -4; dx <= 4; ++dx) {  // within 0.2 m of the pole's centre
          const grid::CellIndex c = centre + grid::CellIndex(dx, dy);
          if (geometry.contains(c)) {
            best = std::max(best, values[geometry.linearIndex(c.x(), c.y())]);
          }
        }
      }
      last[robot] = "best p near its pole " + std::to_string(best);
      if (best > grid::kOccupiedThreshold) {
        found.insert(robot);
      }
    }
  }
  for (int r = 1; r <= kRobots; ++r) {
    EXPECT_TRUE(found.count(r) > 0) << "robot " << r << ": " << last[r];
  }
  if (found.size() < kRobots) {
    ADD_FAILURE() << allLogs();
  }
}

TEST_F(TeamOnLoopback, ATeammatesShareShowsRobotOneWhatItCannotSee) {
  // pole-3 is straight behind robot 1: its own ObstacleGridMap never holds it occupied, its
  // OccupancyGridMap does once robot 3's shares are fused (thesis 8.1).
  const std::optional<float> fused = waitForPole3InRobot1(true, 60s);
  ASSERT_TRUE(fused.has_value()) << "pole-3 never showed in robot 1's OccupancyGridMap\n"
                                 << allLogs();
  auto own = gdds::makeReader<gdds::TopicId::ObstacleMap>(participant(), {1, 1});
  gdds::WaitSet waitset(participant());
  waitset.attach(own.dataCondition(), 1);
  int seen = 0;
  float ownMax = 0.0F;
  const auto deadline = Clock::now() + 10s;
  while (Clock::now() < deadline && seen < 30) {
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
    for (auto& r : own.take()) {
      if (r.valid() && !gdds::validate(*r.sample)) {
        ownMax = std::max(ownMax, maxNear(*r.sample, objectCentre("pole-3")));
        ++seen;
      }
    }
  }
  ASSERT_GE(seen, 30) << "robot 1's obstacle maps stopped";
  EXPECT_LE(ownMax, grid::kOccupiedThreshold) << "robot 1 saw pole-3 itself: the test proves "
                                                 "nothing about sharing";
  std::cout << "pole-3 in robot 1's OccupancyGridMap: p = " << *fused
            << ", in its own ObstacleGridMap at most " << ownMax << "\n";
  // The mapper reports its sharing: two teammates, shares fused, bytes within the budget.
  Statuses statuses;
  EXPECT_TRUE(waitForStatus(statuses, 10s, [](const Statuses& st) {
    const auto it = st.find({1, "mapper"});
    return it != st.end() && extra(*it->second, "teammates_alive") == 2 &&
           extra(*it->second, "shares_fused") > 0 && extra(*it->second, "shares_sent") > 0;
  }));
  const auto it = statuses.find({1, "mapper"});
  ASSERT_NE(it, statuses.end());
  const std::uint64_t bytesPerSecond = extra(*it->second, "share_bytes_per_second");
  EXPECT_GT(bytesPerSecond, 0U);
  EXPECT_LE(bytesPerSecond, 1250U);  // team.yaml's bandwidth-budget
  std::cout << "robot 1 sends " << bytesPerSecond << " B/s of shares, "
            << extra(*it->second, "share_bytes_last") << " B per share\n";
  // Every share came from its own robot's partition (team_link.hpp): none was taken for an
  // impostor's, nor for one of a writer the reader no longer knew.
  for (const auto& r : gdds::elements(it->second->rejections)) {
    const std::string reason(gdds::stringOf(r.reason));
    EXPECT_NE(reason, "team_share_impostor") << r.count;
    EXPECT_NE(reason, "team_share_unknown_writer") << r.count;
  }
}

TEST_F(TeamOnLoopback, TwoTeamsOnOneDomainNeverMix) {
  // Team 2's robot 1 maps from its own world: its mapper cycles, sees no teammate (team 1's
  // three robots share on the same domain) and rejects nothing.
  auto status2 = gdds::makeTeamReader<gdds::TopicId::Status>(team2_->participant());
  gdds::WaitSet waitset(team2_->participant());
  waitset.attach(status2.dataCondition(), 1);
  std::optional<gdds::Sample<gridgaze_ServiceStatus>> mapper2;
  const auto deadline = Clock::now() + 30s;
  while (Clock::now() < deadline) {
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
    for (auto& r : status2.take()) {
      if (r.valid() && gdds::stringOf(r.sample->service) == "mapper") {
        mapper2 = std::move(r.sample);
      }
    }
    if (mapper2 && (*mapper2)->cycles > 60) {
      break;
    }
  }
  ASSERT_TRUE(mapper2 && (*mapper2)->cycles > 60) << "team 2's mapper does not cycle\n"
                                                  << allLogs();
  EXPECT_EQ((*mapper2)->team, 2);
  EXPECT_EQ(extra(**mapper2, "teammates_alive"), 0U);
  EXPECT_EQ(extra(**mapper2, "shares_fused"), 0U);
  EXPECT_GT(extra(**mapper2, "shares_sent"), 0U);  // it shares, into its own team only
  EXPECT_EQ((*mapper2)->samples_rejected, 0U) << "team 2's mapper rejected samples";
  EXPECT_GT(extra(**mapper2, "frames_updated"), 30U);
  // Team 1 sees its three robots' shares and nothing of team 2: no share of team 2 reaches a
  // team-1 reader at all (partitions), so none is even dropped by the key check.
  auto shares1 = gdds::makeTeamReader<gdds::TopicId::TeamShare>(participant());
  gdds::WaitSet waitset1(participant());
  waitset1.attach(shares1.dataCondition(), 1);
  std::set<int> robots;
  const auto deadline1 = Clock::now() + 10s;
  while (Clock::now() < deadline1 && robots.size() < kRobots) {
    waitset1.wait(std::min<Clock::duration>(deadline1 - Clock::now(), 500ms));
    for (auto& r : shares1.take()) {
      if (r.valid()) {
        EXPECT_EQ(r.sample->team, 1);
        robots.insert(r.sample->robot);
      }
    }
  }
  EXPECT_EQ(robots, (std::set<int>{1, 2, 3}));
  EXPECT_EQ(shares1.foreignSamples(), 0U);
  Statuses statuses;
  ASSERT_TRUE(waitForStatus(statuses, 10s, [](const Statuses& st) {
    const auto it = st.find({1, "mapper"});
    return it != st.end() && extra(*it->second, "teammates_alive") == 2;
  }));
  for (const auto& r : gdds::elements(statuses.at({1, "mapper"})->rejections)) {
    const std::string reason(gdds::stringOf(r.reason));
    EXPECT_EQ(reason.find("foreign"), std::string::npos) << reason;
    EXPECT_EQ(reason.find("percepts_unmatched"), std::string::npos) << reason;
  }
}

TEST_F(TeamOnLoopback, GazeCommandsFlowAndMoveTheHeads) {
  auto commands = gdds::makeTeamReader<gdds::TopicId::GazeCommand>(participant());
  auto percepts = gdds::makeTeamReader<gdds::TopicId::Percepts>(participant());
  gdds::WaitSet waitset(participant());
  waitset.attach(commands.dataCondition(), 1);
  waitset.attach(percepts.dataCondition(), 2);
  std::map<int, int> commandCount;
  std::map<int, int> ordered;  // commands whose FrameTimes are set and in order
  std::map<int, std::pair<double, double>> panRange;  // min, max of the pan read with images
  const auto deadline = Clock::now() + 30s;
  auto done = [&] {
    for (int r = 1; r <= kRobots; ++r) {
      const auto it = panRange.find(r);
      if (commandCount[r] < 30 || it == panRange.end() ||
          it->second.second - it->second.first < 0.3) {
        return false;
      }
    }
    return true;
  };
  while (Clock::now() < deadline && !done()) {
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
    for (auto& r : commands.take()) {
      if (r.valid() && !gdds::validate(*r.sample)) {
        ++commandCount[r.sample->robot];
        // Issue 22 item 5: the frame's times, in the order the frame passed the services.
        const gridgaze_FrameTimes& t = r.sample->times;
        ordered[r.sample->robot] += t.mapper_received > 0 && t.mapper_received <= t.mapper_sent &&
                                    t.mapper_sent <= t.gaze_received &&
                                    t.gaze_received <= t.gaze_sent;
      }
    }
    for (auto& r : percepts.take()) {
      if (r.valid() && !gdds::validate(*r.sample)) {
        const double pan = r.sample->head.pan;
        auto [it, inserted] = panRange.try_emplace(r.sample->robot, pan, pan);
        it->second.first = std::min(it->second.first, pan);
        it->second.second = std::max(it->second.second, pan);
      }
    }
  }
  for (int r = 1; r <= kRobots; ++r) {
    EXPECT_GE(commandCount[r], 30) << "robot " << r;
    EXPECT_EQ(ordered[r], commandCount[r]) << "robot " << r;
    ASSERT_TRUE(panRange.count(r) > 0) << "no percepts of robot " << r;
    // Active gaze turns the head by more than 0.3 rad within 30 s (the world moves the head
    // only on gaze commands: the scenario gives no head motion).
    EXPECT_GT(panRange[r].second - panRange[r].first, 0.3) << "robot " << r;
  }
}

// Issue 22 item 5: the world's status times each hop of its frames from the commands' FrameTimes;
// on loopback every hop takes some microseconds at least, and none of their medians exceeds the
// 99th percentile of the whole chain they are parts of.
TEST_F(TeamOnLoopback, TheWorldTimesEveryHopOfItsFrames) {
  const std::vector<std::string> hops{"world_mapper", "mapper_compute", "mapper_gaze",
                                      "gaze_compute", "gaze_world"};
  Statuses statuses;
  EXPECT_TRUE(waitForStatus(statuses, 10s, [&](const Statuses& s) {
    const auto world = s.find({0, "world"});
    if (world == s.end() || statusExtra(*world->second, "latency_us_median") == 0) {
      return false;
    }
    return std::all_of(hops.begin(), hops.end(), [&](const std::string& h) {
      return statusExtra(*world->second, "hop_" + h + "_us_median") > 0;
    });
  }));
  const auto world = statuses.find({0, "world"});
  ASSERT_NE(world, statuses.end());
  const std::uint64_t p99 = statusExtra(*world->second, "latency_us_p99");
  std::cout << "latency median " << statusExtra(*world->second, "latency_us_median") << " us, p99 "
            << p99 << " us; hops (median/p99 us):";
  for (const std::string& h : hops) {
    const std::uint64_t median = statusExtra(*world->second, "hop_" + h + "_us_median");
    std::cout << " " << h << " " << median << "/"
              << statusExtra(*world->second, "hop_" + h + "_us_p99");
    EXPECT_GT(median, 0U) << h;
    EXPECT_LE(median, p99) << h;
  }
  std::cout << "\n";
}

TEST_F(TeamOnLoopback, ParameterChangesTakeEffectAndBadOnesAreRefused) {
  EXPECT_EQ(runParam({"--robot", "2", "--service", "mapper", "max-age", "1500"}), 0);
  EXPECT_EQ(runParam({"--robot", "2", "--service", "mapper", "max-age", "-5"}), 1);
  EXPECT_EQ(runParam({"--robot", "2", "--service", "mapper", "no-such-parameter", "1"}), 1);
  EXPECT_EQ(runParam({"--robot", "1", "--service", "gaze", "priority-ball", "0.5"}), 0);
  // The accepted change shows in the mapper's status.
  Statuses statuses;
  const bool shown = waitForStatus(statuses, 10s, [](const Statuses& s) {
    const auto it = s.find({2, "mapper"});
    if (it == s.end()) {
      return false;
    }
    for (const auto& change : gdds::elements(it->second->parameter_changes)) {
      if (gdds::stringOf(change.name) == "max-age" && gdds::stringOf(change.value) == "1500") {
        return true;
      }
    }
    return false;
  });
  EXPECT_TRUE(shown);
}

TEST_F(TeamOnLoopback, AKilledGazeServiceIsReportedAndTheOthersGoOn) {
  Statuses statuses;
  ASSERT_TRUE(waitForStatus(statuses, 20s, [](const Statuses& s) {
    const auto it = s.find({0, "world"});
    return it != s.end() && extra(*it->second, "gaze_alive_robot2") == 1;
  })) << allLogs();
  ASSERT_TRUE(child("gaze2").stop(SIGKILL, 5s).has_value());
  // The world notices within a bounded time (liveliness lease 1 s).
  const auto killed = Clock::now();
  EXPECT_TRUE(waitForStatus(statuses, 10s, [](const Statuses& s) {
    const auto it = s.find({0, "world"});
    return it != s.end() && extra(*it->second, "gaze_alive_robot2") == 0;
  }));
  std::cout << "gaze loss reported after "
            << std::chrono::duration<double>(Clock::now() - killed).count() << " s\n";
  // The other services keep cycling.
  std::map<std::pair<int, std::string>, std::uint64_t> before;
  for (const auto& [key, status] : statuses) {
    before[key] = status->cycles;
  }
  EXPECT_TRUE(waitForStatus(statuses, 10s, [&](const Statuses& s) {
    for (const auto& key : std::vector<std::pair<int, std::string>>{
             {0, "world"}, {1, "gaze"}, {3, "gaze"}, {2, "mapper"}, {1, "mapper"}}) {
      const auto it = s.find(key);
      if (it == s.end() || it->second->cycles <= before[key] + 10) {
        return false;
      }
    }
    return true;
  }));
  for (auto& c : team_->children()) {
    if (c->name() != "gaze2") {
      EXPECT_TRUE(c->running()) << c->name() << " ended\n" << c->log();
    }
  }
}

TEST_F(TeamOnLoopback, AKilledTeammatesContributionAgesOutAndReturnsWithIt) {
  ASSERT_TRUE(waitForPole3InRobot1(true, 30s).has_value()) << allLogs();
  ASSERT_TRUE(child("mapper3").stop(SIGKILL, 5s).has_value());
  const auto killed = Clock::now();
  // Lease (about 1 s), then the share fades over max-teammodel-age (3 s), then the next
  // OccupancyGridMap (2 Hz): gone within 10 s.
  const std::optional<float> gone = waitForPole3InRobot1(false, 15s);
  const double goneAfter = std::chrono::duration<double>(Clock::now() - killed).count();
  ASSERT_TRUE(gone.has_value()) << "robot 3's share never left robot 1's map\n" << allLogs();
  EXPECT_LT(goneAfter, 10.0);
  Statuses statuses;
  EXPECT_TRUE(waitForStatus(statuses, 10s, [](const Statuses& st) {
    const auto it = st.find({1, "mapper"});
    return it != st.end() && extra(*it->second, "teammate_losses") >= 1 &&
           extra(*it->second, "teammates_alive") == 1;
  }));
  // Restarted, robot 3 is fused again.
  team_->start("mapper", 3);
  const auto restarted = Clock::now();
  const std::optional<float> back = waitForPole3InRobot1(true, 30s);
  ASSERT_TRUE(back.has_value()) << "robot 3's share did not come back\n" << allLogs();
  std::cout << "robot 3 killed: its share left robot 1's map after " << goneAfter
            << " s; restarted: back after "
            << std::chrono::duration<double>(Clock::now() - restarted).count() << " s\n";
}

TEST_F(TeamOnLoopback, EveryProcessExitsZeroOnSigterm) {
  std::string why;
  EXPECT_TRUE(team_->stopAll(&why)) << why;  // all but gaze2, killed above
  EXPECT_TRUE(team2_->stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
