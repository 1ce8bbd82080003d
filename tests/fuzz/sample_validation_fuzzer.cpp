// libFuzzer target for the validation of every incoming sample type (services/dds convert.hpp,
// gaze_feed.hpp) behind Cyclone's own deserialiser, the path a received sample takes: CDR bytes →
// Cyclone's normaliser (dds_stream_normalize_data, which refuses malformed CDR) → the C struct
// (dds_stream_read) → validate() → the conversion a service applies to an accepted sample
// (fromDds, gridGeometry, gridValues, a parameter request applied to a table, the names of a
// status' rejections and stats). DESIGN.md: a malformed sample is rejected with a reason and
// never crashes a service. It aborts when:
// - a rejection has no reason key or no detail naming the field, at validation or at a
//   conversion that may still refuse (gridValues and GazeFeed's fromDds decode zstd frames, of
//   which validation checks only the envelope);
// - an accepted sample makes a conversion throw, or gives values that break what validation
//   promises: a Grid's geometry is width × height, its values are width × height finite cells
//   (in [0, 1] when they travel as octets) and only a zstd-compressed one may refuse (validation
//   reads a raw grid entire); a GazeFeed's every number is finite, its reliabilities and
//   confidences in [0, 1], its objects at most 64, each a teammate or an opponent by its GUID,
//   its team coverage exactly coverage_cells factors in [0, 1], whether decoded into a fresh feed
//   or into one a previous sample filled; a status' stats are within their bound and every name
//   in it is non-empty and terminated;
// - an accepted parameter request that the table refuses still changed the table.
// Input: byte 0 picks the type (modulo 11), bit 0 of byte 1 the byte order (1: big-endian, as a
// peer on another CPU may send); the rest is the XCDR1 payload without the encapsulation header.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "dds/convert.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/sample.hpp"
#include "dds/types.hpp"
#include "grid/map_object.hpp"
#include "grid/mapping_parameters.hpp"
#include "pipeline/gaze_feed.hpp"
#include "sample_fuzz_seeds.hpp"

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
// As the gaze reads gridgaze/obstacle_map: the values without throwing, a refusal counted.
bool use(const gridgaze_Grid& s) {
  checkGrid(gdds::gridGeometry(s), s.width, s.height);
  std::vector<float> values;
  if (const gdds::Validation bad = gdds::gridValues(s, values)) {
    checkRejection(bad);
    // Validation checks a raw grid's every cell; a zstd frame only by its envelope.
    check(gdds::bytesPerCell(s.encoding) == 0);
    return false;
  }
  // FLOAT32 cells are as sent, finite (an EntropyGridMap's are bits); UINT8 ones octet / 255.
  const bool octets = gdds::enumValue(s.encoding) == gridgaze_GRID_ENCODING_UINT8 ||
                      gdds::enumValue(s.encoding) == gridgaze_GRID_ENCODING_UINT8_ZSTD;
  check(values.size() == std::uint64_t{s.width} * s.height);
  for (const float v : values) {
    check(std::isfinite(v) && (!octets || (v >= 0.0F && v <= 1.0F)));
  }
  return true;
}
void use(const gridgaze_TeamShare& s) {
  checkGrid(gdds::gridGeometry(s), s.width, s.height);
}

bool finite(double v) {
  return std::isfinite(v);
}
bool unit(double v) {
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}
// What validation promises of a GazeFeed sample that fromDds accepted.
void checkFeed(const pipeline::GazeFeed& feed, const gridgaze_GazeFeed& s) {
  check(finite(feed.time));
  const grid::RobotState& r = feed.robot;
  check(finite(r.time) && finite(r.pose.x) && finite(r.pose.y) && finite(r.pose.theta));
  check(r.covariance.allFinite() && unit(r.localizationReliability));
  const grid::HeadState& h = feed.head;
  check(finite(h.pan) && finite(h.tilt) && finite(h.panStdDev) && finite(h.tiltStdDev) &&
        finite(h.panVelocity) && finite(h.tiltVelocity));
  const grid::BallModel& b = feed.ball;
  check(finite(b.time) && b.position.allFinite() && b.velocity.allFinite());
  check(b.covariance.allFinite() && unit(b.validity));
  check(feed.objects.size() <= 64 && feed.objects.size() == gdds::elements(s.objects).size());
  for (const pipeline::MapObjectState& object : feed.objects) {
    const grid::MapObjectKind kind = grid::guidKind(object.guid);
    check(kind == grid::MapObjectKind::Teammate || kind == grid::MapObjectKind::Opponent);
    const grid::MapObjectModel& m = object.model;
    check(m.isFinite() && m.uncertaintyStretch.allFinite() && unit(m.confidence));
    check((m.size.array() >= 0.0).all() && (m.uncertaintyStretch.array() >= 0.0).all());
  }
  check(feed.teamCoverage.size() == s.coverage_cells);
  for (const float f : feed.teamCoverage) {
    check(std::isfinite(f) && f >= 0.0F && f <= 1.0F);
  }
}
// As the gaze reads gridgaze/gaze_feed: into a fresh feed, and into the feed it keeps from frame to
// frame (here one a previous, different sample filled), which must come out the same.
bool use(const gridgaze_GazeFeed& s) {
  // Its obstacle map is read as a Grid sample of its own is.
  if (!use(s.obstacle_map)) {
    return false;
  }
  pipeline::GazeFeed fresh;
  const gdds::Validation v = gdds::fromDds(s, fresh);
  pipeline::GazeFeed reused;
  reused.objects.resize(70);
  reused.teamCoverage.assign(std::min<std::size_t>(s.coverage_cells, 1000) + 7, 2.0F);
  const gdds::Validation w = gdds::fromDds(s, reused);
  check(v.has_value() == w.has_value());
  if (v) {
    checkRejection(v);
    checkRejection(w);
    check(v->reason == w->reason);
    return false;
  }
  checkFeed(fresh, s);
  checkFeed(reused, s);
  check(reused.teamCoverage == fresh.teamCoverage);
  for (std::size_t i = 0; i < fresh.objects.size(); ++i) {
    check(reused.objects[i].guid == fresh.objects[i].guid);
  }
  return true;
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

// Whether the sample came through deserialisation, validation and conversion.
template <class T>
bool receive(const std::uint8_t* data, std::size_t size, bool bigEndian) {
  gdds::Sample<T> sample;
  if (!deserialise<T>(std::vector<unsigned char>(data, data + size), bigEndian, sample)) {
    return false;
  }
  const gdds::Validation v = gdds::validate(*sample);
  if (v) {
    checkRejection(v);
    return false;
  }
  // An exception escaping is a crash for libFuzzer.
  if constexpr (std::is_same_v<decltype(use(*sample)), bool>) {
    return use(*sample);
  } else {
    use(*sample);
    return true;
  }
}

}  // namespace

namespace gridgaze::dds::fuzz {

bool sampleAccepted(const std::uint8_t* data, std::size_t size) {
  if (size < 2) {
    return false;
  }
  const bool bigEndian = (data[1] & 1U) != 0;
  const std::uint8_t* payload = data + 2;
  const std::size_t n = size - 2;
  switch (data[0] % 11) {
    case 0:
      return receive<gridgaze_Percepts>(payload, n, bigEndian);
    case 1:
      return receive<gridgaze_RobotState>(payload, n, bigEndian);
    case 2:
      return receive<gridgaze_BallModel>(payload, n, bigEndian);
    case 3:
      return receive<gridgaze_Grid>(payload, n, bigEndian);
    case 4:
      return receive<gridgaze_TeamShare>(payload, n, bigEndian);
    case 5:
      return receive<gridgaze_GazeCommand>(payload, n, bigEndian);
    case 6:
      return receive<gridgaze_ParamRequest>(payload, n, bigEndian);
    case 7:
      return receive<gridgaze_ParamReply>(payload, n, bigEndian);
    case 8:
      return receive<gridgaze_ServiceStatus>(payload, n, bigEndian);
    case 9:
      return receive<nav_msgs_msg_dds__OccupancyGrid_>(payload, n, bigEndian);
    default:
      return receive<gridgaze_GazeFeed>(payload, n, bigEndian);
  }
}

}  // namespace gridgaze::dds::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)gridgaze::dds::fuzz::sampleAccepted(data, size);
  return 0;
}
