// DDS Security of a team (issue 9), with real certificates: services/security/make-team-certs
// creates team 1, team 2 and a rogue "team 1" (its own CAs, granting itself all of team 1's
// partitions) into a temporary folder; every participant is a gridgaze-security-probe process
// with its own identity. Each test first proves that the legitimate path works (a teammate with
// the right certificate does receive), then that the intruders' samples do not arrive, and the
// intruders report what they could do (writers created, samples written, readers matched).
// Domains 224..227, one per case; ctest runs the program as one test (security_dds).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using gridgaze::test::ChildProcess;
using namespace std::chrono_literals;

// What one probe printed (see security_probe.cpp).
struct Report {
  std::optional<int> exit;
  bool refused = false;
  long wrote = 0;
  long matched = 0;
  std::map<long, long> received;  // marker → samples
  std::string log;
  long got(long marker) const {
    const auto it = received.find(marker);
    return it == received.end() ? 0 : it->second;
  }
};

Report parseReport(std::optional<int> exit, const std::string& log) {
  Report r;
  r.exit = exit;
  r.log = log;
  std::istringstream in(log);
  for (std::string key; in >> key;) {
    if (key == "refused") {
      r.refused = true;
      std::string rest;
      std::getline(in, rest);
    } else if (key == "wrote") {
      in >> r.wrote;
    } else if (key == "matched") {
      in >> r.matched;
    } else if (key == "received") {
      long marker = 0;
      long n = 0;
      in >> marker >> n;
      r.received[marker] = n;
    }
  }
  return r;
}

// Who a probe is: no security at all, or one identity of a team's folder.
struct Identity {
  std::string folder;  // empty: unsecured
  std::string name;    // robot<R>, world, tools
};

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char pattern[] = "/tmp/gridgaze-security-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    root_ = pattern;
    const std::string script =
        std::string(GRIDGAZE_SOURCE_DIR) + "/services/security/make-team-certs";
    for (const auto& [team, folder] : {std::pair{1, "team1"}, {2, "team2"}, {1, "rogue1"}}) {
      const std::string command = script + " --team " + std::to_string(team) +
                                  " --robots 2 --out " + (root_ / folder).string() + " > " +
                                  (root_ / (std::string(folder) + ".log")).string() + " 2>&1";
      ASSERT_EQ(std::system(command.c_str()), 0) << command;
    }
  }
  // GRIDGAZE_SECURITY_KEEP=1 keeps the certificates and the probes' logs for a look.
  static void TearDownTestSuite() {
    if (std::getenv("GRIDGAZE_SECURITY_KEEP") == nullptr) {
      fs::remove_all(root_);
    } else {
      std::cout << "kept " << root_.string() << "\n";
    }
  }

  // Starts a probe as `who` with the probe arguments `args`.
  std::unique_ptr<ChildProcess> start(const Identity& who, std::vector<std::string> args) {
    std::string uri =
        "file://" + std::string(GRIDGAZE_SOURCE_DIR) + "/config/cyclonedds-loopback.xml";
    if (!who.folder.empty()) {
      uri += ",file://" + (root_ / who.folder / (who.name + ".xml")).string();
    }
    // The child inherits the environment at fork, so setting it just before is enough: the
    // cases of this program run one after the other, and nothing else here reads it.
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
    args.insert(args.begin(), GRIDGAZE_SECURITY_PROBE);
    const std::string name = (who.folder.empty() ? "unsecured" : who.folder + "-" + who.name) +
                             "-" + std::to_string(children_++);
    return std::make_unique<ChildProcess>(name, args, (root_ / (name + ".log")).string());
  }

  // Waits (bounded) for a probe to end on its own; SIGTERM when it does not.
  static Report finish(ChildProcess& child, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (child.running() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);  // polls the exit of a process, no synchronisation
    }
    return stop(child);
  }
  static Report stop(ChildProcess& child) {
    const std::optional<int> exit = child.stop(SIGTERM, 10s);  // before reading what it wrote
    return parseReport(exit, child.log());
  }

  static std::vector<std::string> probe(int domain, int robot, const std::string& topic,
                                        const std::string& role, std::vector<std::string> more) {
    std::vector<std::string> a{"--domain", std::to_string(domain),
                               "--team",   "1",
                               "--robot",  std::to_string(robot),
                               "--topic",  topic,
                               "--role",   role};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }

  static inline fs::path root_;
  int children_ = 0;
};

constexpr int kLegit = 1;
constexpr int kUnsecured = 2;
constexpr int kRogue = 3;
constexpr int kOtherTeam = 4;

// A share or percepts of team 1 reach the legitimate reader from the legitimate writer only.
void expectOnlyLegitimateArrives(const Report& reader, const Report& unsecured, const Report& rogue,
                                 const Report& otherTeam) {
  // The legitimate path works: without this the assertions below could not fail.
  EXPECT_GT(reader.got(kLegit), 0) << reader.log;
  EXPECT_EQ(reader.got(kUnsecured), 0) << reader.log;
  EXPECT_EQ(reader.got(kRogue), 0) << reader.log;
  EXPECT_EQ(reader.got(kOtherTeam), 0) << reader.log;
  // The intruders did try: the unsecured and the rogue writer wrote and matched nobody;
  // team 2's own permissions do not even let it create a writer in team 1's partition.
  EXPECT_GT(unsecured.wrote, 0) << unsecured.log;
  EXPECT_EQ(unsecured.matched, 0) << unsecured.log;
  EXPECT_GT(rogue.wrote, 0) << rogue.log;
  EXPECT_EQ(rogue.matched, 0) << rogue.log;
  EXPECT_TRUE(otherTeam.refused) << otherTeam.log;
  EXPECT_EQ(otherTeam.exit, 3) << otherTeam.log;
}

// Issue 17: what --secure deploys lets nobody sign an identity or a grant. The CA keys are in the
// separate folder only; the folder that is deployed holds every robot's own material.
TEST_F(SecurityTest, TheDeployedFolderHoldsNoCaKey) {
  const fs::path deployed = root_ / "team1";
  const fs::path cas = root_ / "team1-ca";
  std::vector<std::string> keys;
  for (const auto& entry : fs::directory_iterator(deployed)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with("_key.pem")) {
      keys.push_back(name);
    }
  }
  std::sort(keys.begin(), keys.end());
  // Each identity's own key, which its process needs, and nothing else.
  EXPECT_EQ(keys, (std::vector<std::string>{"robot1_key.pem", "robot2_key.pem", "tools_key.pem",
                                            "world_key.pem"}));
  EXPECT_TRUE(fs::exists(cas / "identity_ca_key.pem"));
  EXPECT_TRUE(fs::exists(cas / "permissions_ca_key.pem"));
  EXPECT_TRUE(fs::exists(deployed / "identity_ca.pem"));
  EXPECT_TRUE(fs::exists(deployed / "permissions_ca.pem"));
  // A CA folder inside the deployed one is refused before anything is made.
  const std::string script =
      std::string(GRIDGAZE_SOURCE_DIR) + "/services/security/make-team-certs";
  const fs::path nested = root_ / "nested";
  const std::string command = script + " --team 3 --out " + nested.string() + " --ca-dir " +
                              (nested / "ca").string() + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << command;
  EXPECT_FALSE(fs::exists(nested / "ca" / "identity_ca_key.pem"));
  EXPECT_FALSE(fs::exists(nested / "identity_ca.pem"));
}

TEST_F(SecurityTest, NobodyOutsideTheTeamInjectsAShare) {
  constexpr int kDomain = 224;
  // Robot 2 reads the team's shares; robot 1 writes its own.
  auto reader = start(
      {"team1", "robot2"},
      probe(kDomain, 2, "share", "read", {"--as-robot", "1", "--seconds", "20", "--expect", "1"}));
  auto legit = start({"team1", "robot1"},
                     probe(kDomain, 1, "share", "write", {"--marker", "1", "--seconds", "30"}));
  auto unsecured =
      start({}, probe(kDomain, 1, "share", "write", {"--marker", "2", "--seconds", "30"}));
  auto rogue = start({"rogue1", "robot1"},
                     probe(kDomain, 1, "share", "write", {"--marker", "3", "--seconds", "30"}));
  auto other = start({"team2", "robot1"},
                     probe(kDomain, 1, "share", "write", {"--marker", "4", "--seconds", "30"}));
  const Report r = finish(*reader, 25s);
  const Report l = stop(*legit);
  EXPECT_GT(l.matched, 0) << l.log;
  expectOnlyLegitimateArrives(r, stop(*unsecured), stop(*rogue), stop(*other));
}

TEST_F(SecurityTest, NobodyOutsideTheTeamInjectsAPercept) {
  constexpr int kDomain = 225;
  // Robot 1's mapper reads its percepts; the world publishes them.
  auto reader = start({"team1", "robot1"},
                      probe(kDomain, 1, "percepts", "read", {"--seconds", "20", "--expect", "1"}));
  auto legit =
      start({"team1", "world"}, probe(kDomain, 0, "percepts", "write",
                                      {"--as-robot", "1", "--marker", "1", "--seconds", "30"}));
  auto unsecured = start({}, probe(kDomain, 0, "percepts", "write",
                                   {"--as-robot", "1", "--marker", "2", "--seconds", "30"}));
  auto rogue =
      start({"rogue1", "world"}, probe(kDomain, 0, "percepts", "write",
                                       {"--as-robot", "1", "--marker", "3", "--seconds", "30"}));
  auto other =
      start({"team2", "world"}, probe(kDomain, 0, "percepts", "write",
                                      {"--as-robot", "1", "--marker", "4", "--seconds", "30"}));
  const Report r = finish(*reader, 25s);
  const Report l = stop(*legit);
  EXPECT_GT(l.matched, 0) << l.log;
  expectOnlyLegitimateArrives(r, stop(*unsecured), stop(*rogue), stop(*other));
}

TEST_F(SecurityTest, NobodyOutsideTheTeamReadsTeamData) {
  constexpr int kDomain = 226;
  auto writer = start({"team1", "robot1"},
                      probe(kDomain, 1, "share", "write", {"--marker", "1", "--seconds", "30"}));
  auto unsecured =
      start({}, probe(kDomain, 2, "share", "read", {"--as-robot", "1", "--seconds", "30"}));
  auto rogue = start({"rogue1", "robot2"},
                     probe(kDomain, 2, "share", "read", {"--as-robot", "1", "--seconds", "30"}));
  auto other = start({"team2", "robot2"},
                     probe(kDomain, 2, "share", "read", {"--as-robot", "1", "--seconds", "30"}));
  // The teammate reads (and ends 2 s after the first share); the intruders had as long.
  auto teammate = start(
      {"team1", "robot2"},
      probe(kDomain, 2, "share", "read", {"--as-robot", "1", "--seconds", "20", "--expect", "1"}));
  const Report t = finish(*teammate, 25s);
  EXPECT_GT(t.got(1), 0) << t.log;
  const Report u = stop(*unsecured);
  const Report g = stop(*rogue);
  const Report o = stop(*other);
  EXPECT_EQ(u.got(1), 0) << u.log;
  EXPECT_EQ(u.matched, 0) << u.log;
  EXPECT_EQ(g.got(1), 0) << g.log;
  EXPECT_EQ(g.matched, 0) << g.log;
  // Team 2's permissions do not let it subscribe in team 1's partition at all.
  EXPECT_TRUE(o.refused) << o.log;
  EXPECT_GT(stop(*writer).wrote, 0);
}

TEST_F(SecurityTest, ARobotCannotPublishOrReadAsAnotherRobot) {
  constexpr int kDomain = 227;
  // Control: robot 1 writes its own obstacle map, and its own gaze reads it.
  auto ownReader = start({"team1", "robot1"}, probe(kDomain, 1, "obstacle_map", "read",
                                                    {"--seconds", "20", "--expect", "1"}));
  auto own = start({"team1", "robot1"}, probe(kDomain, 1, "obstacle_map", "write",
                                              {"--marker", "1", "--seconds", "30"}));
  // Robot 1's certificate, robot 2's partition: refused when the writer (reader) is created.
  auto forgedWriter = start({"team1", "robot1"}, probe(kDomain, 1, "obstacle_map", "write",
                                                       {"--as-robot", "2", "--seconds", "5"}));
  auto forgedReader = start({"team1", "robot1"}, probe(kDomain, 1, "obstacle_map", "read",
                                                       {"--as-robot", "2", "--seconds", "5"}));
  // Nor a share in robot 2's partition: a share's partition is what names its sender to the
  // receivers (TeamShareReceiver refuses one that names another robot, team_link_test.cpp).
  auto forgedShare = start({"team1", "robot1"}, probe(kDomain, 1, "share", "write",
                                                      {"--as-robot", "2", "--seconds", "5"}));
  // Robot 1 may not publish percepts, not even its own: they are the world's.
  auto percepts =
      start({"team1", "robot1"}, probe(kDomain, 1, "percepts", "write", {"--seconds", "5"}));
  const Report r = finish(*ownReader, 25s);
  EXPECT_GT(r.got(1), 0) << r.log;
  EXPECT_GT(stop(*own).wrote, 0);
  const Report w = finish(*forgedWriter, 15s);
  EXPECT_TRUE(w.refused) << w.log;
  EXPECT_EQ(w.exit, 3) << w.log;
  EXPECT_EQ(w.wrote, 0) << w.log;
  const Report fr = finish(*forgedReader, 15s);
  EXPECT_TRUE(fr.refused) << fr.log;
  const Report fs = finish(*forgedShare, 15s);
  EXPECT_TRUE(fs.refused) << fs.log;
  EXPECT_EQ(fs.wrote, 0) << fs.log;
  const Report p = finish(*percepts, 15s);
  EXPECT_TRUE(p.refused) << p.log;
}

}  // namespace
