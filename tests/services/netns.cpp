#include "netns.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace gridgaze::test {

namespace {

namespace fs = std::filesystem;

std::string ipBinary() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(p, X_OK) == 0) {
      return p;
    }
  }
  return {};
}

// Runs `argv` (no shell), returns its exit status and, in `out`, its standard output.
int run(const std::vector<std::string>& argv, std::string* out = nullptr) {
  int pipefd[2];
  if (pipe(pipefd) != 0) {
    throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  }
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    dup2(pipefd[1], STDOUT_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    close(pipefd[0]);
    close(pipefd[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) {
      args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(pipefd[1]);
  std::array<char, 512> buffer{};
  ssize_t n = 0;
  while ((n = read(pipefd[0], buffer.data(), buffer.size())) > 0) {
    if (out != nullptr) {
      out->append(buffer.data(), static_cast<std::size_t>(n));
    }
  }
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv{ipBinary()};
  argv.insert(argv.end(), args.begin(), args.end());
  if (run(argv) != 0) {
    std::string command;
    for (const auto& a : argv) {
      command += a + " ";
    }
    throw std::runtime_error("failed: " + command);
  }
}

std::string tcBinary() {
  for (const char* p : {"/usr/sbin/tc", "/sbin/tc", "/usr/bin/tc", "/bin/tc"}) {
    if (access(p, X_OK) == 0) {
      return p;
    }
  }
  return {};
}

// Namespaces gg17-<pid>-* whose process is gone: left by a run that was killed (a ctest timeout
// kills without a chance to clean up), with the services it had started in them.
void removeStaleNamespaces() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/run/netns", ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("gg17-")) {
      continue;
    }
    const std::size_t dash = name.find('-', 5);
    const std::string pid = name.substr(5, dash - 5);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    if (kill(std::stoi(pid), 0) != 0 && errno == ESRCH) {
      // The services that run killed left inside (their parent died with it) go first: a
      // deleted namespace lives on while processes are in it.
      std::string pids;
      run({ipBinary(), "netns", "pids", name}, &pids);
      std::istringstream list(pids);
      for (pid_t orphan = 0; list >> orphan;) {
        kill(orphan, SIGKILL);
      }
      run({ipBinary(), "netns", "del", name});
    }
  }
}

}  // namespace

std::optional<std::string> RobotLan::unavailable() {
  if (geteuid() != 0) {
    return "needs root (network namespaces, veth, tc); CI runs it as root";
  }
  if (ipBinary().empty() || tcBinary().empty()) {
    return "needs iproute2 (ip and tc)";
  }
  const std::string probe = "gg17-" + std::to_string(getpid()) + "-probe";
  if (run({ipBinary(), "netns", "add", probe}) != 0) {
    return "cannot create a network namespace (ip netns add refused)";
  }
  run({ipBinary(), "netns", "del", probe});
  return std::nullopt;
}

RobotLan::RobotLan(int robots, const std::string& rate)
    : robots_(robots),
      prefix_("gg17-" + std::to_string(getpid())),
      lan_("gg17-" + std::to_string(getpid()) + "-lan") {
  removeStaleNamespaces();
  try {
    ip({"netns", "add", lan_});
    // No multicast snooping: without a querier on the bridge, learnt groups would time out.
    ip({"-n", lan_, "link", "add", "gg17-br", "type", "bridge", "mcast_snooping", "0"});
    ip({"-n", lan_, "link", "set", "gg17-br", "up"});
    for (int r = 1; r <= robots; ++r) {
      const std::string ns = robotNamespace(r);
      const std::string port = "gg17-b" + std::to_string(r);
      ip({"netns", "add", ns});
      ip({"-n", lan_, "link", "add", port, "type", "veth", "peer", "name", interfaceOf(r), "netns",
          ns});
      ip({"-n", lan_, "link", "set", port, "master", "gg17-br", "up"});
      ip({"-n", ns, "link", "set", "lo", "up"});
      ip({"-n", ns, "addr", "add", "10.217.0." + std::to_string(r) + "/24", "dev", interfaceOf(r)});
      ip({"-n", ns, "link", "set", interfaceOf(r), "up"});
      if (run({tcBinary(), "-n", ns, "qdisc", "add", "dev", interfaceOf(r), "root", "tbf", "rate",
               rate, "burst", "32kbit", "latency", "50ms"}) != 0) {
        throw std::runtime_error("tc qdisc add ... tbf failed on " + interfaceOf(r));
      }
    }
  } catch (...) {
    removeAll();
    throw;
  }
}

RobotLan::~RobotLan() {
  removeAll();
}

void RobotLan::removeAll() const {
  for (int r = 1; r <= robots_; ++r) {
    run({ipBinary(), "netns", "del", robotNamespace(r)});
  }
  run({ipBinary(), "netns", "del", lan_});
}

std::string RobotLan::robotNamespace(int robot) const {
  return prefix_ + "-r" + std::to_string(robot);
}

std::string RobotLan::interfaceOf(int robot) {
  return "gg17-v" + std::to_string(robot);
}

std::vector<std::string> RobotLan::inRobot(int robot, const std::vector<std::string>& env,
                                           const std::vector<std::string>& argv) const {
  std::vector<std::string> a{ipBinary(), "netns", "exec", robotNamespace(robot), "env"};
  a.insert(a.end(), env.begin(), env.end());
  a.insert(a.end(), argv.begin(), argv.end());
  return a;
}

void RobotLan::enter(int robot) const {
  const std::string path = "/run/netns/" + robotNamespace(robot);
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) {
      close(fd);
    }
    throw std::runtime_error("setns " + path + ": " + why);
  }
  close(fd);
}

std::uint64_t RobotLan::txBytes(int robot) const {
  std::string out;
  run({ipBinary(), "netns", "exec", robotNamespace(robot), "cat",
       "/sys/class/net/" + interfaceOf(robot) + "/statistics/tx_bytes"},
      &out);
  return out.empty() ? 0 : std::stoull(out);
}

void RobotLan::setLink(int robot, bool up) const {
  ip({"-n", lan_, "link", "set", "gg17-b" + std::to_string(robot), up ? "up" : "down"});
}

}  // namespace gridgaze::test
