#include "dds/qos.hpp"

#include <new>
#include <string>

namespace gridgaze::dds {

namespace {

dds_duration_t toDuration(std::chrono::nanoseconds d) {
  return static_cast<dds_duration_t>(d.count());
}

void applyPreset(dds_qos_t* qos, QosPreset preset) {
  switch (preset) {
    case QosPreset::SensorData:
      dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QosPreset::LatestState:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QosPreset::Commands:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, kCommandDepth);
      break;
    case QosPreset::Setpoint:
    case QosPreset::LockstepSensorData:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QosPreset::Transforms:
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, kTransformDepth);
      break;
  }
}

}  // namespace

std::string_view presetName(QosPreset preset) {
  switch (preset) {
    case QosPreset::SensorData:
      return "sensor-data";
    case QosPreset::LatestState:
      return "latest-state";
    case QosPreset::Commands:
      return "commands";
    case QosPreset::Setpoint:
      return "setpoint";
    case QosPreset::LockstepSensorData:
      return "lockstep-sensor-data";
    case QosPreset::Transforms:
      return "transforms";
  }
  return "unknown";
}

std::int32_t historyDepth(QosPreset preset) {
  switch (preset) {
    case QosPreset::Commands:
      return kCommandDepth;
    case QosPreset::Transforms:
      return kTransformDepth;
    case QosPreset::SensorData:
    case QosPreset::LatestState:
    case QosPreset::Setpoint:
    case QosPreset::LockstepSensorData:
      return 1;
  }
  return 1;
}

Qos::Qos() : qos_(dds_create_qos()) {
  if (!qos_) {
    throw std::bad_alloc();
  }
}

Qos writerQos(QosPreset preset) {
  Qos qos;
  applyPreset(qos.get(), preset);
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, toDuration(kLivelinessLease));
  return qos;
}

Qos readerQos(QosPreset preset, std::optional<std::chrono::nanoseconds> lease,
              std::optional<ResourceLimits> limits) {
  Qos qos;
  applyPreset(qos.get(), preset);
  if (limits) {
    dds_qset_resource_limits(qos.get(), limits->maxSamples, limits->maxInstances,
                             limits->maxSamplesPerInstance);
  }
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC,
                      lease ? toDuration(*lease) : DDS_INFINITY);
  return qos;
}

Qos partitionQos(std::string_view partition) {
  Qos qos;
  const std::string name(partition);
  dds_qset_partition1(qos.get(), name.c_str());
  return qos;
}

std::vector<std::string> partitionsOf(const dds_qos_t* qos) {
  std::vector<std::string> partitions;
  std::uint32_t n = 0;
  char** names = nullptr;
  if (qos != nullptr && dds_qget_partition(qos, &n, &names)) {
    for (std::uint32_t i = 0; i < n; ++i) {
      partitions.emplace_back(names[i]);
      dds_free(names[i]);
    }
    dds_free(names);
  }
  if (partitions.empty()) {
    partitions.emplace_back("");
  }
  return partitions;
}

}  // namespace gridgaze::dds
