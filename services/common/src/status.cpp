#include "service/status.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "dds/sample.hpp"

namespace gridgaze::service {

namespace {

// The bound of ServiceStatus.rejections (idl/status.idl).
constexpr std::size_t kMaxRejections = 64;

// Fills `to` with the first `bound` entries of `from`. The map keeps its keys in order, so a
// service with more keys than the sequence holds sends the same ones in every report.
template <class Sequence, class Assign>
void copyFirst(const std::map<std::string, std::uint64_t>& from, std::size_t bound, Sequence& to,
               Assign assign) {
  const auto out =
      dds::resizeSequence(to, static_cast<std::uint32_t>(std::min(from.size(), bound)));
  auto entry = from.begin();
  for (auto& element : out) {
    assign(element, entry->first, entry->second);
    ++entry;
  }
}

}  // namespace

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

void StatusReporter::setStat(const std::string& key, std::uint64_t value) {
  // An empty name would make every reader refuse the whole report (validate(ServiceStatus)).
  if (key.empty()) {
    throw std::invalid_argument("StatusReporter::setStat: empty key");
  }
  stats_[key] = value;
}

void StatusReporter::failed(const std::string& counter, const std::string& detail) {
  std::uint64_t& n = stats_[counter];
  if (n++ == 0) {
    std::cerr << "gridgaze-" << service_ << " robot " << id_.robot << ": " << detail
              << "; the service goes on, further failures are counted as " << counter << "\n";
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
  copyFirst(rejections_, kMaxRejections, status->rejections,
            [](gridgaze_RejectionCount& r, const std::string& reason, std::uint64_t count) {
              dds::assignString(r.reason, reason);
              r.count = count;
            });
  copyFirst(stats_, gridgaze_SERVICE_STATUS_MAX_STATS, status->stats,
            [](gridgaze_StatValue& v, const std::string& name, std::uint64_t value) {
              dds::assignString(v.name, name);
              v.value = value;
            });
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
