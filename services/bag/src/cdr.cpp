#include "bag/cdr.hpp"

#include <cstring>
#include <vector>

#include "dds/ddsi/ddsi_cdrstream.h"
#include "dds/ddsrt/endian.h"

namespace gridgaze::bag {

namespace {
// kXcdr1 of ddsi/q_protocol.h (classic CDR), not included for one number.
constexpr std::uint32_t kXcdr1 = 1;
}  // namespace

std::optional<std::string> decodeCdr(std::span<const std::uint8_t> bytes,
                                     const dds_topic_descriptor_t& descriptor, void* sample) {
  if (bytes.size() < 4) {
    return "shorter than the 4-byte CDR encapsulation header (" + std::to_string(bytes.size()) +
           " bytes)";
  }
  const unsigned identifier = (unsigned{bytes[0]} << 8U) | unsigned{bytes[1]};
  // Our types are @final: classic CDR (XCDR1) only, 0x0000 big and 0x0001 little endian.
  if (identifier != 0x0000 && identifier != 0x0001) {
    return "encapsulation 0x" + std::to_string(identifier) + " is not classic CDR";
  }
  const bool little = identifier == 0x0001;
  const bool hostLittle = DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN;
  const std::size_t size = bytes.size() - 4;
  if (size > 0xFFFFFFF0U) {
    return "larger than CDR can address";
  }
  // normalize checks and byte-swaps in place, on an aligned copy.
  std::vector<std::uint64_t> aligned((size + 7) / 8 + 1, 0);
  char* payload = reinterpret_cast<char*>(aligned.data());
  std::memcpy(payload, bytes.data() + 4, size);
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(payload, &offset, static_cast<std::uint32_t>(size),
                                little != hostLittle, kXcdr1, descriptor.m_ops) == nullptr) {
    return std::string("does not deserialise as ") + descriptor.m_typename + " (" +
           std::to_string(size) + " payload bytes)";
  }
  dds_istream_t stream;
  dds_istream_init(&stream, static_cast<std::uint32_t>(size), payload, kXcdr1);
  dds_stream_read(&stream, static_cast<char*>(sample), descriptor.m_ops);
  dds_istream_fini(&stream);
  return std::nullopt;
}

}  // namespace gridgaze::bag
