#include "service/status.hpp"

#include <algorithm>
#include <iostream>

#include "dds/sample.hpp"

namespace gridgaze::service {

CycleStatistics cycleStatistics(std::vector<double> seconds) {
  CycleStatistics s;
  s.count = seconds.size();
  if (seconds.empty()) {
    return s;
  }
  std::sort(seconds.begin(), seconds.end());
  s.min = seconds.front();
  s.max = seconds.back();
  s.median = seconds[seconds.size() / 2];
  return s;
}

StatusReporter::StatusReporter(dds::Participant& participant, std::string service,
                               std::chrono::milliseconds period)
    : writer_(dds::makeWriter<dds::TopicId::Status>(participant)),
      id_(participant.id()),
      service_(std::move(service)),
      period_(period),
      lastPublish_(std::chrono::steady_clock::now()) {}

void StatusReporter::cycle(double seconds) {
  ++cycles_;
  periodCycles_.push_back(seconds);
}

void StatusReporter::rejected(const std::string& reason, const std::string& detail) {
  if (rejections_[reason]++ == 0) {
    std::cerr << "gridgaze-" << service_ << " robot " << id_.robot << ": rejected a sample ("
              << reason << (detail.empty() ? "" : ": " + detail)
              << "); further ones are counted in the status\n";
  }
}

void StatusReporter::parameterChanged(double sourceTime, const std::string& name,
                                      const std::string& value) {
  changes_.push_back({sourceTime, name, value});
  while (changes_.size() > 64) {
    changes_.pop_front();
  }
}

std::uint64_t StatusReporter::rejectedCount() const {
  std::uint64_t n = 0;
  for (const auto& [reason, count] : rejections_) {
    n += count;
  }
  return n;
}

bool StatusReporter::publishIfDue(std::chrono::steady_clock::time_point now) {
  if (!due(now)) {
    return false;
  }
  publish();
  return true;
}

void StatusReporter::publish() {
  lastPublish_ = std::chrono::steady_clock::now();
  last_ = cycleStatistics(std::move(periodCycles_));
  periodCycles_.clear();
  dds::Sample<gridgaze_ServiceStatus> status;
  status->team = id_.team;
  status->robot = id_.robot;
  dds::assignString(status->service, service_);
  status->source_time = sourceTime_;
  status->cycles = cycles_;
  status->cycle_time_min = last_.min;
  status->cycle_time_median = last_.median;
  status->cycle_time_max = last_.max;
  status->samples_received = received_;
  status->samples_rejected = rejectedCount();
  std::vector<std::pair<std::string, std::uint64_t>> counts(rejections_.begin(), rejections_.end());
  // Extra counters (e.g. bytes sent per second) travel as reasons prefixed "stat:".
  for (const auto& [key, value] : extra_) {
    counts.emplace_back("stat:" + key, value);
  }
  if (counts.size() > 64) {
    counts.resize(64);
  }
  auto rejections =
      dds::resizeSequence(status->rejections, static_cast<std::uint32_t>(counts.size()));
  for (std::size_t i = 0; i < counts.size(); ++i) {
    dds::assignString(rejections[i].reason, counts[i].first);
    rejections[i].count = counts[i].second;
  }
  auto changes =
      dds::resizeSequence(status->parameter_changes, static_cast<std::uint32_t>(changes_.size()));
  for (std::size_t i = 0; i < changes_.size(); ++i) {
    changes[i].source_time = changes_[i].time;
    dds::assignString(changes[i].name, changes_[i].name);
    dds::assignString(changes[i].value, changes_[i].value);
  }
  writer_.write(*status);
}

}  // namespace gridgaze::service
