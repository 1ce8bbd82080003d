// libFuzzer target for the validation of every incoming sample type (services/dds convert.hpp)
// behind Cyclone's own deserialiser, the path a received sample takes: CDR bytes → Cyclone's
// normaliser (dds_stream_normalize_data, which refuses malformed CDR) → the C struct
// (dds_stream_read) → validate() → the conversion a service applies to an accepted sample
// (fromDds, gridGeometry, gridValues, a parameter request applied to a table, the names of a
// status' rejections and stats). DESIGN.md: a malformed sample is rejected with a reason and
// never crashes a service. It aborts when:
// - a rejection has no reason key or no detail naming the field;
// - an accepted sample makes a conversion throw, or gives values that break what validation
//   promises (a Grid's cell count is width × height, cells are finite, a status' stats are
//   within their bound and every name in it is non-empty and terminated);
// - an accepted parameter request that the table refuses still changed the table.
// Input: byte 0 picks the type, bit 0 of byte 1 the byte order (1: big-endian, as a peer on
// another CPU may send); the rest is the XCDR1 payload without the encapsulation header.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "dds/convert.hpp"
#include "dds/sample.hpp"
#include "dds/types.hpp"
#include "grid/mapping_parameters.hpp"

namespace {

namespace gdds = gridgaze::dds;

void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

// Deserialises `payload` as Cyclone does for a received sample; false when Cyclone refuses it.
template <class T>
bool deserialise(std::vector<unsigned char> payload, bool bigEndian, gdds::Sample<T>& sample) {
  const dds_topic_descriptor_t& descriptor = gdds::DdsType<T>::descriptor();
  if (payload.size() > UINT32_MAX / 2) {
    return false;
  }
  const auto size = static_cast<std::uint32_t>(payload.size());
  // Cyclone never hands the normaliser a null buffer, not even for an empty payload.
  payload.push_back(0);
  std::uint32_t used = 0;
  // In place: byte-swaps to native order and checks every length, bound and enumerator.
  if (dds_stream_normalize_data(reinterpret_cast<char*>(payload.data()), &used, size,
                                bigEndian != (DDSRT_ENDIAN == DDSRT_BIG_ENDIAN), CDR_ENC_VERSION_1,
                                descriptor.m_ops) == nullptr) {
    return false;
  }
  dds_istream_t stream;
  dds_istream_init(&stream, used, payload.data(), CDR_ENC_VERSION_1);
  dds_stream_read(&stream, reinterpret_cast<char*>(sample.get()), descriptor.m_ops);
  dds_istream_fini(&stream);
  return true;
}

void checkRejection(const gdds::Validation& v) {
  check(!v->reason.empty());
  check(!v->detail.empty());
}

void checkGrid(const grid::GridMapBase& geometry, std::uint32_t width, std::uint32_t height) {
  check(geometry.sizeX() >= 0 && static_cast<std::uint32_t>(geometry.sizeX()) == width);
  check(geometry.sizeY() >= 0 && static_cast<std::uint32_t>(geometry.sizeY()) == height);
}

// What a service does with an accepted sample of each type.
void use(const gridgaze_Percepts& s) {
  const grid::CameraFrame frame = gdds::fromDds(s);
  check(frame.scanlines.size() == s.scanlines._length);
  check(std::isfinite(frame.time));
}
void use(const gridgaze_RobotState& s) {
  const grid::RobotState state = gdds::fromDds(s);
  check(std::isfinite(state.pose.x) && std::isfinite(state.pose.y) &&
        std::isfinite(state.pose.theta));
}
void use(const gridgaze_BallModel& s) {
  (void)gdds::fromDds(s);
}
void use(const gridgaze_Grid& s) {
  checkGrid(gdds::gridGeometry(s), s.width, s.height);
  const std::vector<float> values = gdds::gridValues(s);
  check(values.size() == std::uint64_t{s.width} * s.height);
  for (const float v : values) {
    check(std::isfinite(v));
  }
}
void use(const gridgaze_TeamShare& s) {
  checkGrid(gdds::gridGeometry(s), s.width, s.height);
}
void use(const gridgaze_ParamRequest& s) {
  // As services/common's ParameterService: the named parameter set from the value text.
  grid::MappingParameters parameters;
  grid::ParameterTable table = grid::mappingParameterTable(parameters);
  const std::string name(gdds::stringOf(s.name));
  const std::string value(gdds::stringOf(s.value));
  if (!table.contains(name)) {
    return;
  }
  const std::optional<std::string> before = table.valueText(name);
  if (table.setFromString(name, value)) {
    check(table.valueText(name) == before);
  }
}
// As gridgaze-team and the test harness read a status: every rejection reason and stat by name.
void use(const gridgaze_ServiceStatus& s) {
  const auto stats = gdds::elements(s.stats);
  check(stats.size() <= gridgaze_SERVICE_STATUS_MAX_STATS);
  for (const auto& stat : stats) {
    check(!gdds::stringOf(stat.name).empty() &&
          gdds::stringOf(stat.name).size() < sizeof stat.name);
  }
  for (const auto& r : gdds::elements(s.rejections)) {
    check(!gdds::stringOf(r.reason).empty() && gdds::stringOf(r.reason).size() < sizeof r.reason);
  }
}
template <class T>
void use(const T&) {}  // replies, gaze commands, the ROS map: validation is all

template <class T>
void fuzz(const std::uint8_t* data, std::size_t size, bool bigEndian) {
  gdds::Sample<T> sample;
  if (!deserialise<T>(std::vector<unsigned char>(data, data + size), bigEndian, sample)) {
    return;
  }
  const gdds::Validation v = gdds::validate(*sample);
  if (v) {
    checkRejection(v);
    return;
  }
  use(*sample);  // an exception escaping is a crash for libFuzzer
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) {
    return 0;
  }
  const bool bigEndian = (data[1] & 1U) != 0;
  const std::uint8_t* payload = data + 2;
  const std::size_t n = size - 2;
  switch (data[0] % 10) {
    case 0:
      fuzz<gridgaze_Percepts>(payload, n, bigEndian);
      break;
    case 1:
      fuzz<gridgaze_RobotState>(payload, n, bigEndian);
      break;
    case 2:
      fuzz<gridgaze_BallModel>(payload, n, bigEndian);
      break;
    case 3:
      fuzz<gridgaze_Grid>(payload, n, bigEndian);
      break;
    case 4:
      fuzz<gridgaze_TeamShare>(payload, n, bigEndian);
      break;
    case 5:
      fuzz<gridgaze_GazeCommand>(payload, n, bigEndian);
      break;
    case 6:
      fuzz<gridgaze_ParamRequest>(payload, n, bigEndian);
      break;
    case 7:
      fuzz<gridgaze_ParamReply>(payload, n, bigEndian);
      break;
    case 8:
      fuzz<gridgaze_ServiceStatus>(payload, n, bigEndian);
      break;
    default:
      fuzz<nav_msgs_msg_dds__OccupancyGrid_>(payload, n, bigEndian);
      break;
  }
  return 0;
}
