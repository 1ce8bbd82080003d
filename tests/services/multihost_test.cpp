// The team across hosts (issue 17 item 6): every robot in a network namespace of its own on one
// bridge (netns.hpp), its egress limited to 1 Mbit/s by tbf, with its own gridgaze-world
// (--only-robot R: the same scene from the same seed, only that robot's percepts, on a clock of
// its own with --clock-offset), its gridgaze-mapper and gridgaze-gaze, all with
// config/cyclonedds-lan.xml (discovery by multicast on the bridge, data unicast; loss through
// Cyclone's XmitLossiness). This test process is a tool on robot 1: it joins robot 1's namespace
// and reads robot 1's maps and statuses there, so that it adds nothing to the other links.
// Scenario config/scenarios/services-test.yaml: pole-3 stands behind robot 1, where only robot 3
// sees it, so it reaches robot 1's map only through robot 3's team share across the bridge.
// Needs root and iproute2 (CI has both); skipped elsewhere, and in sanitizer builds (see
// SetUpTestSuite).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "netns.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Every process runs inside the test's own namespaces, where no other test's traffic can reach:
// the id only has to be valid (the services accept 0 to 230).
constexpr std::uint32_t kDomain = 230;
constexpr int kRobots = 3;
// A fifth of the 1 Mbit/s link (125000 B/s): the shares are budgeted at 1250 B/s for each of two
// teammates, discovery and liveliness took 7-8 kB/s more per robot when measured (README "Across
// hosts"). One sensor topic leaking across (percepts at 30 Hz) would exceed it.
constexpr double kMaxBytesPerSecond = 25000.0;
constexpr auto kOutage = 5s;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::uint64_t rejections(const gridgaze_ServiceStatus& status, const std::string& reason) {
  for (const auto& r : gdds::elements(status.rejections)) {
    if (gdds::stringOf(r.reason) == reason) {
      return r.count;
    }
  }
  return 0;
}

// What one run of the team measured, printed at the end.
struct Figures {
  std::string name;
  double pole3 = -1.0;  // s from the start until pole-3 in robot 1's map
  std::vector<double> bytesPerSecond;
  double lost = -1.0;            // s from link down until robot 1 counts robot 3 lost
  double rejoin = -1.0;          // s from link up until robot 1 counts robot 3 alive again
  double back = -1.0;            // s from link up until pole-3 in a map made after robot 3 rejoined
  std::uint64_t fromFuture = 0;  // robot 1's mapper's team_share_from_future, at the end
  double clock1 = 0.0;  // s, robot 1's clock (its mapper's source time) minus the worlds' time
  std::vector<double> startupBytesPerSecond;  // over the first kSteady (discovery)
  std::string rejected;                       // robot 1's mapper, at the end
};

// Discovery (every endpoint of every participant announced to every other) is over by then; the
// link's rate bound is about the steady state after it.
constexpr auto kSteady = 8s;

// The team in the namespaces, with this process as a tool on robot 1.
class HostTeam {
 public:
  HostTeam(const RobotLan& lan, const std::string& name, const std::vector<double>& offsets,
           int lossPerMille)
      : lan_(lan),
        scenario_(kConfig / "scenarios" / "services-test.yaml"),
        logs_(fs::temp_directory_path() /
              ("gridgaze-multihost-" + name + "-" + std::to_string(getpid()))) {
    fs::create_directories(logs_);
    const std::string uri = "file://" + (kConfig / "cyclonedds-lan.xml").string();
    const std::string loss = std::to_string(lossPerMille);
    // This process: robot 1's interface (the test thread is in robot 1's namespace).
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
    setenv("GRIDGAZE_DDS_INTERFACE", RobotLan::interfaceOf(1).c_str(), 1);
    setenv("GRIDGAZE_DDS_LOSS", loss.c_str(), 1);
    participant_ = std::make_unique<gdds::Participant>(
        gdds::ParticipantOptions{.domain = kDomain, .id = {1, 1}, .service = "test"});
    status_.emplace(gdds::makeReader<gdds::TopicId::Status>(*participant_, {1, 1}));
    map_.emplace(gdds::makeReader<gdds::TopicId::OccupancyMap>(*participant_, {1, 1}));

    // The worlds' clocks start together 2 s from now (long enough for nine processes to start),
    // so that they differ by their offsets only, not by the order they were started in.
    const double startAt = wallNow() + 2.0;
    std::ostringstream at;
    at << std::fixed << std::setprecision(3) << startAt;
    const std::string domain = std::to_string(kDomain);
    for (int r = 1; r <= kRobots; ++r) {
      const std::vector<std::string> env{"CYCLONEDDS_URI=" + uri,
                                         "GRIDGAZE_DDS_INTERFACE=" + RobotLan::interfaceOf(r),
                                         "GRIDGAZE_DDS_LOSS=" + loss};
      const std::string robot = std::to_string(r);
      const double offset = r <= static_cast<int>(offsets.size()) ? offsets[r - 1] : 0.0;
      start("world" + robot, r, env,
            {(kBin / "gridgaze-world").string(), "--team", "1", "--domain", domain, "--scenario",
             scenario_.string(), "--only-robot", robot, "--clock-offset", std::to_string(offset),
             "--start-at", at.str()});
      start("mapper" + robot, r, env,
            {(kBin / "gridgaze-mapper").string(), "--team", "1", "--domain", domain, "--robot",
             robot, "--config", (kConfig / "mapping.yaml").string()});
      start("gaze" + robot, r, env,
            {(kBin / "gridgaze-gaze").string(), "--team", "1", "--domain", domain, "--robot", robot,
             "--config", (kConfig / "gaze.yaml").string()});
    }
    started_ = Clock::now();
    firstFrame_ = started_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(startAt - wallNow()));
  }

  ~HostTeam() {
    children_.clear();  // ChildProcess kills what still runs
    status_.reset();
    map_.reset();
    participant_.reset();
    std::error_code ec;
    fs::remove_all(logs_, ec);
  }
  HostTeam(const HostTeam&) = delete;
  HostTeam& operator=(const HostTeam&) = delete;

  Clock::time_point started() const { return started_; }
  // Robot 1's clock minus the worlds' time since their first frame was due, s: the largest over
  // the mapper statuses taken (the least stale; a status is up to a second old when it arrives).
  double clock1() const { return clock_; }
  // Frames robot 1's world could not keep up with (a loaded machine): its clock then lags.
  std::uint64_t worldLate() const { return worldLate_; }
  static double wallNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }

  // Until robot 1's OccupancyGridMap shows pole-3 occupied, in a map whose source time is at
  // least `after` (robot 1's clock); the map's source time, or nothing at the timeout.
  std::optional<double> waitForPole3(std::chrono::seconds timeout, double after = -1e9) {
    const Eigen::Vector2d pole = objectCentre(scenario_, "pole-3");
    gdds::WaitSet waitset(*participant_);
    waitset.attach(map_->dataCondition(), 1);
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
      for (auto& r : map_->take()) {
        if (r.valid() && !gdds::validate(*r.sample) && r.sample->source_time >= after &&
            maxNear(*r.sample, pole) > grid::kOccupiedThreshold) {
          return r.sample->source_time;
        }
      }
    }
    return std::nullopt;
  }

  // Takes robot 1's mapper statuses until `done(status)` or the deadline; the last one seen.
  std::optional<gdds::Sample<gridgaze_ServiceStatus>> waitForMapper(
      Clock::time_point deadline, const std::function<bool(const gridgaze_ServiceStatus&)>& done) {
    gdds::WaitSet waitset(*participant_);
    waitset.attach(status_->dataCondition(), 1);
    while (true) {
      for (auto& r : status_->take(16)) {
        if (r.valid() && gdds::stringOf(r.sample->service) == "world") {
          worldLate_ = rejections(*r.sample, "frames_late");
        }
        if (r.valid() && gdds::stringOf(r.sample->service) == "mapper") {
          const double sinceFirstFrame =
              std::chrono::duration<double>(Clock::now() - firstFrame_).count();
          clock_ = std::max(clock_, r.sample->source_time - sinceFirstFrame);
          const bool finished = done(*r.sample);
          mapper_ = std::move(r.sample);
          if (finished) {
            return std::move(mapper_);
          }
        }
      }
      const auto now = Clock::now();
      if (now >= deadline) {
        return std::nullopt;
      }
      waitset.wait(std::min<Clock::duration>(deadline - now, 500ms));
    }
  }

  // Every robot's bytes per second on its link from `from` (its tx_bytes then in `before`, an
  // empty `before`: the namespace's start, 0) until `until`; `before` is left at `until`'s.
  std::vector<double> bytesPerSecond(const RobotLan& lan, Clock::time_point from,
                                     Clock::time_point until, std::vector<std::uint64_t>& before) {
    before.resize(kRobots, 0);
    // The window is the measurement, not a synchronisation: statuses are taken meanwhile.
    waitForMapper(until, [](const gridgaze_ServiceStatus&) { return false; });
    const double seconds = std::chrono::duration<double>(Clock::now() - from).count();
    std::vector<double> rates;
    for (int r = 1; r <= kRobots; ++r) {
      const std::uint64_t now = lan.txBytes(r);
      rates.push_back(static_cast<double>(now - before[r - 1]) / seconds);
      before[r - 1] = now;
    }
    return rates;
  }

  bool allRunning(std::string* why) {
    bool ok = true;
    for (auto& c : children_) {
      if (!c->running()) {
        ok = false;
        *why += c->name() + " ended\n" + c->log();
      }
    }
    return ok;
  }

  std::string allLogs() const {
    std::string text;
    for (const auto& c : children_) {
      text += "--- " + c->name() + " ---\n" + c->log();
    }
    return text;
  }

 private:
  void start(const std::string& name, int robot, const std::vector<std::string>& env,
             const std::vector<std::string>& argv) {
    children_.push_back(std::make_unique<ChildProcess>(name, lan_.inRobot(robot, env, argv),
                                                       (logs_ / (name + ".log")).string()));
  }

  const RobotLan& lan_;
  fs::path scenario_;
  fs::path logs_;
  std::unique_ptr<gdds::Participant> participant_;
  std::optional<gdds::Reader<gridgaze_ServiceStatus>> status_;
  std::optional<gdds::Reader<gridgaze_Grid>> map_;
  std::optional<gdds::Sample<gridgaze_ServiceStatus>> mapper_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
  Clock::time_point started_;
  Clock::time_point firstFrame_;
  double clock_ = -1e9;
  std::uint64_t worldLate_ = 0;
};

class MultiHost : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
#ifdef GRIDGAZE_SANITIZER_BUILD
    // What this test checks is the network (which topics cross, bytes on the link, discovery and
    // recovery across namespaces), which a sanitizer does not change; the services' code runs
    // sanitized in services_team_on_loopback, services_faults and services_lossy_links. Nine
    // sanitized processes (about 5x slower) would add minutes to CI for no new finding.
    skip_ = "skipped in sanitizer builds: the network it checks is the same as in Release";
#else
    if (const auto why = RobotLan::unavailable()) {
      skip_ = "skipped: " + *why;
      return;
    }
    lan_ = std::make_unique<RobotLan>(kRobots, "1mbit");
    lan_->enter(1);
#endif
  }
  static void TearDownTestSuite() {
    lan_.reset();
    if (!figures_.empty()) {
      std::cout << "\nmulti-host figures (tbf 1 Mbit/s per robot; bytes/s sent per robot):\n";
      for (const Figures& f : figures_) {
        std::cout << "  " << std::left << std::setw(26) << f.name << std::fixed
                  << std::setprecision(2) << " pole-3 at robot 1 " << f.pole3 << " s; B/s";
        for (double b : f.bytesPerSecond) {
          std::cout << " " << std::setprecision(0) << b;
        }
        std::cout << " (first 8 s:";
        for (double b : f.startupBytesPerSecond) {
          std::cout << " " << std::setprecision(0) << b;
        }
        std::cout << std::setprecision(2) << "); outage: lost " << f.lost << " s, rejoined "
                  << f.rejoin << " s, pole-3 back " << f.back
                  << " s after link up; robot 1's clock " << f.clock1
                  << " s; robot 1's mapper refused:" << f.rejected << "\n";
      }
    }
  }
  void SetUp() override {
    if (!skip_.empty()) {
      GTEST_SKIP() << skip_;
    }
  }

  // One run: the team starts, pole-3 must reach robot 1, the links' bytes are measured, then
  // (with `outage`) robot 3's link goes down for 5 s and comes back.
  static Figures runTeam(const std::string& name, const std::vector<double>& offsets,
                         int lossPerMille, bool outage) {
    Figures f;
    f.name = name;
    std::vector<std::uint64_t> bytes;
    for (int r = 1; r <= kRobots; ++r) {
      bytes.push_back(lan_->txBytes(r));
    }
    HostTeam team(*lan_, name, offsets, lossPerMille);
    const std::optional<double> pole = team.waitForPole3(40s);
    f.pole3 = secondsSince(team.started());
    std::string why;
    EXPECT_TRUE(team.allRunning(&why)) << why;
    const auto status = team.waitForMapper(Clock::now() + 5s, [](const auto&) { return true; });
    if (status) {
      f.fromFuture = rejections(**status, "team_share_from_future");
    }
    EXPECT_TRUE(pole.has_value()) << name << ": pole-3 never reached robot 1's map (from_future "
                                  << f.fromFuture << ")\n"
                                  << team.allLogs();
    if (!pole) {
      finish(team, f);
      return f;
    }
    f.startupBytesPerSecond =
        team.bytesPerSecond(*lan_, team.started(), team.started() + kSteady, bytes);
    const auto steady = Clock::now();
    f.bytesPerSecond = team.bytesPerSecond(*lan_, steady, steady + 4s, bytes);
    // Robot 1's pipeline runs on its own clock: --clock-offset reached it. Statuses come about
    // once a second with the newest frame's time, so the best of them lies just below the offset.
    f.clock1 = team.clock1();
    const double offset1 = offsets.empty() ? 0.0 : offsets[0];
    // A world that fell more than ten frames behind restarts its period and keeps the lag.
    if (team.worldLate() == 0) {
      EXPECT_GT(f.clock1, offset1 - 0.5) << name << ": robot 1's clock";
    } else {
      std::cout << name << ": robot 1's world fell behind " << team.worldLate()
                << " times (a loaded machine), its clock's lag is not checked\n";
    }
    EXPECT_LT(f.clock1, offset1 + 0.1) << name << ": robot 1's clock";
    for (int r = 1; r <= kRobots; ++r) {
      EXPECT_LT(f.bytesPerSecond[r - 1], kMaxBytesPerSecond) << name << ": robot " << r;
    }
    if (outage) {
      const auto down = Clock::now();
      lan_->setLink(3, false);
      // Robot 1 counts robot 3 lost once its shares' liveliness lease (1 s) passes.
      const auto lost = team.waitForMapper(down + kOutage, [](const gridgaze_ServiceStatus& s) {
        return statusExtra(s, "teammates_alive") == 1;
      });
      f.lost = lost ? secondsSince(down) : -1.0;
      EXPECT_TRUE(lost.has_value()) << name << ": robot 1 never noticed robot 3's link down";
      // The rest of the outage (its length is the stimulus, not a synchronisation).
      team.waitForMapper(down + kOutage, [](const auto&) { return false; });
      lan_->setLink(3, true);
      const auto up = Clock::now();
      const auto rejoined = team.waitForMapper(up + 20s, [](const gridgaze_ServiceStatus& s) {
        return statusExtra(s, "teammates_alive") == 2;
      });
      f.rejoin = rejoined ? secondsSince(up) : -1.0;
      EXPECT_TRUE(rejoined.has_value()) << name << ": robot 3 did not rejoin\n" << team.allLogs();
      if (rejoined) {
        // A map made after the rejoin, on robot 1's clock (the status' source time).
        // Under 10 % loss this took 0.5-2 s in most runs, 9-22 s in three of about ten: robot 1's
        // maps kept coming at 2 Hz with pole-3 at p 0.25-0.36, robot 3's own evidence was weak
        // (the loss is on every send of every process, robot 3's percepts and commands too; its
        // first arrival was slow in those runs as well).
        const std::optional<double> back = team.waitForPole3(40s, (*rejoined)->source_time);
        f.back = back ? secondsSince(up) : -1.0;
        EXPECT_TRUE(back.has_value()) << name << ": robot 3's pole did not come back";
      }
      EXPECT_TRUE(team.allRunning(&why)) << why;
    }
    finish(team, f);
    return f;
  }

  // Robot 1's mapper's rejections at the end of a run, and the run's figures kept for the table.
  static void finish(HostTeam& team, Figures& f) {
    if (const auto last = team.waitForMapper(Clock::now() + 3s, [](const auto&) { return true; })) {
      f.fromFuture = rejections(**last, "team_share_from_future");
      for (const auto& r : gdds::elements((*last)->rejections)) {
        std::ostringstream entry;
        entry << " " << gdds::stringOf(r.reason) << "=" << r.count;
        f.rejected += entry.str();
      }
    }
    figures_.push_back(f);
  }

  static inline std::string skip_;
  static inline std::unique_ptr<RobotLan> lan_;
  static inline std::vector<Figures> figures_;
};

TEST_F(MultiHost, OnOneClockOnlyTheSharesCrossAndRobot3RejoinsAfterAnOutage) {
  const Figures f = runTeam("one clock, no loss", {}, 0, true);
  EXPECT_EQ(f.fromFuture, 0U);
}

// Robot 3 runs 0.3 s ahead of robot 1 and robot 2 0.3 s behind it (offsets 0.3, 0, 0.6 s: all
// non-negative, so no world publishes negative times). Each mapper estimates its teammates'
// clock offsets from their shares' arrival (team::ClockOffsets) and judges ages in its own
// clock; judged on the sender's stamp alone, robot 3's shares were refused as from_future.
TEST_F(MultiHost, ClockOffsetsOfAThirdOfASecondChangeNothing) {
  const Figures f = runTeam("clocks +-0.3 s, no loss", {0.3, 0.0, 0.6}, 0, true);
  EXPECT_EQ(f.fromFuture, 0U);
}

TEST_F(MultiHost, TenPercentLossStillBringsRobot3sPoleAndItsReturn) {
  runTeam("one clock, 10 % loss", {}, 100, true);
}

}  // namespace
}  // namespace gridgaze::test
