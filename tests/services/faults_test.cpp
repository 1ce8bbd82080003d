// Faults with the real processes on loopback (issue "Reliability and security"): each kind of
// service killed with SIGKILL mid-run and restarted. The others keep running; the restarted one
// rejoins, and its robot's maps and gaze recover within the bounds asserted here (the measured
// times are printed for the record). Scenario: config/scenarios/services-test.yaml, where every
// robot has a pole in front of it (pole-N for robot N).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <string>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 62;
constexpr int kRobots = 3;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class Faults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    team_ = std::make_unique<LoopbackTeam>(
        LoopbackTeam::Options{.domain = kDomain, .robots = kRobots, .name = "faults"});
    team_->startAll();
  }
  static void TearDownTestSuite() { team_.reset(); }

  // Until robot `robot`'s OccupancyGridMap shows its own pole occupied.
  static bool waitForOwnPole(int robot, std::chrono::seconds timeout) {
    const Eigen::Vector2d pole =
        objectCentre(team_->scenarioPath(), "pole-" + std::to_string(robot));
    return team_->waitForGrid(true, robot, timeout, [&](const gridgaze_Grid& g) {
      return maxNear(g, pole) > grid::kOccupiedThreshold;
    });
  }

  // The source time of robot `robot`'s newest OccupancyGridMap.
  static double latestMapTime(int robot) {
    double time = -1.0;
    team_->waitForGrid(true, robot, 10s, [&](const gridgaze_Grid& g) {
      time = g.source_time;
      return true;
    });
    return time;
  }

  // Until robot `robot`'s gaze service has published `count` commands after now.
  static bool waitForGazeCommands(int robot, int count, std::chrono::seconds timeout) {
    auto commands = gdds::makeReader<gdds::TopicId::GazeCommand>(
        team_->participant(), gdds::RobotId{1, static_cast<std::uint16_t>(robot)});
    gdds::WaitSet waitset(team_->participant());
    waitset.attach(commands.dataCondition(), 1);
    int seen = 0;
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline && seen < count) {
      waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
      for (auto& r : commands.take()) {
        seen += r.valid() && !gdds::validate(*r.sample) ? 1 : 0;
      }
    }
    return seen >= count;
  }

  // Until every service named in `keys` reports `more` cycles beyond what it reported first.
  static bool othersKeepCycling(const std::vector<std::pair<int, std::string>>& keys,
                                std::uint64_t more) {
    Statuses statuses;
    std::map<std::pair<int, std::string>, std::uint64_t> first;
    return team_->waitForStatus(statuses, 15s, [&](const Statuses& s) {
      for (const auto& key : keys) {
        const auto it = s.find(key);
        if (it == s.end()) {
          return false;
        }
        const auto [f, inserted] = first.try_emplace(key, it->second->cycles);
        if (it->second->cycles < f->second + more) {
          return false;
        }
      }
      return true;
    });
  }

  static void expectRunningExcept(const std::string& name) {
    for (auto& c : team_->children()) {
      if (c->name() != name) {
        EXPECT_TRUE(c->running()) << c->name() << " ended\n" << c->log();
      }
    }
  }

  static inline std::unique_ptr<LoopbackTeam> team_;
};

TEST_F(Faults, TheTeamStartsAndEveryRobotFindsItsPole) {
  const auto started = Clock::now();
  for (int r = 1; r <= kRobots; ++r) {
    ASSERT_TRUE(waitForOwnPole(r, 60s)) << "robot " << r << "\n" << team_->allLogs();
  }
  std::cout << "every robot's map shows its pole " << secondsSince(started) << " s after start\n";
}

TEST_F(Faults, AKilledMapperIsRestartedAndItsRobotRecovers) {
  const double killedAt = latestMapTime(2);
  ASSERT_TRUE(team_->child("mapper2").stop(SIGKILL, 5s).has_value());
  // Without its maps gaze 2 decides nothing, but it keeps running, and so does everybody else.
  EXPECT_TRUE(othersKeepCycling({{0, "world"}, {1, "mapper"}, {3, "mapper"}, {1, "gaze"}}, 30));
  expectRunningExcept("mapper2");
  const auto restarted = Clock::now();
  team_->start("mapper", 2);
  // The restarted mapper's maps (the world's clock goes on), then its gaze's commands, come back
  // within seconds.
  ASSERT_TRUE(team_->waitForGrid(true, 2, 15s,
                                 [&](const gridgaze_Grid& g) { return g.source_time > killedAt; }))
      << "the restarted mapper published no map\n"
      << team_->allLogs();
  const double mapsBack = secondsSince(restarted);
  ASSERT_TRUE(waitForGazeCommands(2, 30, 20s)) << team_->allLogs();
  const double gazeBack = secondsSince(restarted);
  EXPECT_LT(mapsBack, 10.0);
  // Its pole comes back too, but when depends on where the head is at the restart: with the
  // head already on it, in under a second; else only once the gaze rests near it, because a
  // head sweeping at full speed (4 rad/s) has its pole percepts refused as uncertain or outliers
  // while the free beams of the scanlines beside the thin pole still clear its cells. Measured
  // 0.6-18 s here; the bound is for "never", the figure is printed.
  ASSERT_TRUE(waitForOwnPole(2, 60s)) << team_->allLogs();
  const double poleBack = secondsSince(restarted);
  std::cout << "mapper 2 restarted: maps back after " << mapsBack << " s, 30 gaze commands after "
            << gazeBack << " s, its pole back in the map after " << poleBack << " s\n";
}

TEST_F(Faults, AKilledGazeIsRestartedAndItsHeadMovesAgain) {
  ASSERT_TRUE(waitForGazeCommands(3, 10, 20s));
  ASSERT_TRUE(team_->child("gaze3").stop(SIGKILL, 5s).has_value());
  Statuses statuses;
  const auto killed = Clock::now();
  EXPECT_TRUE(team_->waitForStatus(statuses, 10s, [](const Statuses& s) {
    const auto it = s.find({0, "world"});
    return it != s.end() && statusExtra(*it->second, "gaze_alive_robot3") == 0;
  }));
  const double noticed = secondsSince(killed);
  EXPECT_TRUE(othersKeepCycling({{0, "world"}, {3, "mapper"}, {1, "gaze"}, {2, "gaze"}}, 30));
  expectRunningExcept("gaze3");
  const auto restarted = Clock::now();
  team_->start("gaze", 3);
  ASSERT_TRUE(waitForGazeCommands(3, 30, 20s)) << team_->allLogs();
  const double back = secondsSince(restarted);
  EXPECT_TRUE(team_->waitForStatus(statuses, 10s, [](const Statuses& s) {
    const auto it = s.find({0, "world"});
    return it != s.end() && statusExtra(*it->second, "gaze_alive_robot3") == 1;
  }));
  EXPECT_LT(back, 15.0);
  std::cout << "gaze 3 killed: the world noticed after " << noticed
            << " s; restarted: 30 commands after " << back << " s\n";
}

TEST_F(Faults, AKilledWorldIsRestartedAndEveryRobotRecovers) {
  std::map<int, double> oldClock;
  for (int r = 1; r <= kRobots; ++r) {
    oldClock[r] = latestMapTime(r);
    ASSERT_GT(oldClock[r], 3.0) << "the team has not run long enough for the test to mean much";
  }
  ASSERT_TRUE(team_->child("world").stop(SIGKILL, 5s).has_value());
  // Mappers and gazes have no input now; they wait, report, and do not end.
  Statuses statuses;
  std::map<std::pair<int, std::string>, std::uint64_t> reports;
  EXPECT_TRUE(team_->waitForStatus(statuses, 10s, [&](const Statuses& s) {
    int fresh = 0;
    for (const auto& [key, status] : s) {
      fresh += key.first != 0 && ++reports[key] >= 2 ? 1 : 0;
    }
    return fresh >= 2 * kRobots;
  })) << "the robots' services stopped reporting without a world";
  expectRunningExcept("world");
  // The new world's clock starts at 0 again: the mappers restart their maps and find the poles.
  const auto restarted = Clock::now();
  team_->start("world");
  // First a map of the new clock (the last map of the old one, up to oldClock, is what a late
  // reader gets until then), then the pole in any later map. Asking for the pole in a map stamped
  // before oldClock − 1 instead made the wait impossible once the new clock passed that time:
  // that is how this test failed once in a fresh clone (robot 2, pole not back within 40 s).
  for (int r = 1; r <= kRobots; ++r) {
    ASSERT_TRUE(team_->waitForGrid(
        true, r, 40s, [&](const gridgaze_Grid& g) { return g.source_time < oldClock[r] - 1.0; }))
        << "robot " << r << " never published a map of the new clock\n"
        << team_->allLogs();
  }
  for (int r = 1; r <= kRobots; ++r) {
    ASSERT_TRUE(waitForOwnPole(r, 40s)) << "robot " << r << "\n" << team_->allLogs();
  }
  const double mapsBack = secondsSince(restarted);
  for (int r = 1; r <= kRobots; ++r) {
    ASSERT_TRUE(waitForGazeCommands(r, 30, 20s)) << "robot " << r << "\n" << team_->allLogs();
  }
  EXPECT_TRUE(team_->waitForStatus(statuses, 10s, [](const Statuses& s) {
    for (int r = 1; r <= kRobots; ++r) {
      const auto it = s.find({r, "mapper"});
      if (it == s.end() || statusExtra(*it->second, "clock_restarts") < 1) {
        return false;
      }
    }
    return true;
  })) << "a mapper did not notice the new clock";
  EXPECT_LT(mapsBack, 20.0);
  std::cout << "world restarted: every robot's pole back after " << mapsBack
            << " s, gaze commands after " << secondsSince(restarted) << " s\n";
}

TEST_F(Faults, EveryProcessExitsZeroOnSigterm) {
  std::string why;
  EXPECT_TRUE(team_->stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
