// Hostile peers against a running team on loopback (issue 17 items 2 and 5): a participant of the
// test's own publishes into the robots' partitions what no teammate would send (floods of keys,
// oversize samples, corrupt, bomb, impostor and replayed shares, non-finite poses and times far
// from the robot's clock). Each case asserts the counter that must rise, that no map was reset
// or emptied (the mapper's clock_restarts stays, and the pole that robot sees stays occupied in
// a map made after the attack), that the RSS of every service stays within kRssBoundKb of its
// size before the case, and that the team keeps cycling; it prints the counter, RSS before and
// after and whether the maps survived, for the closing note. Scenario:
// config/scenarios/services-test.yaml, every robot has a pole in front of it (pole-N for robot N).
#include <gtest/gtest.h>
#include <zstd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "hostile_percepts.h"
#include "service/team_link.hpp"
#include "team_harness.hpp"

namespace gridgaze::test {
namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr std::uint32_t kDomain = 230;
constexpr int kRobots = 3;
// Issue 17: under each attack the RSS of every service stays within 2 MB of its size before.
constexpr long kRssBoundKb = 2048;
// The floods' keys: issue 17's 50,000 (the suite is skipped in sanitizer builds).
constexpr std::uint32_t kFloodKeys = 50000;
// Keys of team 1 that the team_share key filter admits: robots 0..kMaxTeamRobots.
constexpr std::uint32_t kAdmittedKeys = gdds::kMaxTeamRobots + 1;
// The hostile peer is not bound by the team's Internal/MaxSampleSize (it would refuse to send
// the 50 MB sample itself); the services are.
const std::string kUnboundedPeer =
    "<Internal><MaxSampleSize>2147483647B</MaxSampleSize></Internal>";

const std::vector<std::string> kServices = {"world", "mapper1", "gaze1", "mapper2",
                                            "gaze2", "mapper3", "gaze3"};

// A field of /proc/<pid>/status in kB ("VmRSS:", or "VmHWM:", the peak RSS), -1 when unreadable.
long statusKb(pid_t pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with(field)) {
      return std::stol(line.substr(field.size()));
    }
  }
  return -1;
}
long rssKb(pid_t pid) {
  return statusKb(pid, "VmRSS:");
}

std::uint64_t rejections(const gridgaze_ServiceStatus& status, const std::string& reason) {
  for (const auto& r : gdds::elements(status.rejections)) {
    if (gdds::stringOf(r.reason) == reason) {
      return r.count;
    }
  }
  return 0;
}

// One service's status key: the world is robot 0.
std::pair<int, std::string> keyOf(const std::string& name) {
  if (name == "world") {
    return {0, "world"};
  }
  return {name.back() - '0', name.substr(0, name.size() - 1)};
}

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef GRIDGAZE_SANITIZER_BUILD
    // What this suite measures, RSS within 2 MB and the rate under floods, means nothing under
    // ASan (its quarantine keeps freed memory, shadow memory grows with every allocation), and
    // ten sanitized processes took over 8 minutes of a 2-core CI run. The hostile inputs reach the
    // decoders under the sanitizers through fuzz_short, share_decoder_replay and
    // sample_validation_replay.
    GTEST_SKIP() << "skipped in sanitizer builds: RSS and rate under floods are Release figures";
#endif
  }
  static void SetUpTestSuite() {
#ifndef GRIDGAZE_SANITIZER_BUILD
    team_ = std::make_unique<LoopbackTeam>(LoopbackTeam::Options{
        .domain = kDomain, .robots = kRobots, .name = "hostile", .testConfig = kUnboundedPeer});
    team_->startAll();
    maps_.emplace(gdds::makeTeamReader<gdds::TopicId::OccupancyMap>(team_->participant()));
    obstacleMaps_.emplace(gdds::makeTeamReader<gdds::TopicId::ObstacleMap>(team_->participant()));
#endif
  }
  static void TearDownTestSuite() {
    shareAs2_.reset();
    shareOwn_.reset();
    stateAs1_.reset();
    maps_.reset();
    obstacleMaps_.reset();
    team_.reset();
  }

  // What a case compares: each service's RSS, and the newest status of each.
  struct Snapshot {
    std::map<std::string, long> rss;
    Statuses statuses;
    Clock::time_point at;
  };

  // Statuses of every service, each reported at least once from now (so the counts are fresh).
  static Snapshot snapshot() {
    Snapshot s;
    std::map<std::pair<int, std::string>, int> reports;
    Statuses statuses;
    const bool all = team_->waitForStatus(statuses, 30s, [&](const Statuses& now) {
      int fresh = 0;
      for (const auto& name : kServices) {
        const auto it = now.find(keyOf(name));
        if (it != now.end() && it->second->cycles != lastCycles_[name]) {
          lastCycles_[name] = it->second->cycles;
          ++reports[keyOf(name)];
        }
        fresh += reports[keyOf(name)] >= 1 ? 1 : 0;
      }
      return fresh == static_cast<int>(kServices.size());
    });
    EXPECT_TRUE(all) << "a service stopped reporting\n" << team_->allLogs();
    for (const auto& name : kServices) {
      s.rss[name] = rssKb(team_->child(name).pid());
    }
    s.statuses = std::move(statuses);
    s.at = Clock::now();
    return s;
  }

  static const gridgaze_ServiceStatus& status(const Snapshot& s, const std::string& name) {
    const auto it = s.statuses.find(keyOf(name));
    if (it == s.statuses.end()) {
      throw std::out_of_range("no status of " + name);
    }
    return *it->second;
  }

  // Until `name` reports rejections of `reason` reaching `count`.
  static std::uint64_t waitForRejections(const std::string& name, const std::string& reason,
                                         std::uint64_t count, std::chrono::seconds timeout) {
    Statuses statuses;
    std::uint64_t seen = 0;
    team_->waitForStatus(statuses, timeout, [&](const Statuses& s) {
      const auto it = s.find(keyOf(name));
      seen = it == s.end() ? 0 : rejections(*it->second, reason);
      return seen >= count;
    });
    return seen;
  }

  // The team's clock now: the newest source time of robot 1's ObstacleGridMap (every frame).
  static double teamTime() {
    gdds::WaitSet waitset(team_->participant());
    waitset.attach(obstacleMaps_->dataCondition(), 1);
    double time = 0.0;
    for (const auto deadline = Clock::now() + 10s; time <= 0.0 && Clock::now() < deadline;) {
      waitset.wait(500ms);
      for (auto& r : obstacleMaps_->take(64)) {
        if (r.valid() && r.sample->robot == 1) {
          time = std::max(time, r.sample->source_time);
        }
      }
    }
    return time;
  }

  // Every robot's OccupancyGridMap made after `after` (source time) shows its pole occupied.
  static bool polesStay(double after, std::string* missing) {
    std::map<int, Eigen::Vector2d> poles;
    for (int r = 1; r <= kRobots; ++r) {
      poles[r] = objectCentre(team_->scenarioPath(), "pole-" + std::to_string(r));
    }
    std::map<int, bool> seen;
    gdds::WaitSet waitset(team_->participant());
    waitset.attach(maps_->dataCondition(), 1);
    for (const auto deadline = Clock::now() + 20s;
         static_cast<int>(seen.size()) < kRobots && Clock::now() < deadline;) {
      waitset.wait(500ms);
      for (auto& r : maps_->take(64)) {
        const int robot = r.valid() ? r.sample->robot : 0;
        if (poles.contains(robot) && !gdds::validate(*r.sample) && r.sample->source_time > after &&
            maxNear(*r.sample, poles[robot]) > grid::kOccupiedThreshold) {
          seen[robot] = true;
        }
      }
    }
    for (int r = 1; r <= kRobots; ++r) {
      if (!seen.contains(r) && missing != nullptr) {
        *missing += " robot " + std::to_string(r);
      }
    }
    return static_cast<int>(seen.size()) == kRobots;
  }

  // The common checks after an attack; `counter` names what rose, for the printed line.
  static void expectSurvived(const std::string& name, const Snapshot& before,
                             const std::string& counter, long rssBoundKb = kRssBoundKb) {
    std::string missing;
    bool maps = polesStay(teamTime(), &missing);
    EXPECT_TRUE(maps) << name << ": the pole is gone from the map of" << missing << "\n"
                      << team_->allLogs();
    // Rates are cycle counts of statuses each up to a report period old: over a case of 2 s that
    // is ±50 % (a fresh clone once read the world at 36 Hz, the mappers at 18). Measured over
    // 5 s at least, it is ±20 %, inside the 60 % bound below.
    std::this_thread::sleep_until(before.at + 5s);
    const Snapshot after = snapshot();
    std::ostringstream rss;
    for (const auto& service : kServices) {
      EXPECT_TRUE(team_->child(service).running()) << service << " ended\n"
                                                   << team_->child(service).log();
      const long grown = after.rss.at(service) - before.rss.at(service);
      EXPECT_LE(grown, rssBoundKb)
          << name << ": " << service << " grew from " << before.rss.at(service) << " to "
          << after.rss.at(service) << " kB";
      rss << " " << service << " " << before.rss.at(service) << "->" << after.rss.at(service);
    }
    const double seconds = std::chrono::duration<double>(after.at - before.at).count();
    const auto rateOf = [&](const std::string& service) {
      return static_cast<double>(status(after, service).cycles - status(before, service).cycles) /
             seconds;
    };
    // The world's frame rate is the team's: 30 Hz in Release, less under a sanitizer.
    const double worldRate = rateOf("world");
    std::ostringstream cycling;
    cycling << " world " << std::lround(worldRate) << " Hz";
    for (int r = 1; r <= kRobots; ++r) {
      const std::string mapper = "mapper" + std::to_string(r);
      const auto& b = status(before, mapper);
      const auto& a = status(after, mapper);
      // No map was restarted (a clock taken for a new one), and the mapper went on cycling with
      // the world's frames (60 %: each status is up to a period old, a case lasts a few periods).
      EXPECT_EQ(statusExtra(a, "clock_restarts"), statusExtra(b, "clock_restarts"))
          << name << ": " << mapper << " restarted its maps";
      maps = maps && statusExtra(a, "clock_restarts") == statusExtra(b, "clock_restarts");
      const double rate = rateOf(mapper);
      EXPECT_GT(rate, 0.6 * worldRate)
          << name << ": " << mapper << " cycled at " << rate << " Hz, the world at " << worldRate;
      cycling << " " << mapper << " " << std::lround(rate) << " Hz";
    }
    std::cout << "[hostile] " << name << ": " << counter << "; RSS kB" << rss.str()
              << "; maps survived " << (maps ? "yes" : "NO") << ";" << cycling.str() << "\n";
  }

  static gdds::Sample<gridgaze_TeamShare> capturedShare() {
    if (!captured_) {
      auto reader = gdds::makeReader<gdds::TopicId::TeamShare>(team_->participant());
      gdds::WaitSet waitset(team_->participant());
      waitset.attach(reader.dataCondition(), 1);
      const auto deadline = Clock::now() + 20s;
      while (!captured_ && Clock::now() < deadline) {
        waitset.wait(500ms);
        for (auto& r : reader.take()) {
          if (r.valid() && r.sample->robot == 2) {
            captured_ = std::move(r.sample);
          }
        }
      }
    }
    if (!captured_) {
      throw std::runtime_error("robot 2 shared nothing in 20 s");
    }
    const team::TeamShare share = service::fromDds(**captured_);
    return service::toDds(share);
  }

  static gdds::Writer<gridgaze_TeamShare>& shareAs2() {
    if (!shareAs2_) {
      shareAs2_.emplace(
          gdds::makeWriter<gdds::TopicId::TeamShare>(team_->participant(), gdds::RobotId{1, 2}));
      EXPECT_TRUE(shareAs2_->waitForReaders(kRobots, 10s));
    }
    return *shareAs2_;
  }
  static gdds::Writer<gridgaze_TeamShare>& shareOwn() {
    if (!shareOwn_) {
      shareOwn_.emplace(gdds::makeWriter<gdds::TopicId::TeamShare>(team_->participant()));
      EXPECT_TRUE(shareOwn_->waitForReaders(kRobots, 10s));
    }
    return *shareOwn_;
  }
  static gdds::Writer<gridgaze_RobotState>& stateAs1() {
    if (!stateAs1_) {
      stateAs1_.emplace(
          gdds::makeWriter<gdds::TopicId::RobotState>(team_->participant(), gdds::RobotId{1, 1}));
      EXPECT_TRUE(stateAs1_->waitForReaders(1, 10s));
    }
    return *stateAs1_;
  }

  static inline std::unique_ptr<LoopbackTeam> team_;
  static inline std::optional<gdds::Reader<gridgaze_Grid>> maps_;          // occupancy, team-wide
  static inline std::optional<gdds::Reader<gridgaze_Grid>> obstacleMaps_;  // for the clock
  static inline std::map<std::string, std::uint64_t> lastCycles_;
  static inline std::optional<gdds::Sample<gridgaze_TeamShare>> captured_;
  // Kept until the end: a hostile writer that goes away disposes of its instances, which
  // would end robot 2's share instance in its teammates' readers (a case of its own).
  static inline std::optional<gdds::Writer<gridgaze_TeamShare>> shareAs2_;
  static inline std::optional<gdds::Writer<gridgaze_TeamShare>> shareOwn_;
  static inline std::optional<gdds::Writer<gridgaze_RobotState>> stateAs1_;
};

TEST_F(Hostile, TheTeamStartsAndEveryRobotFindsItsPole) {
  std::string missing;
  ASSERT_TRUE(polesStay(0.0, &missing)) << "no pole in the map of" << missing << "\n"
                                        << team_->allLogs();
  (void)capturedShare();  // a genuine share of robot 2, for the replay
}

// 50,000 TeamShare instances with different robot keys (issue 17's flood). Hand numbers: keys 0
// .. 49,999 of team 1; the key filter admits robots 0..kMaxTeamRobots (17 keys) and drops the
// other 49,983 before Cyclone stores them, each counted as team_share_foreign_key by every
// mapper; robots 1..16 are refused at take() as impostors (the writer sits in robot 0's
// partition), at most 16 each (a teammate's own share may replace its hostile one first).
TEST_F(Hostile, AFloodOfFiftyThousandShareKeys) {
  const Snapshot before = snapshot();
  const std::uint64_t foreign0 = rejections(status(before, "mapper1"), "team_share_foreign_key");
  const std::uint64_t impostor0 = rejections(status(before, "mapper1"), "team_share_impostor");
  auto& writer = shareOwn();
  gdds::Sample<gridgaze_TeamShare> share = capturedShare();
  const auto started = Clock::now();
  for (std::uint32_t key = 0; key < kFloodKeys; ++key) {
    share->robot = static_cast<std::uint16_t>(key);
    writer.write(*share);
  }
  const double written = std::chrono::duration<double>(Clock::now() - started).count();
  const std::uint64_t foreign = waitForRejections("mapper1", "team_share_foreign_key",
                                                  foreign0 + kFloodKeys - kAdmittedKeys, 60s);
  EXPECT_EQ(foreign - foreign0, kFloodKeys - kAdmittedKeys);
  for (int r = 2; r <= kRobots; ++r) {
    EXPECT_EQ(waitForRejections("mapper" + std::to_string(r), "team_share_foreign_key",
                                kFloodKeys - kAdmittedKeys, 30s),
              kFloodKeys - kAdmittedKeys);
  }
  const std::uint64_t impostor =
      waitForRejections("mapper1", "team_share_impostor", impostor0 + 14, 20s);
  EXPECT_GE(impostor - impostor0, 14U);
  EXPECT_LE(impostor - impostor0, 16U);
  expectSurvived(
      std::to_string(kFloodKeys) + " TeamShare keys (written in " + std::to_string(written) + " s)",
      before,
      "mapper1 team_share_foreign_key +" + std::to_string(foreign - foreign0) +
          ", team_share_impostor +" + std::to_string(impostor - impostor0));
}

// One 50 MB Percepts sample into robot 3's partition with robot 3's key: Cyclone in mapper 3
// drops it at its first fragment (Internal/MaxSampleSize 9 MiB in cyclonedds-loopback.xml,
// q_receive.c drop_oversize), before the defragmenter buffers it; nothing of it reaches the
// service (no counter can rise there), which goes on with the world's percepts.
TEST_F(Hostile, AFiftyMegabytePerceptsSample) {
  const Snapshot before = snapshot();
  // The peak RSS too: a sample that the defragmenter buffered and then freed would show there.
  const long peak0 = statusKb(team_->child("mapper3").pid(), "VmHWM:");
  // The peer's own declaration of the type (hostile_percepts.idl: unbounded), under gridgaze's
  // type name and without type information, so that it matches by name as any vendor's would.
  const dds_topic_descriptor_t& own = hostile_Percepts_desc;
  const dds_topic_descriptor_t unbounded{own.m_size,
                                         own.m_align,
                                         own.m_flagset & ~DDS_TOPIC_XTYPES_METADATA,
                                         own.m_nkeys,
                                         "gridgaze::Percepts",
                                         own.m_keys,
                                         own.m_nops,
                                         own.m_ops,
                                         own.m_meta,
                                         {nullptr, 0},
                                         {nullptr, 0},
                                         own.restrict_data_representation};
  gdds::Participant peer({.domain = kDomain, .id = {1, 3}, .service = "hostile"});
  const gdds::Endpoint endpoint = gdds::endpointFor(gdds::TopicId::Percepts, {1, 3});
  const gdds::Qos qos = gdds::writerQos(endpoint.qos);
  const dds_entity_t writer =
      dds_create_writer(peer.publisher(endpoint.partition), peer.topic(endpoint.topic, unbounded),
                        qos.get(), nullptr);
  ASSERT_GT(writer, 0) << dds_strretcode(writer);
  dds_publication_matched_status_t matched{};
  for (const auto deadline = Clock::now() + 10s;
       matched.current_count < 1 && Clock::now() < deadline;) {
    ASSERT_EQ(dds_get_publication_matched_status(writer, &matched), DDS_RETCODE_OK);
    if (matched.current_count < 1) {
      (void)teamTime();  // a bounded wait of about a status period
    }
  }
  ASSERT_GE(matched.current_count, 1) << "mapper 3 did not match the peer's percepts";
  // 40 octets per scanline in CDR: 1,310,720 scanlines are 50 MiB.
  std::vector<hostile_ScanlinePercept> lines(1310720);
  for (auto& line : lines) {
    line.kind = hostile_PERCEPT_OBSTACLE;
    line.start = {0.1, 0.0};
    line.point = {0.2, 0.0};
  }
  hostile_Percepts percepts{};
  percepts.team = 1;
  percepts.robot = 3;
  percepts.source_time = teamTime();
  percepts.scanlines._buffer = lines.data();
  percepts.scanlines._length = static_cast<std::uint32_t>(lines.size());
  percepts.scanlines._maximum = percepts.scanlines._length;
  percepts.scanlines._release = false;
  ASSERT_EQ(dds_write(writer, &percepts), DDS_RETCODE_OK);
  // The control: a small sample of the same writer with a NaN head angle reaches mapper 3 and is
  // counted, so the writer was heard; the 50 MB one before it never reached the service.
  const std::uint64_t nonFinite0 = rejections(status(before, "mapper3"), "non_finite");
  percepts.scanlines._length = 10;
  percepts.head.pan = std::nan("");
  Statuses statuses;
  std::uint64_t nonFinite = nonFinite0;
  EXPECT_TRUE(team_->waitForStatus(statuses, 20s, [&](const Statuses& s) {
    percepts.source_time = teamTime();
    (void)dds_write(writer, &percepts);
    const auto it = s.find({3, "mapper"});
    nonFinite = it == s.end() ? nonFinite0 : rejections(*it->second, "non_finite");
    return nonFinite > nonFinite0;
  })) << "the peer's percepts never reached mapper 3";
  const long peak = statusKb(team_->child("mapper3").pid(), "VmHWM:");
  EXPECT_LE(peak - peak0, kRssBoundKb) << "mapper3's peak RSS rose from " << peak0 << " kB";
  std::cout << "[hostile] 50 MB Percepts: mapper3 peak RSS (VmHWM) kB " << peak0 << "->" << peak
            << "\n";
  expectSurvived("one 50 MB Percepts sample (then a small one with a NaN head angle)", before,
                 "mapper3 non_finite +" + std::to_string(nonFinite - nonFinite0) +
                     " (the small one; the 50 MB one was dropped by Cyclone at its first "
                     "fragment, Internal/MaxSampleSize)");
  (void)dds_delete(writer);
}

// A share of robot 2's writer partition whose payload is garbage, then one whose zstd frame
// declares 8 MiB of content for a grid of a thousand cells.
TEST_F(Hostile, CorruptAndBombShares) {
  const Snapshot before = snapshot();
  const std::uint64_t corrupt0 = rejections(status(before, "mapper1"), "team_share_bad_zstd_frame");
  const std::uint64_t bomb0 =
      rejections(status(before, "mapper1"), "team_share_decompression_bomb");
  auto& writer = shareAs2();
  gdds::Sample<gridgaze_TeamShare> corrupt = capturedShare();
  corrupt->source_time = teamTime();
  corrupt->sequence_number += 1000;
  std::vector<std::uint8_t> garbage(600);
  for (std::size_t i = 0; i < garbage.size(); ++i) {
    garbage[i] = static_cast<std::uint8_t>(i * 151 + 7);
  }
  garbage[0] = 0x28;  // zstd's magic number, so that the frame is taken for one and decoded
  garbage[1] = 0xB5;
  garbage[2] = 0x2F;
  garbage[3] = 0xFD;
  gdds::assignSequence(corrupt->payload, std::span<const std::uint8_t>(garbage));
  // Robot 2's own next share replaces a sample of its instance that mapper 1 has not taken yet
  // (keep-last 1): each is sent again until counted.
  const auto sendUntilCounted = [&](gdds::Sample<gridgaze_TeamShare>& share, const char* reason,
                                    std::uint64_t was) {
    std::uint64_t now = was;
    for (int attempt = 0; attempt < 10 && now == was; ++attempt) {
      share->source_time = teamTime();
      writer.write(*share);
      now = waitForRejections("mapper1", reason, was + 1, 2s);
    }
    return now;
  };
  const std::uint64_t corrupt1 = sendUntilCounted(corrupt, "team_share_bad_zstd_frame", corrupt0);
  EXPECT_GE(corrupt1, corrupt0 + 1);

  const std::vector<std::uint8_t> content(8u << 20, 5);
  std::vector<std::uint8_t> frame(ZSTD_compressBound(content.size()));
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_contentSizeFlag, 1);
  const std::size_t size =
      ZSTD_compress2(cctx, frame.data(), frame.size(), content.data(), content.size());
  ZSTD_freeCCtx(cctx);
  ASSERT_FALSE(ZSTD_isError(size));
  frame.resize(size);
  gdds::Sample<gridgaze_TeamShare> bomb = capturedShare();
  bomb->source_time = teamTime();
  bomb->sequence_number += 2000;
  gdds::assignSequence(bomb->payload, std::span<const std::uint8_t>(frame));
  const std::uint64_t bomb1 = sendUntilCounted(bomb, "team_share_decompression_bomb", bomb0);
  EXPECT_GE(bomb1, bomb0 + 1);
  expectSurvived("a corrupt share and a zstd bomb (" + std::to_string(size) + " B declaring 8 MiB)",
                 before,
                 "mapper1 team_share_bad_zstd_frame +" + std::to_string(corrupt1 - corrupt0) +
                     ", team_share_decompression_bomb +" + std::to_string(bomb1 - bomb0));
}

// Shares naming other robots than their writer's partition, and another team.
TEST_F(Hostile, SharesNamingOtherRobotsAndTeams) {
  const Snapshot before = snapshot();
  const std::uint64_t impostor0 = rejections(status(before, "mapper1"), "team_share_impostor");
  const std::uint64_t foreign0 = rejections(status(before, "mapper1"), "team_share_foreign_key");
  auto& writer = shareOwn();
  gdds::Sample<gridgaze_TeamShare> share = capturedShare();
  // A share naming robot 3 (or 1) is an instance robot 3's (or 1's) own mapper writes too, and
  // mapper 1's reader keeps the last sample of each instance: a genuine share arriving before
  // mapper 1 took the impostor replaces it (the CI once counted one of two). So each is sent
  // again until counted; none may be counted more often than it was sent.
  std::uint64_t impostor = impostor0;
  int sent = 0;
  for (const std::uint16_t named : {std::uint16_t{3}, std::uint16_t{1}}) {  // a teammate, itself
    const std::uint64_t was = impostor;
    for (int attempt = 0; attempt < 10 && impostor == was; ++attempt) {
      share->source_time = teamTime();
      share->robot = named;
      writer.write(*share);
      ++sent;
      impostor = waitForRejections("mapper1", "team_share_impostor", was + 1, 2s);
    }
    EXPECT_GT(impostor, was) << "a share naming robot " << named << " was never counted";
  }
  EXPECT_LE(impostor - impostor0, static_cast<std::uint64_t>(sent));
  share->team = 2;  // another team: dropped by the key filter
  share->robot = 2;
  writer.write(*share);
  const std::uint64_t foreign =
      waitForRejections("mapper1", "team_share_foreign_key", foreign0 + 1, 20s);
  EXPECT_EQ(foreign - foreign0, 1U);
  expectSurvived("shares naming robots 3 and 1 from robot 0's partition, and team 2", before,
                 "mapper1 team_share_impostor +" + std::to_string(impostor - impostor0) +
                     ", team_share_foreign_key +" + std::to_string(foreign - foreign0));
}

// Robot 2's own share of some seconds ago, sent again from robot 2's partition.
TEST_F(Hostile, AReplayedShare) {
  const Snapshot before = snapshot();
  const auto replays = [](const gridgaze_ServiceStatus& s) {
    return rejections(s, "team_share_out_of_order") + rejections(s, "team_share_too_old");
  };
  const std::uint64_t replay0 = replays(status(before, "mapper1"));
  // Robot 2's next genuine share replaces the replay in mapper 1's keep-last-1 instance if it
  // arrives before mapper 1 took it: sent again until counted.
  Statuses statuses;
  std::uint64_t replay = replay0;
  for (int attempt = 0; attempt < 10 && replay == replay0; ++attempt) {
    shareAs2().write(*capturedShare());
    team_->waitForStatus(statuses, 2s, [&](const Statuses& s) {
      const auto it = s.find({1, "mapper"});
      replay = it == s.end() ? replay0 : replays(*it->second);
      return replay > replay0;
    });
  }
  EXPECT_GT(replay, replay0) << "the replay was never counted";
  expectSurvived("a replay of robot 2's share", before,
                 "mapper1 team_share_out_of_order + too_old +" + std::to_string(replay - replay0));
}

// Every rejection reason of `status` with its count.
std::map<std::string, std::uint64_t> reasons(const gridgaze_ServiceStatus& status) {
  std::map<std::string, std::uint64_t> all;
  for (const auto& r : gdds::elements(status.rejections)) {
    all[std::string(gdds::stringOf(r.reason))] = r.count;
  }
  return all;
}

// Robot states that no localization produces, one at a time into robot 1's partition with robot
// 1's key (the world's next state replaces a sample in the keep-last-1 reader within 33 ms, so
// each is sent until mapper 1 counts it): a NaN pose, a pose 10^9 m away, and source times 10^6 s
// behind and ahead of the robot's clock (issue 17's "one sample resets a robot").
TEST_F(Hostile, NonFiniteAndHugePosesAndTimesFarFromTheClock) {
  const Snapshot before = snapshot();
  auto& writer = stateAs1();
  struct Attack {
    std::string what;
    double x;
    double time;  // relative to the team's clock unless absolute
    bool absolute;
  };
  const std::vector<Attack> attacks = {{"NaN pose", std::nan(""), 0.0, false},
                                       {"pose at 10^9 m", 1.0e9, 0.0, false},
                                       {"source_time -10^6 s", 0.0, -1.0e6, true},
                                       {"source_time +10^6 s", 0.0, 1.0e6, false}};
  std::string counters;
  auto reasons0 = reasons(status(before, "mapper1"));
  std::uint64_t rejected0 = status(before, "mapper1").samples_rejected;
  for (const auto& attack : attacks) {
    gridgaze_RobotState state{};
    state.team = 1;
    state.robot = 1;
    state.localization_reliability = 0.9;
    for (int i = 0; i < 3; ++i) {
      state.covariance[4 * i] = 0.01;
    }
    state.pose = {attack.x, 0.0, 0.0};
    state.source_time = attack.absolute ? attack.time : teamTime() + attack.time;
    Statuses statuses;
    std::uint64_t rejected = rejected0;
    std::map<std::string, std::uint64_t> reasons1 = reasons0;
    const bool counted = team_->waitForStatus(statuses, 10s, [&](const Statuses& s) {
      writer.write(state);
      const auto it = s.find({1, "mapper"});
      if (it != s.end()) {
        rejected = it->second->samples_rejected;
        reasons1 = reasons(*it->second);
      }
      return rejected > rejected0;
    });
    EXPECT_TRUE(counted) << attack.what << ": mapper 1 counted no rejection";
    std::string rose;
    for (const auto& [reason, count] : reasons1) {
      const auto was = reasons0.find(reason);
      if (count > (was == reasons0.end() ? 0 : was->second)) {
        rose += (rose.empty() ? "" : ", ") + reason + " +" +
                std::to_string(count - (was == reasons0.end() ? 0 : was->second));
      }
    }
    counters += (counters.empty() ? "" : "; ") + attack.what + ": " +
                (rose.empty() ? std::string("nothing") : rose);
    reasons0 = reasons1;
    rejected0 = rejected;
  }
  expectSurvived("robot states with a NaN pose, a pose at 10^9 m, times -10^6 s and +10^6 s",
                 before, "mapper1 " + counters);
}

// Last, as it leaves the mappers' RSS some 30 MB higher (the allocator keeps the pages).
// 50,000 disposes of TeamShare keys of another team, from a writer that then goes away. Cyclone's
// key filter does not see a dispose (it has no data), so each makes an instance in every mapper's
// team_share reader, kept while the writer is registered; the reader's instances are unbounded
// (a reliable reader that refuses one stalls all delivery, qos.hpp), so this is the one case whose
// memory the team cannot bound below Cyclone: kDisposeFloodBoundKb is what 50,000 cost, measured
// (31 MB), with room. Counted as team_share_foreign_key when take() hands out the instances'
// ends; freed when the writer is gone.
constexpr long kDisposeFloodBoundKb = 48 * 1024;

TEST_F(Hostile, AFloodOfFiftyThousandDisposes) {
  const Snapshot before = snapshot();
  const std::uint64_t foreign0 = rejections(status(before, "mapper1"), "team_share_foreign_key");
  std::optional<gdds::Writer<gridgaze_TeamShare>> writer;
  writer.emplace(gdds::makeWriter<gdds::TopicId::TeamShare>(team_->participant()));
  ASSERT_TRUE(writer->waitForReaders(kRobots, 10s));
  gdds::Sample<gridgaze_TeamShare> share = capturedShare();
  share->team = 2;
  const auto started = Clock::now();
  for (std::uint32_t key = 0; key < kFloodKeys; ++key) {
    share->robot = static_cast<std::uint16_t>(key);
    writer->dispose(*share);
  }
  const double written = std::chrono::duration<double>(Clock::now() - started).count();
  const std::uint64_t foreign =
      waitForRejections("mapper1", "team_share_foreign_key", foreign0 + kFloodKeys, 60s);
  EXPECT_EQ(foreign - foreign0, kFloodKeys);
  const Snapshot flooded = snapshot();
  writer.reset();
  std::ostringstream peak;
  for (const auto& service : kServices) {
    const long grown = flooded.rss.at(service) - before.rss.at(service);
    EXPECT_LE(grown, kDisposeFloodBoundKb) << service;
    peak << " " << service << " +" << grown;
  }
  std::cout << "[hostile] " << kFloodKeys << " disposes: RSS kB grown while the writer lives"
            << peak.str() << "\n";
  expectSurvived(std::to_string(kFloodKeys) + " disposes of team 2's TeamShare keys (written in " +
                     std::to_string(written) + " s), writer then deleted",
                 before, "mapper1 team_share_foreign_key +" + std::to_string(foreign - foreign0),
                 kDisposeFloodBoundKb);
}

TEST_F(Hostile, EveryProcessExitsZeroOnSigterm) {
  std::string why;
  EXPECT_TRUE(team_->stopAll(&why)) << why;
}

}  // namespace
}  // namespace gridgaze::test
