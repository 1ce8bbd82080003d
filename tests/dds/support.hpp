// Shared pieces of the DDS tests: the loopback configuration, the domain id of each test (tests
// run in parallel under ctest -j and must not see each other), bounded waits for samples, and
// child processes (helper writers, gridgaze-inspect) that are always reaped.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/waitset.hpp"

namespace gridgaze::dds::test {

// One domain id per test that creates participants, 200 and up (well inside the port range of
// Cyclone's default mapping, and away from the low ids other suites tend to pick).
enum Domain : dds_domainid_t {
  kRoundTripPercepts = 200,
  kRoundTripRobotState,
  kRoundTripBall,
  kRoundTripGrid,
  kRoundTripTeamShare,
  kRoundTripGaze,
  kRoundTripParamRequest,
  kRoundTripParamReply,
  kRoundTripStatus,
  kRoundTripRosMap,
  kLatestState,
  kCommands,
  kSensorData,
  kIsolationTeams,
  kIsolationRobots,
  kKeyCheck,
  kTeamWide,
  kLiveliness,
  kGuardCondition,
  kDataCondition,
  kStopOnSignal,
  kInspectList,
  kInspectEcho,
  kLoans,
  // 224 and up belong to tests/security; ports run out above 232 (7400 + 250 · domain).
  kStatusRearm = 190,
  kWriterPartitions,
  kStatusReporterStats,
  kStatusReporterBound,
  kStatusReporterEmptyKey,
  kInspectHz,
  kInspectDelay,
  kInspectRates,
  kInspectQos,
  kInspectTypes,  // 199
};

using namespace std::chrono_literals;

// Takes samples from `reader` until `count` valid ones arrived or `timeout` passed, waiting on
// the reader's data condition in between. Invalid samples (instance state changes) are kept.
template <IdlType T>
std::vector<Received<T>> takeWithin(Participant& participant, Reader<T>& reader, std::size_t count,
                                    std::chrono::nanoseconds timeout) {
  WaitSet waitset(participant);
  waitset.attach(reader.dataCondition(), 1);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<Received<T>> received;
  std::size_t valid = 0;
  for (;;) {
    for (auto& r : reader.take()) {
      valid += r.valid() ? 1 : 0;
      received.push_back(std::move(r));
    }
    const auto now = std::chrono::steady_clock::now();
    if (valid >= count || now >= deadline) {
      return received;
    }
    (void)waitset.wait(deadline - now);
  }
}

// A child process with its stdout on a pipe. The destructor kills (SIGKILL) and reaps a child
// that is still running, so a failing test leaves nothing behind.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // The next line of the child's stdout (without '\n'), or nothing on EOF or timeout.
  std::optional<std::string> readLine(std::chrono::milliseconds timeout);
  // Everything until EOF (the child closed stdout or exited), or what came before the timeout.
  std::string readAll(std::chrono::milliseconds timeout);
  // Sends `signal` to the child (by its pid).
  void kill(int signal);
  // Waits for the child's exit (waitpid, bounded by `timeout`); its wait status, or nothing.
  std::optional<int> wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buffer_;
  bool eof_ = false;
  bool reaped_ = false;
};

std::string helperPath();
std::string inspectPath();

}  // namespace gridgaze::dds::test
