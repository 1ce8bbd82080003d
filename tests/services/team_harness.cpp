#include "team_harness.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>

#include "dds/convert.hpp"
#include "dds/waitset.hpp"
#include "world/world.hpp"

namespace gridgaze::test {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::uint64_t statusExtra(const gridgaze_ServiceStatus& status, const std::string& key) {
  for (const auto& s : gdds::elements(status.stats)) {
    if (gdds::stringOf(s.name) == key) {
      return s.value;
    }
  }
  return 0;
}

float maxNear(const gridgaze_Grid& sample, const Eigen::Vector2d& centre) {
  const grid::GridMapBase geometry = gdds::gridGeometry(sample);
  const std::vector<float> values = gdds::gridValues(sample);
  const grid::CellIndex c0 = geometry.worldToCell(centre);
  float best = 0.0F;
  for (int dy = -4; dy <= 4; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      const grid::CellIndex c = c0 + grid::CellIndex(dx, dy);
      if (geometry.contains(c)) {
        best = std::max(best, values[geometry.linearIndex(c.x(), c.y())]);
      }
    }
  }
  return best;
}

Eigen::Vector2d objectCentre(const fs::path& scenario, const std::string& name) {
  const world::World truth(world::loadScenario(scenario));
  for (const auto& object : truth.objects()) {
    if (object.name == name) {
      return object.footprint.centre;
    }
  }
  throw std::out_of_range("no object " + name + " in " + scenario.string());
}

LoopbackTeam::LoopbackTeam(const Options& options)
    : options_(options), scenario_(kConfig / "scenarios" / options.scenario) {
  // Every process of the team (children inherit the environment) and this one. Cyclone reads the
  // configuration when this process creates its first participant of the domain.
  const std::string uri = "file://" + (kConfig / options.xml).string();
  setenv("CYCLONEDDS_URI",
         (options.testConfig.empty() ? uri : uri + "," + options.testConfig).c_str(), 1);
  logs_ = fs::temp_directory_path() / ("gridgaze-" + options.name + "-" + std::to_string(getpid()));
  fs::create_directories(logs_);
  participant_ = std::make_unique<gdds::Participant>(gdds::ParticipantOptions{
      .domain = options.domain, .id = {options.team, 0}, .service = "test"});
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  statusReader_.emplace(gdds::makeTeamReader<gdds::TopicId::Status>(*participant_));
}

LoopbackTeam::~LoopbackTeam() {
  children_.clear();  // ChildProcess kills what still runs
  statusReader_.reset();
  participant_.reset();
  std::error_code ec;
  fs::remove_all(logs_, ec);
}

std::vector<std::string> LoopbackTeam::argv(const std::string& service, int robot) const {
  std::vector<std::string> a{(kBin / ("gridgaze-" + service)).string(), "--team",
                             std::to_string(options_.team), "--domain",
                             std::to_string(options_.domain)};
  if (service == "world") {
    a.insert(a.end(), {"--scenario", scenario_.string()});
  } else {
    a.insert(a.end(), {"--robot", std::to_string(robot), "--config",
                       (kConfig / (service == "mapper" ? "mapping.yaml" : "gaze.yaml")).string()});
  }
  if (const auto flags = flags_.find(service); flags != flags_.end()) {
    a.insert(a.end(), flags->second.begin(), flags->second.end());
  }
  return a;
}

void LoopbackTeam::addFlags(const std::string& service, const std::vector<std::string>& flags) {
  std::vector<std::string>& kept = flags_[service];
  kept.insert(kept.end(), flags.begin(), flags.end());
}

void LoopbackTeam::startAll() {
  start("world");
  for (int r = 1; r <= options_.robots; ++r) {
    start("mapper", r);
    start("gaze", r);
  }
}

ChildProcess& LoopbackTeam::start(const std::string& service, int robot) {
  const std::string name = service == "world" ? "world" : service + std::to_string(robot);
  const int n = ++starts_[name];
  std::string file = name;
  if (n > 1) {
    file += "-";
    file += std::to_string(n);
  }
  file += ".log";
  const std::string log = (logs_ / file).string();
  auto process = std::make_unique<ChildProcess>(name, argv(service, robot), log);
  for (auto& c : children_) {
    if (c->name() == name) {
      c = std::move(process);
      return *c;
    }
  }
  children_.push_back(std::move(process));
  return *children_.back();
}

ChildProcess& LoopbackTeam::child(const std::string& name) {
  for (auto& c : children_) {
    if (c->name() == name) {
      return *c;
    }
  }
  throw std::out_of_range(name);
}

bool LoopbackTeam::stopAll(std::string* why) {
  bool ok = true;
  for (auto& c : children_) {
    if (!c->running()) {
      continue;  // killed by a test
    }
    const std::optional<int> code = c->stop(SIGTERM, 10s);
    if (!code || *code != 0) {
      ok = false;
      if (why != nullptr) {
        *why += c->name() + (code ? " exited " + std::to_string(*code) : " did not stop") + "\n" +
                c->log();
      }
    }
  }
  return ok;
}

std::string LoopbackTeam::allLogs() const {
  std::string text;
  for (const auto& c : children_) {
    text += "--- " + c->name() + " ---\n" + c->log();
  }
  return text;
}

bool LoopbackTeam::waitForStatus(Statuses& statuses, std::chrono::milliseconds timeout,
                                 const std::function<bool(const Statuses&)>& done) {
  gdds::WaitSet waitset(*participant_);
  waitset.attach(statusReader_->dataCondition(), 1);
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    for (auto& r : statusReader_->take(64)) {
      if (r.valid()) {
        const int robot = r.sample->robot;
        const std::string service(gdds::stringOf(r.sample->service));
        statuses.insert_or_assign({robot, service}, std::move(r.sample));
      }
    }
    if (done(statuses)) {
      return true;
    }
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
  }
  return false;
}

bool LoopbackTeam::waitForGrid(bool occupancy, int robot, std::chrono::milliseconds timeout,
                               const std::function<bool(const gridgaze_Grid&)>& done) {
  const gdds::RobotId who{options_.team, static_cast<std::uint16_t>(robot)};
  auto reader = occupancy ? gdds::makeReader<gdds::TopicId::OccupancyMap>(*participant_, who)
                          : gdds::makeReader<gdds::TopicId::ObstacleMap>(*participant_, who);
  gdds::WaitSet waitset(*participant_);
  waitset.attach(reader.dataCondition(), 1);
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    waitset.wait(std::min<Clock::duration>(deadline - Clock::now(), 500ms));
    for (auto& r : reader.take()) {
      if (r.valid() && !gdds::validate(*r.sample) && done(*r.sample)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace gridgaze::test
