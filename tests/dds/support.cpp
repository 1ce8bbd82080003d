#include "support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace gridgaze::dds::test {

namespace {

// Every test process uses the loopback XML (set before main, so before any participant; the
// children started by the tests inherit it). Tests never depend on the machine's network.
const bool kLoopbackConfigured = [] {
  return setenv("CYCLONEDDS_URI", "file://" GRIDGAZE_LOOPBACK_XML, 1) == 0;
}();

int millis(std::chrono::steady_clock::duration d) {
  return static_cast<int>(
      std::max<std::int64_t>(0, std::chrono::duration_cast<std::chrono::milliseconds>(d).count()));
}

}  // namespace

std::string helperPath() {
  return GRIDGAZE_DDS_TEST_HELPER;
}
// Only the inspect tests are built with gridgaze-inspect (services/tools).
#ifdef GRIDGAZE_INSPECT
std::string inspectPath() {
  return GRIDGAZE_INSPECT;
}
#endif

Child::Child(const std::vector<std::string>& argv) {
  (void)kLoopbackConfigured;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "pipe2");
  }
  std::vector<char*> args;
  for (const auto& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) {
    throw std::system_error(errno, std::generic_category(), "fork");
  }
  if (pid_ == 0) {
    // In the child only async-signal-safe calls until exec (the parent has threads).
    dup2(fds[1], STDOUT_FILENO);
    // Cyclone's sockets of the parent must not live on in the child.
    syscall(SYS_close_range, 3U, ~0U, 0U);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  out_ = fds[0];
}

Child::~Child() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  if (out_ >= 0) {
    close(out_);
  }
}

std::optional<std::string> Child::readLine(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    if (eof_) {
      return std::nullopt;
    }
    pollfd p{out_, POLLIN, 0};
    const int ready = poll(&p, 1, millis(deadline - std::chrono::steady_clock::now()));
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      return std::nullopt;  // timeout
    }
    char chunk[4096];
    const ssize_t n = read(out_, chunk, sizeof chunk);
    if (n <= 0) {
      eof_ = true;
    } else {
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }
}

std::string Child::readAll(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string all;
  while (auto line = readLine(std::chrono::duration_cast<std::chrono::milliseconds>(
             deadline - std::chrono::steady_clock::now()))) {
    all += *line + "\n";
  }
  all += buffer_;
  buffer_.clear();
  return all;
}

void Child::kill(int signal) {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, signal);
  }
}

std::optional<int> Child::wait(std::chrono::milliseconds timeout) {
  if (reaped_) {
    return std::nullopt;
  }
  // A pidfd becomes readable when the child exits: a bounded wait without polling waitpid.
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  if (pidfd >= 0) {
    pollfd p{pidfd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(timeout.count()));
    close(pidfd);
    if (ready <= 0) {
      return std::nullopt;
    }
  }
  int status = 0;
  if (waitpid(pid_, &status, 0) != pid_) {
    return std::nullopt;
  }
  reaped_ = true;
  return status;
}

}  // namespace gridgaze::dds::test
