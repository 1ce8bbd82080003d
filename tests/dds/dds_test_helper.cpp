// Helper processes of the DDS tests (started by fork + exec, never by fork alone: a forked copy
// of a process with Cyclone's threads cannot use Cyclone).
//
//   gridgaze_dds_test_helper writer DOMAIN TEAM ROBOT
//       Publishes one ServiceStatus (service "helper") as robot ROBOT of team TEAM, prints
//       "ready" and waits until killed: the liveliness test kills it with SIGKILL.
//   gridgaze_dds_test_helper stop-on-signal DOMAIN
//       Waits (at most 20 s) on a waitset with a GuardCondition that SIGTERM triggers through
//       StopOnSignal; prints "ready" first and "stopped" when the guard woke it.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dds/participant.hpp"
#include "dds/sample.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"

using namespace gridgaze::dds;

namespace {

int writer(dds_domainid_t domain, std::uint16_t team, std::uint16_t robot) {
  Participant participant({.domain = domain, .id = {team, robot}, .service = "helper"});
  auto status = makeWriter<TopicId::Status>(participant);
  Sample<gridgaze_ServiceStatus> sample;
  sample->team = team;
  sample->robot = robot;
  assignString(sample->service, "helper");
  sample->cycles = 1;
  status.write(*sample);
  std::printf("ready\n");
  std::fflush(stdout);
  // Nothing ever triggers this: the process waits for its SIGKILL without spinning.
  GuardCondition never(participant);
  WaitSet waitset(participant);
  waitset.attach(never.handle(), 0);
  for (;;) {
    (void)waitset.wait(std::chrono::hours(1));
  }
}

int stopOnSignal(dds_domainid_t domain) {
  blockStopSignals();
  Participant participant({.domain = domain, .id = {1, 0}, .service = "helper"});
  GuardCondition stop(participant);
  const StopOnSignal stopOnSignal(stop);
  WaitSet waitset(participant);
  waitset.attach(stop.handle(), 7);
  std::printf("ready\n");
  std::fflush(stdout);
  const auto woken = waitset.wait(std::chrono::seconds(20));
  if (woken.size() == 1 && woken[0] == 7 && stop.triggered()) {
    std::printf("stopped\n");
    return 0;
  }
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "writer" && argc == 5) {
      return writer(std::atoi(argv[2]), static_cast<std::uint16_t>(std::atoi(argv[3])),
                    static_cast<std::uint16_t>(std::atoi(argv[4])));
    }
    if (mode == "stop-on-signal" && argc == 3) {
      return stopOnSignal(std::atoi(argv[2]));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gridgaze_dds_test_helper: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr,
               "usage: gridgaze_dds_test_helper writer DOMAIN TEAM ROBOT | "
               "stop-on-signal DOMAIN\n");
  return 2;
}
