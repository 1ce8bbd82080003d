// gridgaze-team: runs a team on this machine, each service its own process on loopback:
// gridgaze-world and, per robot, gridgaze-mapper and gridgaze-gaze, with
// config/cyclonedds-loopback.xml. Shows progress once a second (time, each robot's cycle rates
// and map state), stops after --seconds or on Ctrl-C, ends every process it started (SIGTERM,
// then SIGKILL after a grace period) and leaves logs and the final maps as PNGs in --out.
//   subscribes  gridgaze/status, gridgaze/occupancy_map, gridgaze/entropy_map, gridgaze/gaze_feed
//               and gridgaze/gaze_command of every robot of the team (the last three for the
//               pictures: entropy map, pose estimate, ball, teammates, opponents, gaze target)
// Flags: --seconds N, --out DIR (default out/team), --robots N (default 3), --scenario FILE,
// --mapping FILE, --gaze FILE, --team T, --domain D, --secure DIR.
// --secure DIR runs the team with DDS Security, DIR made by services/security/make-team-certs:
// each process gets its own identity (robot<R> for a robot's mapper and gaze, world for the
// simulator, tools for this launcher) as a second entry of CYCLONEDDS_URI.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/entropy_map.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "grid/map_rendering.hpp"
#include "service/options.hpp"

namespace {

namespace fs = std::filesystem;
namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;

struct Child {
  std::string name;
  pid_t pid = -1;
  bool running = false;
  int exitStatus = 0;
};

fs::path binaryDirectory() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : self.parent_path();
}

// The launcher's environment with CYCLONEDDS_URI set to `uri` (a child's identity in --secure
// mode). Built before fork: between fork and exec a child of a threaded process may only make
// async-signal-safe calls, which setenv is not.
std::vector<std::string> environmentWith(const std::string& uri) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "CYCLONEDDS_URI=", 15) != 0) {
      env.emplace_back(*e);
    }
  }
  env.push_back("CYCLONEDDS_URI=" + uri);
  return env;
}

// Starts `arguments` with stdout and stderr going to `log`, in environment `env` (empty: the
// launcher's own); signals are unblocked in the child (the launcher blocks SIGINT/SIGTERM to
// turn them into a guard condition).
Child spawn(const std::string& name, const std::vector<std::string>& arguments, const fs::path& log,
            const std::vector<std::string>& env = {}) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& e : env) {
    envp.push_back(const_cast<char*>(e.c_str()));
  }
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("fork failed for " + name + ": " + std::strerror(errno));
  }
  if (pid == 0) {
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_UNBLOCK, &all, nullptr);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    if (env.empty()) {
      execv(argv[0], argv.data());
    } else {
      execve(argv[0], argv.data(), envp.data());
    }
    std::perror("execv");
    _exit(127);
  }
  return {name, pid, true, 0};
}

// Reaps children that ended; returns the names of those that ended on their own.
std::vector<std::string> reap(std::vector<Child>& children) {
  std::vector<std::string> ended;
  for (Child& c : children) {
    if (!c.running) {
      continue;
    }
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      c.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      ended.push_back(c.name);
    }
  }
  return ended;
}

// SIGTERM to every child still running, SIGKILL to those still there after the grace period.
void stopAll(std::vector<Child>& children, std::chrono::seconds grace) {
  for (Child& c : children) {
    if (c.running) {
      kill(c.pid, SIGTERM);
    }
  }
  const auto deadline = Clock::now() + grace;
  while (Clock::now() < deadline) {
    reap(children);
    bool any = false;
    for (const Child& c : children) {
      any = any || c.running;
    }
    if (!any) {
      return;
    }
    usleep(20000);
  }
  for (Child& c : children) {
    if (c.running) {
      std::cerr << "gridgaze-team: " << c.name << " did not stop on SIGTERM, killing it\n";
      kill(c.pid, SIGKILL);
      int status = 0;
      waitpid(c.pid, &status, 0);
      c.running = false;
      c.exitStatus = 128 + SIGKILL;
    }
  }
}

// Ends every child still running when the launcher leaves, also through an exception.
struct ChildGroup {
  std::vector<Child> list;
  ChildGroup() = default;
  ChildGroup(const ChildGroup&) = delete;
  ChildGroup& operator=(const ChildGroup&) = delete;
  ~ChildGroup() { stopAll(list, std::chrono::seconds(5)); }
};

// What the launcher was asked to run, its paths resolved.
struct TeamPlan {
  gridgaze::service::ServiceOptions options;  // --team and --domain among them
  double seconds = -1.0;                      // wall-clock; negative: until Ctrl-C
  int robots = 3;
  fs::path out;
  fs::path bin;  // where gridgaze-world, -mapper and -gaze are
  std::string scenario;
  std::string mapping;
  std::string gaze;
};

// Parses the command line; creates --out and its logs folder.
TeamPlan parsePlan(int argc, char** argv) {
  TeamPlan plan;
  plan.options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-team",
      {{"seconds", true, "run this long (wall-clock seconds), default until Ctrl-C"},
       {"out", true, "directory for logs and final maps (default out/team)"},
       {"robots", true, "robots in the team, 1 to 16 (default 3)"},
       {"scenario", true, "scenario for gridgaze-world (default config/scenarios/team.yaml)"},
       {"mapping", true, "mapping parameters (default config/mapping.yaml)"},
       {"gaze", true, "gaze parameters (default config/gaze.yaml)"},
       {"secure", true,
        "DDS Security: the folder services/security/make-team-certs made for this team"}},
      {.team = true, .robot = false, .config = false, .domain = true});
  const gridgaze::service::ServiceOptions& options = plan.options;
  plan.seconds = options.number("seconds", -1.0, 0.0);
  plan.robots = static_cast<int>(options.integer("robots", 3, gridgaze::service::kMinRobotNumber,
                                                 gridgaze::service::kMaxRobotNumber));
  plan.out = options.value("out").value_or("out/team");
  fs::create_directories(plan.out / "logs");
  plan.bin = binaryDirectory();
  plan.scenario =
      gridgaze::service::configPath(options.value("scenario").value_or("scenarios/team.yaml"));
  plan.mapping = gridgaze::service::configPath(options.value("mapping").value_or("mapping.yaml"));
  plan.gaze = gridgaze::service::configPath(options.value("gaze").value_or("gaze.yaml"));
  return plan;
}

// The DDS identity of each process. CYCLONEDDS_URI names the transport (the loopback XML unless
// the caller set one); with --secure each process also gets its own identity from the folder
// make-team-certs made, "<transport XML>,file://<DIR>/<identity>.xml": robot<R> for a robot's
// mapper and gaze, world for the simulator, tools for this launcher.
class Identities {
 public:
  // Sets this process's CYCLONEDDS_URI. Throws UsageError when --secure lacks an identity.
  explicit Identities(const TeamPlan& plan) {
    if (std::getenv("CYCLONEDDS_URI") == nullptr) {
      const std::string xml = gridgaze::service::configPath("cyclonedds-loopback.xml");
      setenv("CYCLONEDDS_URI", ("file://" + fs::absolute(xml).string()).c_str(), 1);
    }
    transport_ = std::getenv("CYCLONEDDS_URI");
    const auto dir = plan.options.value("secure");
    if (!dir) {
      return;
    }
    secure_ = fs::absolute(*dir);
    requireIdentities(plan);
    // This launcher reads the team's status and maps as a team tool.
    setenv("CYCLONEDDS_URI", uriOf("tools").c_str(), 1);
  }

  // The environment of a child running as `identity`; empty (the launcher's own) unsecured.
  std::vector<std::string> environmentOf(const std::string& identity) const {
    return secure_ ? environmentWith(uriOf(identity)) : std::vector<std::string>{};
  }
  const std::optional<fs::path>& secureFolder() const { return secure_; }

 private:
  std::string uriOf(const std::string& identity) const {
    return transport_ + ",file://" + (*secure_ / (identity + ".xml")).string();
  }

  void requireIdentities(const TeamPlan& plan) const {
    std::vector<std::string> identities{"tools", "world"};
    for (int r = 1; r <= plan.robots; ++r) {
      identities.push_back("robot" + std::to_string(r));
    }
    for (const std::string& identity : identities) {
      if (!fs::exists(*secure_ / (identity + ".xml"))) {
        throw gridgaze::service::UsageError(
            "--secure " + secure_->string() + ": no " + identity +
            ".xml there; make the team's certificates with services/security/make-team-certs "
            "--team " +
            std::to_string(plan.options.team) + " --robots " + std::to_string(plan.robots) +
            " --out " + secure_->string());
      }
    }
  }

  std::string transport_;
  std::optional<fs::path> secure_;
};

// Starts gridgaze-world and each robot's gridgaze-mapper and gridgaze-gaze, their logs in
// out/logs, and says so on stdout.
void startTeam(const TeamPlan& plan, const Identities& identities, std::vector<Child>& children) {
  const std::string team = std::to_string(plan.options.team);
  const std::string domain = std::to_string(plan.options.domain);
  const fs::path logs = plan.out / "logs";
  auto common = [&](std::vector<std::string> a) {
    a.insert(a.end(), {"--team", team, "--domain", domain});
    return a;
  };
  children.push_back(
      spawn("world", common({(plan.bin / "gridgaze-world").string(), "--scenario", plan.scenario}),
            logs / "world.log", identities.environmentOf("world")));
  for (int r = 1; r <= plan.robots; ++r) {
    const std::string robot = std::to_string(r);
    children.push_back(spawn("mapper" + robot,
                             common({(plan.bin / "gridgaze-mapper").string(), "--robot", robot,
                                     "--config", plan.mapping}),
                             logs / ("mapper" + robot + ".log"),
                             identities.environmentOf("robot" + robot)));
    children.push_back(spawn(
        "gaze" + robot,
        common({(plan.bin / "gridgaze-gaze").string(), "--robot", robot, "--config", plan.gaze}),
        logs / ("gaze" + robot + ".log"), identities.environmentOf("robot" + robot)));
  }
  std::cout << "gridgaze-team: team " << team << ", " << plan.robots << " robots, domain " << domain
            << ", logs in " << logs.string()
            << (identities.secureFolder()
                    ? ", DDS Security from " + identities.secureFolder()->string()
                    : std::string())
            << "\n";
}

// The launcher's own DDS side: a team tool (robot 0) reading every robot's status and map, and
// woken by SIGINT/SIGTERM through a guard condition. Call gdds::blockStopSignals() first.
struct LauncherDds {
  explicit LauncherDds(const gridgaze::service::ServiceOptions& options)
      : participant({.domain = options.domain,
                     .id = {.team = options.team, .robot = 0},
                     .service = "team"}),
        statuses(gdds::makeTeamReader<gdds::TopicId::Status>(participant)),
        maps(gdds::makeTeamReader<gdds::TopicId::OccupancyMap>(participant)),
        entropyMaps(gdds::makeTeamReader<gdds::TopicId::EntropyMap>(participant)),
        feeds(gdds::makeTeamReader<gdds::TopicId::GazeFeed>(participant)),
        commands(gdds::makeTeamReader<gdds::TopicId::GazeCommand>(participant)),
        stop(participant),
        stopOnSignal(stop),
        waitset(participant) {
    waitset.attach(stop.handle(), 0);
  }

  gdds::Participant participant;
  gdds::Reader<gridgaze_ServiceStatus> statuses;
  gdds::Reader<gridgaze_Grid> maps;
  gdds::Reader<gridgaze_Grid> entropyMaps;
  gdds::Reader<gridgaze_GazeFeed> feeds;
  gdds::Reader<gridgaze_GazeCommand> commands;
  gdds::GuardCondition stop;
  gdds::StopOnSignal stopOnSignal;
  gdds::WaitSet waitset;
};

// A robot's last map as a picture (issue 18 item 4): the OccupancyGridMap in grey or the
// EntropyGridMap in inferno colours (0 to 1.5 bits: an unknown cell's 1 bit is orange, the
// objects' peaks saturate), at 4 pixels per cell, with the field lines, the robot's pose
// estimate, ball, gaze target, teammates and opponents as its gaze last knew them (the world
// publishes no truth), a 1 m scale bar, a caption and a legend with the colour bar.
bool writeMapPng(const gridgaze_Grid& sample, const grid::RobotOverlay& overlay,
                 const fs::path& path) {
  std::vector<float> values;
  if (gdds::validate(sample) || gdds::gridValues(sample, values)) {
    return false;
  }
  const bool entropy = sample.kind == gridgaze_GRID_ENTROPY;
  constexpr float kEntropyBarBits = 1.5F;
  const grid::GridMapBase geometry = gdds::gridGeometry(sample);
  grid::MapImage image = [&] {
    if (!entropy) {
      return grid::renderValues(values, geometry);
    }
    for (float& v : values) {
      v *= static_cast<float>(gdds::kEntropyMapFullScale);  // back to bits
    }
    return grid::renderValuesColour(values, geometry, kEntropyBarBits);
  }();
  grid::drawFieldLines(image, grid::FieldGeometry{});
  grid::drawRobotOverlay(image, overlay);
  grid::drawScaleBar(image);
  std::ostringstream caption;
  caption << "robot " << sample.robot << (entropy ? " EntropyGridMap" : " OccupancyGridMap")
          << ", t = " << std::fixed << std::setprecision(1) << sample.source_time << " s";
  grid::drawCaption(image, caption.str());
  return grid::writeImage(
      grid::withLegend(image, entropy ? grid::ColourBar::Entropy : grid::ColourBar::Occupancy,
                       kEntropyBarBits, overlay),
      path.string());
}

// What the launcher knows of the team: per robot (0: the world) the cycle counts and stats of
// its services' latest status, and each robot's latest occupancy map.
class TeamView {
 public:
  void takeStatuses(gdds::Reader<gridgaze_ServiceStatus>& reader) {
    for (auto& received : reader.take(64)) {
      if (!received.valid() || gdds::validate(*received.sample)) {
        continue;
      }
      const gridgaze_ServiceStatus& s = *received.sample;
      RobotView& view = robots_[s.robot];
      const std::string service(gdds::stringOf(s.service));
      view.cycles[service] = s.cycles;
      for (const auto& stat : gdds::elements(s.stats)) {
        view.stats[service + "/" + std::string(gdds::stringOf(stat.name))] = stat.value;
      }
    }
  }

  void takeMaps(gdds::Reader<gridgaze_Grid>& reader, bool entropy = false) {
    for (auto& received : reader.take(16)) {
      if (received.valid()) {
        const int robot = received.sample->robot;
        (entropy ? lastEntropyMaps_ : lastMaps_)
            .insert_or_assign(robot, std::move(received.sample));
      }
    }
  }

  // What the pictures draw over the maps: the newest feed's pose, ball and objects, the newest
  // command's target.
  void takeOverlays(gdds::Reader<gridgaze_GazeFeed>& feeds,
                    gdds::Reader<gridgaze_GazeCommand>& commands) {
    for (auto& received : feeds.take(64)) {
      if (!received.valid() || gdds::validate(*received.sample)) {
        continue;
      }
      const gridgaze_GazeFeed& f = *received.sample;
      grid::RobotOverlay& o = overlays_[f.robot];
      o.estimate =
          grid::Pose2{f.robot_state.pose.x, f.robot_state.pose.y, f.robot_state.pose.theta};
      o.ball.reset();
      if (f.ball.validity > 0.0) {
        o.ball = Eigen::Vector2d(f.ball.position.x, f.ball.position.y);
      }
      o.teammates.clear();
      o.opponents.clear();
      for (const auto& object : gdds::elements(f.objects)) {
        const grid::MapObjectKind kind = grid::guidKind(object.guid);
        const Eigen::Vector2d at(object.position.x, object.position.y);
        if (kind == grid::MapObjectKind::Teammate) {
          o.teammates.push_back(at);
        } else if (kind == grid::MapObjectKind::Opponent) {
          o.opponents.push_back(at);
        }
      }
    }
    for (auto& received : commands.take(64)) {
      if (received.valid() && !gdds::validate(*received.sample)) {
        overlays_[received.sample->robot].gazeTarget =
            Eigen::Vector2d(received.sample->target.x, received.sample->target.y);
      }
    }
  }

  // One line of progress, "t=12s | world 30 Hz latency 900 us (largest hop mapper_gaze 400 us) |
  // robot1 map 30 Hz gaze 30 Hz occ 85 | ...": the rates are the cycles since the previous line,
  // which is meant to be a second ago.
  std::string progressLine(double elapsedSeconds) {
    std::ostringstream line;
    line << "t=" << std::fixed << std::setprecision(0) << elapsedSeconds << "s";
    for (auto& [robot, view] : robots_) {
      if (robot == 0) {
        line << " | world " << view.cyclesSinceLastLine("world") << " Hz";
        view.appendStat(line, "world/latency_us_median", " latency ", " us");
        view.appendLargestHop(line);
      } else {
        line << " | robot" << robot << " map " << view.cyclesSinceLastLine("mapper") << " Hz gaze "
             << view.cyclesSinceLastLine("gaze") << " Hz";
        view.appendStat(line, "mapper/occupied_cells", " occ ", "");
      }
      view.lastCycles = view.cycles;
    }
    return line.str();
  }

  // Writes each robot's last maps into `out` as robot<R>-occupancy.png and robot<R>-entropy.png.
  void writeMaps(const fs::path& out) const {
    for (const bool entropy : {false, true}) {
      for (const auto& [robot, sample] : entropy ? lastEntropyMaps_ : lastMaps_) {
        const fs::path png =
            out / ("robot" + std::to_string(robot) + (entropy ? "-entropy.png" : "-occupancy.png"));
        const auto overlay = overlays_.find(robot);
        if (writeMapPng(*sample,
                        overlay != overlays_.end() ? overlay->second : grid::RobotOverlay{}, png)) {
          std::cout << "gridgaze-team: wrote " << png.string() << "\n";
        }
      }
    }
  }

 private:
  // One robot's services as their latest status reports tell them.
  struct RobotView {
    std::map<std::string, std::uint64_t> cycles;  // by service
    std::map<std::string, std::uint64_t> lastCycles;
    std::map<std::string, std::uint64_t> stats;  // "service/stat" → value

    std::uint64_t cyclesSinceLastLine(const std::string& service) {
      return cycles[service] - lastCycles[service];
    }
    void appendStat(std::ostream& line, const std::string& key, const char* label,
                    const char* unit) const {
      if (const auto it = stats.find(key); it != stats.end()) {
        line << label << it->second << unit;
      }
    }
    // The hop of the world's latency (issue 22 item 5) with the largest median: " (mapper_gaze
    // 700 us)"; nothing before the world has timed a hop.
    void appendLargestHop(std::ostream& line) const {
      const std::string prefix = "world/hop_";
      const std::string suffix = "_us_median";
      std::string largest;
      std::uint64_t value = 0;
      for (const auto& [key, v] : stats) {
        if (key.starts_with(prefix) && key.ends_with(suffix) && v >= value && v > 0) {
          largest = key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
          value = v;
        }
      }
      if (!largest.empty()) {
        line << " (largest hop " << largest << " " << value << " us)";
      }
    }
  };

  std::map<int, RobotView> robots_;
  std::map<int, gdds::Sample<gridgaze_Grid>> lastMaps_;
  std::map<int, gdds::Sample<gridgaze_Grid>> lastEntropyMaps_;
  std::map<int, grid::RobotOverlay> overlays_;
};

// Watches the team until --seconds passed or a stop signal came, printing a progress line a
// second; returns how many children ended on their own meanwhile.
int superviseTeam(const TeamPlan& plan, LauncherDds& dds, std::vector<Child>& children,
                  TeamView& view) {
  const auto started = Clock::now();
  auto nextReport = started + std::chrono::seconds(1);
  int failures = 0;
  while (!dds.stop.triggered()) {
    const auto now = Clock::now();
    if (plan.seconds >= 0.0 && now - started >= std::chrono::duration<double>(plan.seconds)) {
      break;
    }
    for (const std::string& ended : reap(children)) {
      std::cerr << "gridgaze-team: " << ended << " ended unexpectedly (see its log)\n";
      ++failures;
    }
    view.takeStatuses(dds.statuses);
    view.takeMaps(dds.maps);
    view.takeMaps(dds.entropyMaps, true);
    view.takeOverlays(dds.feeds, dds.commands);
    if (now >= nextReport) {
      std::cout << view.progressLine(std::chrono::duration<double>(now - started).count())
                << std::endl;
      nextReport += std::chrono::seconds(1);
    }
    dds.waitset.wait(std::chrono::milliseconds(100));
  }
  return failures;
}

// Names every child that exited with a failure; returns how many did.
int reportFailedExits(const std::vector<Child>& children) {
  int failures = 0;
  for (const Child& c : children) {
    if (c.exitStatus != 0) {
      std::cerr << "gridgaze-team: " << c.name << " exited with " << c.exitStatus << "\n";
      ++failures;
    }
  }
  return failures;
}

int run(int argc, char** argv) {
  const TeamPlan plan = parsePlan(argc, argv);
  const Identities identities(plan);
  gdds::blockStopSignals();
  LauncherDds dds(plan.options);
  ChildGroup group;  // declared after the DDS side: the children are stopped first
  startTeam(plan, identities, group.list);
  TeamView view;
  int failures = superviseTeam(plan, dds, group.list, view);
  std::cout << "gridgaze-team: stopping" << std::endl;
  view.takeMaps(dds.maps);
  stopAll(group.list, std::chrono::seconds(5));
  view.writeMaps(plan.out);
  failures += reportFailedExits(group.list);
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::commandLineMain("gridgaze-team", argc, argv, run);
}
