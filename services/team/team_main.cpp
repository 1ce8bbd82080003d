// gridgaze-team: runs a team on this machine, each service its own process on loopback:
// gridgaze-world and, per robot, gridgaze-mapper and gridgaze-gaze, with
// config/cyclonedds-loopback.xml. Shows progress once a second (time, each robot's cycle rates
// and map state), stops after --seconds or on Ctrl-C, ends every process it started (SIGTERM,
// then SIGKILL after a grace period) and leaves logs and the final maps as PNGs in --out.
//   subscribes  gridgaze/status and gridgaze/occupancy_map of every robot of the team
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
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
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

struct RobotView {
  std::map<std::string, std::uint64_t> cycles;  // by service
  std::map<std::string, std::uint64_t> lastCycles;
  std::map<std::string, std::uint64_t> stats;  // "service/stat" → value
  std::uint64_t rejected = 0;
};

bool writeMapPng(const gridgaze_Grid& sample, const fs::path& path) {
  if (gdds::validate(sample)) {
    return false;
  }
  const std::vector<float> values = gdds::gridValues(sample);
  const int width = static_cast<int>(sample.width);
  const int height = static_cast<int>(sample.height);
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float p = values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x)];
      image.at<unsigned char>(height - 1 - y, x) =
          static_cast<unsigned char>(255.0F * (1.0F - std::clamp(p, 0.0F, 1.0F)));
    }
  }
  cv::Mat scaled;
  cv::resize(image, scaled, cv::Size(), 4.0, 4.0, cv::INTER_NEAREST);
  return cv::imwrite(path.string(), scaled);
}

int run(int argc, char** argv) {
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-team",
      {{"seconds", true, "run this long (wall-clock seconds), default until Ctrl-C"},
       {"out", true, "directory for logs and final maps (default out/team)"},
       {"robots", true, "robots in the team (default 3)"},
       {"scenario", true, "scenario for gridgaze-world (default config/scenarios/team.yaml)"},
       {"mapping", true, "mapping parameters (default config/mapping.yaml)"},
       {"gaze", true, "gaze parameters (default config/gaze.yaml)"},
       {"secure", true,
        "DDS Security: the folder services/security/make-team-certs made for this team"}});
  const double seconds = options.number("seconds", -1.0);
  const int robotCount = static_cast<int>(options.number("robots", 3.0));
  if (robotCount < 1 || robotCount > 11) {
    throw gridgaze::service::UsageError("--robots must be within [1, 11]");
  }
  const fs::path out = options.value("out").value_or("out/team");
  fs::create_directories(out / "logs");
  const fs::path bin = binaryDirectory();
  const std::string scenario =
      gridgaze::service::configPath(options.value("scenario").value_or("scenarios/team.yaml"));
  const std::string mapping =
      gridgaze::service::configPath(options.value("mapping").value_or("mapping.yaml"));
  const std::string gaze =
      gridgaze::service::configPath(options.value("gaze").value_or("gaze.yaml"));
  if (std::getenv("CYCLONEDDS_URI") == nullptr) {
    const std::string xml = gridgaze::service::configPath("cyclonedds-loopback.xml");
    setenv("CYCLONEDDS_URI", ("file://" + fs::absolute(xml).string()).c_str(), 1);
  }
  const std::string team = std::to_string(options.team);
  const std::string domain = std::to_string(options.domain);
  // --secure: each process's identity, "<transport XML>,file://<DIR>/<identity>.xml".
  const std::string transport = std::getenv("CYCLONEDDS_URI");
  std::optional<fs::path> secure;
  if (const auto dir = options.value("secure")) {
    secure = fs::absolute(*dir);
    std::vector<std::string> identities{"tools", "world"};
    for (int r = 1; r <= robotCount; ++r) {
      identities.push_back("robot" + std::to_string(r));
    }
    for (const std::string& identity : identities) {
      if (!fs::exists(*secure / (identity + ".xml"))) {
        throw gridgaze::service::UsageError(
            "--secure " + secure->string() + ": no " + identity +
            ".xml there; make the team's certificates with services/security/make-team-certs "
            "--team " +
            team + " --robots " + std::to_string(robotCount) + " --out " + secure->string());
      }
    }
    // This launcher reads the team's status and maps as a team tool.
    setenv("CYCLONEDDS_URI", (transport + ",file://" + (*secure / "tools.xml").string()).c_str(),
           1);
  }
  const auto environmentOf = [&](const std::string& identity) {
    return secure
               ? environmentWith(transport + ",file://" + (*secure / (identity + ".xml")).string())
               : std::vector<std::string>{};
  };

  gdds::blockStopSignals();
  gdds::Participant participant(
      {.domain = options.domain, .id = {.team = options.team, .robot = 0}, .service = "team"});
  auto statuses = gdds::makeTeamReader<gdds::TopicId::Status>(participant);
  auto maps = gdds::makeTeamReader<gdds::TopicId::OccupancyMap>(participant);
  gdds::GuardCondition stop(participant);
  gdds::StopOnSignal stopOnSignal(stop);
  gdds::WaitSet waitset(participant);
  waitset.attach(stop.handle(), 0);

  ChildGroup group;
  std::vector<Child>& children = group.list;
  auto common = [&](std::vector<std::string> a) {
    a.insert(a.end(), {"--team", team, "--domain", domain});
    return a;
  };
  children.push_back(spawn("world",
                           common({(bin / "gridgaze-world").string(), "--scenario", scenario}),
                           out / "logs" / "world.log", environmentOf("world")));
  for (int r = 1; r <= robotCount; ++r) {
    const std::string robot = std::to_string(r);
    children.push_back(
        spawn("mapper" + robot,
              common({(bin / "gridgaze-mapper").string(), "--robot", robot, "--config", mapping}),
              out / "logs" / ("mapper" + robot + ".log"), environmentOf("robot" + robot)));
    children.push_back(spawn("gaze" + robot,
                             common({(bin / "gridgaze-gaze").string(), "--robot", robot, "--config",
                                     gaze, "--mapping-config", mapping}),
                             out / "logs" / ("gaze" + robot + ".log"),
                             environmentOf("robot" + robot)));
  }
  std::cout << "gridgaze-team: team " << team << ", " << robotCount << " robots, domain " << domain
            << ", logs in " << (out / "logs").string()
            << (secure ? ", DDS Security from " + secure->string() : std::string()) << "\n";

  std::map<int, RobotView> views;
  std::map<int, gdds::Sample<gridgaze_Grid>> lastMaps;
  const auto started = Clock::now();
  auto nextReport = started + std::chrono::seconds(1);
  int failures = 0;
  while (!stop.triggered()) {
    const auto now = Clock::now();
    if (seconds >= 0.0 && now - started >= std::chrono::duration<double>(seconds)) {
      break;
    }
    for (const std::string& ended : reap(children)) {
      std::cerr << "gridgaze-team: " << ended << " ended unexpectedly (see its log)\n";
      ++failures;
    }
    for (auto& received : statuses.take(64)) {
      if (!received.valid() || gdds::validate(*received.sample)) {
        continue;
      }
      const gridgaze_ServiceStatus& s = *received.sample;
      RobotView& view = views[s.robot];
      const std::string service(gdds::stringOf(s.service));
      view.cycles[service] = s.cycles;
      view.rejected = s.samples_rejected;
      for (const auto& stat : gdds::elements(s.stats)) {
        view.stats[service + "/" + std::string(gdds::stringOf(stat.name))] = stat.value;
      }
    }
    for (auto& received : maps.take(16)) {
      if (received.valid()) {
        const int robot = received.sample->robot;
        lastMaps.insert_or_assign(robot, std::move(received.sample));
      }
    }
    if (now >= nextReport) {
      std::ostringstream line;
      line << "t=" << std::fixed << std::setprecision(0)
           << std::chrono::duration<double>(now - started).count() << "s";
      for (auto& [robot, view] : views) {
        if (robot == 0) {
          line << " | world " << (view.cycles["world"] - view.lastCycles["world"]) << " Hz";
          if (view.stats.count("world/latency_us_median") > 0) {
            line << " latency " << view.stats["world/latency_us_median"] << " us";
          }
        } else {
          line << " | robot" << robot << " map "
               << (view.cycles["mapper"] - view.lastCycles["mapper"]) << " Hz gaze "
               << (view.cycles["gaze"] - view.lastCycles["gaze"]) << " Hz";
          if (view.stats.count("mapper/occupied_cells") > 0) {
            line << " occ " << view.stats["mapper/occupied_cells"];
          }
        }
        view.lastCycles = view.cycles;
      }
      std::cout << line.str() << std::endl;
      nextReport += std::chrono::seconds(1);
    }
    waitset.wait(std::chrono::milliseconds(100));
  }
  std::cout << "gridgaze-team: stopping" << std::endl;
  for (auto& received : maps.take(16)) {
    if (received.valid()) {
      const int robot = received.sample->robot;
      lastMaps.insert_or_assign(robot, std::move(received.sample));
    }
  }
  stopAll(children, std::chrono::seconds(5));
  for (const auto& [robot, sample] : lastMaps) {
    const fs::path png = out / ("robot" + std::to_string(robot) + "-occupancy.png");
    if (writeMapPng(*sample, png)) {
      std::cout << "gridgaze-team: wrote " << png.string() << "\n";
    }
  }
  for (const Child& c : children) {
    if (c.exitStatus != 0) {
      std::cerr << "gridgaze-team: " << c.name << " exited with " << c.exitStatus << "\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const gridgaze::service::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gridgaze-team: " << e.what() << "\n";
    return 1;
  }
}
