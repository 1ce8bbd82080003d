#include "dds/shutdown.hpp"

#include <pthread.h>

#include <csignal>
#include <system_error>

#include "dds/waitset.hpp"

namespace gridgaze::dds {

namespace {

// SIGUSR1 is how the destructor ends the helper thread; it is blocked like the stop signals so
// that it is only ever taken by sigwait.
sigset_t signalSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);
  return set;
}

}  // namespace

void blockStopSignals() {
  const sigset_t set = signalSet();
  if (const int rc = pthread_sigmask(SIG_BLOCK, &set, nullptr); rc != 0) {
    throw std::system_error(rc, std::generic_category(), "pthread_sigmask");
  }
}

StopOnSignal::StopOnSignal(GuardCondition& stop) {
  blockStopSignals();  // harmless when done already; the helper thread inherits the mask
  thread_ = std::thread([&stop] {
    const sigset_t set = signalSet();
    for (;;) {
      int signal = 0;
      if (sigwait(&set, &signal) != 0 || signal == SIGUSR1) {
        return;
      }
      try {
        stop.trigger();
      } catch (...) {  // nothing to report to; the loop will not wake, the next signal retries
      }
    }
  });
}

StopOnSignal::~StopOnSignal() {
  // The thread runs until it takes this SIGUSR1, so it is certainly alive to receive it.
  pthread_kill(thread_.native_handle(), SIGUSR1);
  thread_.join();
}

}  // namespace gridgaze::dds
