// The skeleton every gridgaze service runs on (world, mapper, gaze): its participant, its health on
// gridgaze/status, live parameters on gridgaze/param_request, and one waitset loop that calls a
// handler for each triggered condition, an optional tick at a fixed wall-clock period (the
// world's frames), publishes the status once a period and ends on SIGINT/SIGTERM. A service is
// then its readers, writers and handlers: take, convert, step its stage, convert, write.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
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
  double sourceTime_ = 0.0;
};

}  // namespace gridgaze::service
