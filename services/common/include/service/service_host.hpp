// The skeleton every gridgaze service runs on (world, mapper, gaze): its participant, its health on
// gridgaze/status, live parameters on gridgaze/param_request, and one waitset loop that calls a
// handler for each triggered condition, an optional tick at a fixed wall-clock period (the
// world's frames), publishes the status once a period and ends on SIGINT/SIGTERM. A service is
// then its readers, writers and handlers: take, convert, step its stage, convert, write.
// A DDS call that fails (dds::Error) in a handler, a tick or the status does not end the
// service: it is counted under "<function>_failed" (dds_write_failed, dds_take_failed, ...), the
// first of each printed with Cyclone's text, and the loop goes on; Outbox retries a failed write.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/sample.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "grid/parameter_table.hpp"
#include "pipeline/stage_report.hpp"
#include "service/options.hpp"
#include "service/parameter_service.hpp"
#include "service/status.hpp"

namespace gridgaze::service {

class ServiceHost {
 public:
  // `service` names it in gridgaze/status and gridgaze/param_request ("mapper", "gaze",
  // "world"); `id` is the robot it serves (robot 0: the whole team, as the world).
  ServiceHost(const ServiceOptions& options, std::string service, dds::RobotId id);
  ServiceHost(const ServiceHost&) = delete;
  ServiceHost& operator=(const ServiceHost&) = delete;

  dds::Participant& participant() { return participant_; }
  StatusReporter& status() { return status_; }
  const dds::RobotId& id() const { return id_; }

  // Answers gridgaze/param_request for the service with these tables (its stages').
  void serveParameters(std::vector<grid::ParameterTable*> tables);
  // `handler` runs whenever `condition` (a reader's data or status condition) triggers.
  void on(dds_entity_t condition, std::function<void()> handler);
  // What a tick did: ran (the next is due a period later), waits for something (it is tried
  // again after the next trigger), or ends the service.
  enum class Tick { Ran, Waiting, Stop };
  // `tick` runs once every `period` of the wall clock. When the service falls more than ten
  // periods behind, it skips ahead instead of racing to catch up (counted as frames_late).
  void every(std::chrono::nanoseconds period, std::function<Tick()> tick);
  // Runs just before each status publication (figures that summarise the period).
  void beforeStatus(std::function<void()> hook) { beforeStatus_ = std::move(hook); }

  // The source time of the newest data handled: stamps live parameter changes and the status.
  void setSourceTime(double time);
  double sourceTime() const { return sourceTime_; }
  // A stage's refusals of one step, counted under their reasons; its counters as stats.
  void report(std::span<const pipeline::Rejection> rejections);
  void report(const std::vector<pipeline::Statistic>& statistics);

  // The loop, until a stop signal, stop() or a tick that returns false. Publishes a last status.
  void run();
  void stop() { stop_.trigger(); }

  // Runs `f`; a dds::Error from it is counted (see above) instead of ending the service. Returns
  // whether `f` ran through.
  bool guarded(const std::function<void()>& f);
  // `retry` runs at the start of every cycle of the loop (Outbox: writes that failed).
  void onEachCycle(std::function<void()> retry) { eachCycle_.push_back(std::move(retry)); }

 private:
  std::chrono::nanoseconds timeUntilTick() const;
  void runTickIfDue();

  dds::RobotId id_;
  std::string service_;
  dds::Participant participant_;
  StatusReporter status_;
  dds::GuardCondition stop_;
  dds::StopOnSignal stopOnSignal_;
  dds::WaitSet waitset_;
  std::optional<ParameterService> parameters_;
  std::vector<std::function<void()>> handlers_;  // by waitset tag - 1
  std::function<Tick()> tick_;
  bool tickWaiting_ = false;  // the last tick waits: sleep until a trigger, do not spin
  std::chrono::steady_clock::duration period_{};
  std::chrono::steady_clock::time_point nextTick_;
  bool ended_ = false;
  std::function<void()> beforeStatus_;
  std::vector<std::function<void()>> eachCycle_;
  double sourceTime_ = 0.0;
};

// A writer that does not lose the newest sample to a transient dds_write failure (a timeout or
// out of resources): the sample is kept (the newest only; a newer send replaces it) and written
// again at the next cycle until it goes through. A sample Cyclone refuses for what it is (bad
// parameter, e.g. a sequence over its bound) would be refused again: it is counted and dropped.
// For latest-state topics the next cycle's sample would replace a kept one anyway; for commands
// it is the one that matters. `Writer` is dds::Writer<T> (a stand-in in the tests).
template <dds::IdlType T, class Writer = dds::Writer<T>>
class Outbox {
 public:
  Outbox(ServiceHost& host, Writer& writer) : host_(host), writer_(writer) {
    host.onEachCycle([this] { retry(); });
  }
  Outbox(const Outbox&) = delete;
  Outbox& operator=(const Outbox&) = delete;

  // Writes `sample` now; returns whether it went out.
  bool send(dds::Sample<T> sample) {
    pending_ = std::move(sample);
    return retry();
  }
  // Writes the kept sample, if any; returns whether nothing is left to write.
  bool retry() {
    if (!pending_) {
      return true;
    }
    bool transient = false;
    const bool written = host_.guarded([this, &transient] {
      try {
        writer_.write(**pending_);
      } catch (const dds::Error& e) {
        transient = e.code() == DDS_RETCODE_TIMEOUT || e.code() == DDS_RETCODE_OUT_OF_RESOURCES;
        throw;
      }
    });
    if (written || !transient) {
      pending_.reset();
    }
    return written;
  }
  bool pending() const { return pending_.has_value(); }

 private:
  ServiceHost& host_;
  Writer& writer_;
  std::optional<dds::Sample<T>> pending_;
};

}  // namespace gridgaze::service
