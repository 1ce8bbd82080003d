#include "service/service_host.hpp"

#include <algorithm>

namespace gridgaze::service {

namespace {
using Clock = std::chrono::steady_clock;
constexpr dds_attach_t kStopTag = 0;
// The longest the loop sleeps without a trigger: the status is published on time even when no
// sample arrives.
constexpr std::chrono::milliseconds kIdleWait(200);
}  // namespace

ServiceHost::ServiceHost(const ServiceOptions& options, std::string service, dds::RobotId id)
    : id_(id),
      service_(std::move(service)),
      participant_({.domain = options.domain, .id = id, .service = service_}),
      status_(participant_, service_),
      stop_(participant_),
      stopOnSignal_(stop_),
      waitset_(participant_) {
  waitset_.attach(stop_.handle(), kStopTag);
}

void ServiceHost::serveParameters(std::vector<grid::ParameterTable*> tables) {
  parameters_.emplace(participant_, service_, std::move(tables), status_);
  on(parameters_->condition(), [this] { parameters_->handle(sourceTime_); });
}

void ServiceHost::on(dds_entity_t condition, std::function<void()> handler) {
  handlers_.push_back(std::move(handler));
  waitset_.attach(condition, static_cast<dds_attach_t>(handlers_.size()));
}

void ServiceHost::every(std::chrono::nanoseconds period, std::function<Tick()> tick) {
  tick_ = std::move(tick);
  period_ = std::chrono::duration_cast<Clock::duration>(period);
  nextTick_ = Clock::now();
}

void ServiceHost::setSourceTime(double time) {
  sourceTime_ = time;
  status_.setSourceTime(time);
}

void ServiceHost::report(std::span<const pipeline::Rejection> rejections) {
  for (const pipeline::Rejection& r : rejections) {
    status_.rejected(r.reason, r.detail);
  }
}

void ServiceHost::report(const std::vector<pipeline::Statistic>& statistics) {
  for (const pipeline::Statistic& s : statistics) {
    status_.setStat(s.name, s.value);
  }
}

std::chrono::nanoseconds ServiceHost::timeUntilTick() const {
  if (!tick_ || tickWaiting_) {
    return kIdleWait;
  }
  return std::clamp<std::chrono::nanoseconds>(nextTick_ - Clock::now(),
                                              std::chrono::nanoseconds::zero(), kIdleWait);
}

void ServiceHost::runTickIfDue() {
  if (!tick_ || Clock::now() < nextTick_) {
    return;
  }
  const bool waited = tickWaiting_;
  const Tick done = tick_();
  tickWaiting_ = done == Tick::Waiting;
  if (done == Tick::Stop) {
    ended_ = true;
    return;
  }
  if (tickWaiting_) {
    return;
  }
  // After a wait the period counts from now: the time spent waiting is not made up for.
  nextTick_ = waited ? Clock::now() + period_ : nextTick_ + period_;
  if (Clock::now() > nextTick_ + 10 * period_) {
    nextTick_ = Clock::now() + period_;  // fell far behind (machine busy): do not race
    status_.rejected("frames_late", "the " + service_ + " could not keep its period");
  }
}

bool ServiceHost::guarded(const std::function<void()>& f) {
  try {
    f();
    return true;
  } catch (const dds::Error& e) {
    status_.failed(e.function() + "_failed", e.what());
    return false;
  }
}

void ServiceHost::run() {
  const auto publishStatus = [this] {
    if (beforeStatus_) {
      beforeStatus_();
    }
    status_.publish();
  };
  while (!stop_.triggered() && !ended_) {
    for (const auto& retry : eachCycle_) {
      retry();
    }
    std::vector<dds_attach_t> triggered;
    guarded([&] { triggered = waitset_.wait(timeUntilTick()); });
    for (const dds_attach_t tag : triggered) {
      if (tag != kStopTag) {
        guarded(handlers_[static_cast<std::size_t>(tag) - 1]);
      }
    }
    guarded([this] { runTickIfDue(); });
    if (status_.due(Clock::now())) {
      guarded(publishStatus);
    }
  }
  guarded(publishStatus);
}

}  // namespace gridgaze::service
