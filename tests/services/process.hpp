// A child process a test starts and must end: spawned with its output in a log file, stopped by
// its pid with SIGTERM (or killed), never left behind (the destructor kills it).
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gridgaze::test {

class ChildProcess {
 public:
  ChildProcess(std::string name, std::vector<std::string> argv, const std::string& logPath);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  bool running();
  // Sends `signal` and waits up to `timeout` for the exit; the exit status (128 + signal for a
  // signal death), or nothing when it did not end in time.
  std::optional<int> stop(int signal, std::chrono::milliseconds timeout);
  std::string log() const;

 private:
  std::string name_;
  std::string logPath_;
  pid_t pid_ = -1;
  std::optional<int> exit_;
};

}  // namespace gridgaze::test
