// Serialized samples as bags hold them (issue 21): rosbag2 stores each message's CDR bytes with
// their 4-byte encapsulation header (0x00 0x01 = classic CDR, little endian), exactly what
// Cyclone's dds_takecdr serdata gives (ddsi_serdata_to_ser from offset 0). decodeCdr turns such
// bytes back into an idlc-generated struct with Cyclone's own CDR stream code (validating every
// length against the buffer first), without a participant, so offline replay needs no DDS.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "dds/sample.hpp"
#include "dds/types.hpp"

namespace gridgaze::bag {

// Why `bytes` is not a sample of `descriptor` (empty when it decoded into `sample`, which must
// be zeroed and is owned by the caller: free it with dds_sample_free).
std::optional<std::string> decodeCdr(std::span<const std::uint8_t> bytes,
                                     const dds_topic_descriptor_t& descriptor, void* sample);

template <dds::IdlType T>
std::optional<std::string> decodeCdr(std::span<const std::uint8_t> bytes, dds::Sample<T>& out) {
  out.clear();
  auto error = decodeCdr(bytes, dds::DdsType<T>::descriptor(), out.get());
  if (error) {
    out.clear();
  }
  return error;
}

}  // namespace gridgaze::bag
