// What a service reports about itself once a second on gridgaze/status (issue "DDS
// services"): cycle time min/median/max of the last period, samples received and rejected by
// reason, its own named counters (stats), and the parameter changes it applied.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/writer.hpp"

namespace gridgaze::service {

struct CycleStatistics {
  double min = 0.0;
  double median = 0.0;
  double max = 0.0;
  std::size_t count = 0;
};
CycleStatistics cycleStatistics(std::vector<double> seconds);

class StatusReporter {
 public:
  StatusReporter(dds::Participant& participant, std::string service,
                 std::chrono::milliseconds period = std::chrono::milliseconds(1000));

  void cycle(double seconds);
  void received(std::uint64_t n = 1) { received_ += n; }
  // Counts a rejected sample under a stable reason key; prints the first of each reason.
  void rejected(const std::string& reason, const std::string& detail = "");
  void parameterChanged(double sourceTime, const std::string& name, const std::string& value);
  void setSourceTime(double t) { sourceTime_ = t; }
  // Sets one of the service's own counters or gauges (ServiceStatus.stats); the latest value of
  // each key travels in every report, the first SERVICE_STATUS_MAX_STATS keys in name order.
  // Throws std::invalid_argument for an empty key.
  void setStat(const std::string& key, std::uint64_t value);
  // Counts a failed DDS call (a stat named `counter`, e.g. dds_write_failed, that only grows);
  // prints the first of each counter. Not a rejected sample: samples_rejected stays as it is.
  void failed(const std::string& counter, const std::string& detail);

  bool due(std::chrono::steady_clock::time_point now) const {
    return now - lastPublish_ >= period_;
  }
  // Publishes when a period has passed since the last report; returns whether it did.
  bool publishIfDue(std::chrono::steady_clock::time_point now);
  void publish();

  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t receivedCount() const { return received_; }
  std::uint64_t rejectedCount() const;
  const std::map<std::string, std::uint64_t>& rejections() const { return rejections_; }
  const std::map<std::string, std::uint64_t>& stats() const { return stats_; }
  const CycleStatistics& lastPeriod() const { return last_; }
  const std::string& service() const { return service_; }

 private:
  dds::Writer<gridgaze_ServiceStatus> writer_;
  dds::RobotId id_;
  std::string service_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point lastPublish_;
  std::vector<double> periodCycles_;
  CycleStatistics last_;
  std::uint64_t cycles_ = 0;
  std::uint64_t received_ = 0;
  std::map<std::string, std::uint64_t> rejections_;
  std::map<std::string, std::uint64_t> stats_;
  struct Change {
    double time;
    std::string name;
    std::string value;
  };
  std::deque<Change> changes_;
  double sourceTime_ = 0.0;
};

}  // namespace gridgaze::service
