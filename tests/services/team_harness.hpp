// A team of real gridgaze service processes on loopback, for the multi-process tests: starts
// gridgaze-world and each robot's gridgaze-mapper and gridgaze-gaze with the loopback XML (or
// another one, e.g. a lossy link) in its own DDS domain, kills and restarts them by name, and
// watches their status reports and maps with bounded waits only.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/sample.hpp"
#include "process.hpp"

namespace gridgaze::test {

inline const std::filesystem::path kBin = GRIDGAZE_BIN_DIR;
inline const std::filesystem::path kConfig = GRIDGAZE_CONFIG_DIR;

// Latest status per (robot, service).
using Statuses = std::map<std::pair<int, std::string>, dds::Sample<gridgaze_ServiceStatus>>;

// The value of the status' stat `key` (ServiceStatus.stats, StatusReporter::setStat), 0 when
// absent.
std::uint64_t statusExtra(const gridgaze_ServiceStatus& status, const std::string& key);
// Highest cell value of a raw grid sample within 0.2 m (4 cells at 5 cm) of `centre`.
float maxNear(const gridgaze_Grid& sample, const Eigen::Vector2d& centre);
// The ground-truth centre of a scenario object.
Eigen::Vector2d objectCentre(const std::filesystem::path& scenario, const std::string& name);

class LoopbackTeam {
 public:
  struct Options {
    std::uint32_t domain = 0;
    std::uint16_t team = 1;
    int robots = 3;
    std::string scenario = "services-test.yaml";  // in config/scenarios
    std::string xml = "cyclonedds-loopback.xml";  // in config/, for every process of the team
    std::string name = "team";                    // for the log folder
    // Cyclone configuration appended to `xml` for the test's own participant only (children get
    // `xml` alone), e.g. a hostile peer's that lifts the team's Internal/MaxSampleSize.
    std::string testConfig{};
  };
  explicit LoopbackTeam(const Options& options);
  // Kills whatever is still running (a failed test) and removes the logs.
  ~LoopbackTeam();
  LoopbackTeam(const LoopbackTeam&) = delete;
  LoopbackTeam& operator=(const LoopbackTeam&) = delete;

  // Extra flags for every later start of a kind of service ("world", "mapper", "gaze"), e.g. the
  // world's --lockstep.
  void addFlags(const std::string& service, const std::vector<std::string>& flags);
  // Starts the world and every robot's mapper and gaze.
  void startAll();
  // Starts one service: "world" (robot 0), "mapper" or "gaze" of `robot`; named e.g. "mapper2".
  // A service of that name that ended is replaced (a restart); its log gets a new file.
  ChildProcess& start(const std::string& service, int robot = 0);
  ChildProcess& child(const std::string& name);
  std::vector<std::unique_ptr<ChildProcess>>& children() { return children_; }

  // SIGTERM to every child still running; true when each exited 0 (failures named in `why`).
  bool stopAll(std::string* why);
  std::string allLogs() const;

  dds::Participant& participant() { return *participant_; }
  const std::filesystem::path& scenarioPath() const { return scenario_; }

  // Takes status reports into `statuses` until `done(statuses)` or the timeout.
  bool waitForStatus(Statuses& statuses, std::chrono::milliseconds timeout,
                     const std::function<bool(const Statuses&)>& done);
  // Takes robot `robot`'s grids of `topic` (occupancy or obstacle map) until `done(sample)` or
  // the timeout; returns whether it came.
  bool waitForGrid(bool occupancy, int robot, std::chrono::milliseconds timeout,
                   const std::function<bool(const gridgaze_Grid&)>& done);

 private:
  std::vector<std::string> argv(const std::string& service, int robot) const;

  Options options_;
  std::map<std::string, std::vector<std::string>> flags_;  // by kind of service
  std::filesystem::path logs_;
  std::filesystem::path scenario_;
  std::unique_ptr<dds::Participant> participant_;
  std::optional<dds::Reader<gridgaze_ServiceStatus>> statusReader_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
  std::map<std::string, int> starts_;
};

}  // namespace gridgaze::test
