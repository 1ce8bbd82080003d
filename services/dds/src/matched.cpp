// Matched counts of readers and writers and the bounded wait on them.
#include <algorithm>

#include "dds/reader.hpp"
#include "dds/writer.hpp"

namespace gridgaze::dds {

std::uint32_t matchedCount(dds_entity_t entity, dds_status_id_t status) {
  if (status == DDS_PUBLICATION_MATCHED_STATUS_ID) {
    dds_publication_matched_status_t s{};
    check(dds_get_publication_matched_status(entity, &s), "dds_get_publication_matched_status");
    return s.current_count;
  }
  dds_subscription_matched_status_t s{};
  check(dds_get_subscription_matched_status(entity, &s), "dds_get_subscription_matched_status");
  return s.current_count;
}

bool waitForMatched(dds_entity_t entity, dds_status_id_t status, std::uint32_t count,
                    std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const Entity waitset(
      check(dds_create_waitset(check(dds_get_participant(entity), "dds_get_participant")),
            "dds_create_waitset"));
  check(dds_waitset_attach(waitset.get(), entity, 0), "dds_waitset_attach");
  // Reading the status resets it, so a match that happens between the read and the wait
  // sets it again and the wait returns at once: no lost wake-ups.
  while (matchedCount(entity, status) < count) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      return false;
    }
    check(dds_waitset_wait(waitset.get(), nullptr, 0,
                           std::chrono::duration_cast<std::chrono::nanoseconds>(left).count()),
          "dds_waitset_wait");
  }
  return true;
}

std::optional<std::vector<std::string>> matchedWriterPartitions(dds_entity_t reader,
                                                                dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (endpoint == nullptr) {
    return std::nullopt;
  }
  std::vector<std::string> partitions = partitionsOf(endpoint->qos);
  dds_builtintopic_free_endpoint(endpoint);
  return partitions;
}

}  // namespace gridgaze::dds
