// Clean shutdown of a service loop on SIGINT / SIGTERM: a helper thread waits for the signal
// and triggers a GuardCondition, which wakes the loop's waitset. A signal handler could not
// do that (dds_* calls are not async-signal-safe), and a flag would need a polling loop.
//
//   int main() {
//     gridgaze::dds::blockStopSignals();            // first, before any participant exists
//     Participant participant(...);
//     GuardCondition stop(participant);
//     StopOnSignal stopOnSignal(stop);
//     waitset.attach(stop.handle(), kStop);  ...
#pragma once

#include <thread>

namespace gridgaze::dds {

class GuardCondition;

// Blocks SIGINT and SIGTERM in the calling thread, and so in every thread created after it
// (Cyclone's among them). Without this a signal may reach a Cyclone thread and end the process
// before the loop can stop cleanly.
void blockStopSignals();

class StopOnSignal {
 public:
  // `stop` must outlive this object. Requires blockStopSignals() to have been called.
  explicit StopOnSignal(GuardCondition& stop);
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  std::thread thread_;
};

}  // namespace gridgaze::dds
