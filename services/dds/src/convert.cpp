#include "dds/convert.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <stdexcept>

#include "convert_detail.hpp"
#include "dds/grid_codec.hpp"
#include "team/share_codec.hpp"
#include "team/zstd_frame.hpp"

namespace gridgaze::dds {

namespace {

static_assert(std::endian::native == std::endian::little,
              "GRID_ENCODING_FLOAT32 is little-endian; a big-endian host must swap");

using namespace detail;

// Geometry and payload shared by Grid and TeamShare.
Validation checkGridPayload(std::uint32_t width, std::uint32_t height, double resolution,
                            const gridgaze_Pose2& origin, const gridgaze_GridEncoding& encoding,
                            const dds_sequence_octet& data, std::string_view dataName) {
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    return reject(reason::kBadResolution, "resolution is " + std::to_string(resolution));
  }
  if (width == 0 || height == 0 || width > kMaxGridSide || height > kMaxGridSide ||
      std::uint64_t{width} * height > kMaxGridCells) {
    return reject(reason::kBadDimensions,
                  std::to_string(width) + " x " + std::to_string(height) + " cells");
  }
  if (auto bad = checkPose(origin, "origin")) {
    return bad;
  }
  if (!isKnownEncoding(encoding)) {
    return reject(reason::kUnknownEncoding, "encoding " + std::to_string(enumValue(encoding)));
  }
  const std::uint64_t cells = std::uint64_t{width} * height;
  const std::size_t length = data._buffer == nullptr ? 0 : data._length;
  if (const std::size_t perCell = bytesPerCell(encoding); perCell > 0) {
    if (length != cells * perCell) {
      return reject(reason::kDataSizeMismatch,
                    std::string(dataName) + " has " + std::to_string(length) +
                        " octets, the dimensions need " + std::to_string(cells * perCell));
    }
    if (enumValue(encoding) == gridgaze_GRID_ENCODING_FLOAT32) {
      for (std::uint64_t i = 0; i < cells; ++i) {
        float value = 0.0F;
        std::memcpy(&value, data._buffer + i * 4, sizeof value);
        if (!std::isfinite(value)) {
          return reject(reason::kNonFinite,
                        std::string(dataName) + " cell " + std::to_string(i) + " is not finite");
        }
      }
    }
    return std::nullopt;
  }
  // A zstd frame, no larger than zstd makes for the raw cells (an "oversized frame" is refused
  // before anybody allocates for it). The rest of the frame is the decoder's to check.
  const std::size_t raw =
      cells * (enumValue(encoding) == gridgaze_GRID_ENCODING_FLOAT32_ZSTD ? sizeof(float) : 1U);
  const team::FrameCheck frame =
      team::checkFrameEnvelope(std::span<const std::uint8_t>(data._buffer, length), raw);
  if (!frame.ok()) {
    return reject(reason::kBadZstdFrame, std::string(dataName) + ": " + frame.detail);
  }
  return std::nullopt;
}

// The sender's ball: the decoder's own checks (team::ballFault), so that a share the transport
// passes is not refused for its ball later.
Validation checkShareBall(const gridgaze_SharedBall& b) {
  team::ShareBall ball;
  ball.validity = b.validity;
  ball.age = b.age;
  std::copy(std::begin(b.position), std::end(b.position), ball.position.begin());
  std::copy(std::begin(b.velocity), std::end(b.velocity), ball.velocity.begin());
  std::copy(std::begin(b.covariance), std::end(b.covariance), ball.covariance.begin());
  if (std::string fault = team::ballFault(ball); !fault.empty()) {
    return reject(reason::kInvalidBall, std::move(fault));
  }
  return std::nullopt;
}

gridgaze_Pose2 poseOf(const grid::GridMapBase& geometry) {
  const grid::Pose2 p = grid::Pose2::fromTransform(geometry.worldTmap());
  return {p.x, p.y, p.theta};
}

grid::GridMapBase geometryOf(std::uint32_t width, std::uint32_t height, double resolution,
                             const gridgaze_Pose2& origin) {
  const grid::Pose2 worldPmap{origin.x, origin.y, origin.theta};
  return grid::GridMapBase(static_cast<int>(width), static_cast<int>(height), resolution,
                           worldPmap.transform().inverse());
}

}  // namespace

std::size_t bytesPerCell(const gridgaze_GridEncoding& encoding) {
  switch (enumValue(encoding)) {
    case gridgaze_GRID_ENCODING_FLOAT32:
      return sizeof(float);
    case gridgaze_GRID_ENCODING_UINT8:
      return 1;
    default:
      return 0;
  }
}

bool isKnownEncoding(const gridgaze_GridEncoding& encoding) {
  switch (enumValue(encoding)) {
    case gridgaze_GRID_ENCODING_FLOAT32:
    case gridgaze_GRID_ENCODING_UINT8:
    case gridgaze_GRID_ENCODING_FLOAT32_ZSTD:
    case gridgaze_GRID_ENCODING_UINT8_ZSTD:
    case gridgaze_GRID_ENCODING_LEVELS11_ZSTD:
      return true;
  }
  return false;
}

// ---- validation --------------------------------------------------------------------------

Validation validate(const gridgaze_Percepts& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "percepts")) {
    return bad;
  }
  if (auto bad = checkHead(s.head)) {
    return bad;
  }
  for (int i = 0; i < 4; ++i) {
    if (auto bad = checkVector(s.field_of_view.corners[i],
                               "field_of_view.corners[" + std::to_string(i) + "]")) {
      return bad;
    }
  }
  const auto scanlines = elements(s.scanlines);
  if (scanlines.size() > grid::kMaxScanlines) {
    return reject(reason::kTooLarge, std::to_string(scanlines.size()) + " scanlines");
  }
  for (std::size_t i = 0; i < scanlines.size(); ++i) {
    const auto& line = scanlines[i];
    const std::string name = "scanlines[" + std::to_string(i) + "]";
    switch (enumValue(line.kind)) {
      case gridgaze_PERCEPT_OBSTACLE:
      case gridgaze_PERCEPT_PARTIAL:
      case gridgaze_PERCEPT_FREE:
        break;
      default:
        return reject(reason::kUnknownEnum,
                      name + ".kind is " + std::to_string(enumValue(line.kind)));
    }
    if (auto bad = checkVector(line.start, name + ".start")) {
      return bad;
    }
    if (auto bad = checkVector(line.point, name + ".point")) {
      return bad;
    }
  }
  return std::nullopt;
}

Validation validate(const gridgaze_RobotState& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "robot_state")) {
    return bad;
  }
  if (auto bad = checkPose(s.pose, "pose")) {
    return bad;
  }
  if (auto bad = checkCovariance(s.covariance, 3, "covariance")) {
    return bad;
  }
  return checkUnitInterval(s.localization_reliability, "localization_reliability");
}

Validation validate(const gridgaze_BallModel& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "ball")) {
    return bad;
  }
  if (auto bad = checkVector(s.position, "position")) {
    return bad;
  }
  if (auto bad = checkVector(s.velocity, "velocity")) {
    return bad;
  }
  if (auto bad = checkCovariance(s.covariance, 2, "covariance")) {
    return bad;
  }
  return checkUnitInterval(s.validity, "validity");
}

Validation validate(const gridgaze_Grid& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "grid")) {
    return bad;
  }
  switch (enumValue(s.kind)) {
    case gridgaze_GRID_OBSTACLE:
    case gridgaze_GRID_OCCUPANCY:
    case gridgaze_GRID_ENTROPY:
      break;
    default:
      return reject(reason::kUnknownEnum, "kind is " + std::to_string(enumValue(s.kind)));
  }
  if (auto bad =
          checkGridPayload(s.width, s.height, s.resolution, s.origin, s.encoding, s.data, "data")) {
    return bad;
  }
  // The eleven levels are the team share's; a robot's own grids travel raw or zstd-compressed
  // (GridCodec), the frame itself checked when its values are read.
  if (!GridCodec::supports(s.encoding)) {
    return reject(reason::kUnsupportedEncoding, "a grid sample in the team share's encoding " +
                                                    std::to_string(enumValue(s.encoding)));
  }
  return std::nullopt;
}

Validation validate(const gridgaze_TeamShare& s) {
  if (s.version != gridgaze_TEAM_SHARE_VERSION) {
    return reject(reason::kUnsupportedVersion, "version " + std::to_string(s.version) +
                                                   ", this build reads " +
                                                   std::to_string(gridgaze_TEAM_SHARE_VERSION));
  }
  if (auto bad = checkSender(s.robot, s.source_time, "team_share")) {
    return bad;
  }
  if (auto bad = checkPose(s.pose, "pose")) {
    return bad;
  }
  if (auto bad = checkUnitInterval(s.localization_reliability, "localization_reliability")) {
    return bad;
  }
  if (auto bad = checkShareBall(s.ball)) {
    return bad;
  }
  if (auto bad = checkGridPayload(s.width, s.height, s.resolution, s.origin, s.encoding, s.payload,
                                  "payload")) {
    return bad;
  }
  if (bytesPerCell(s.encoding) != 0) {
    return reject(reason::kUnsupportedEncoding, "a team share is zstd-compressed");
  }
  return std::nullopt;
}

Validation validate(const gridgaze_GazeCommand& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "gaze_command")) {
    return bad;
  }
  switch (enumValue(s.behavior)) {
    case gridgaze_HEAD_ENTROPY_GAZE:
    case gridgaze_HEAD_LOOK_AT_BALL:
    case gridgaze_HEAD_SEARCH_BALL:
    case gridgaze_HEAD_RELOCALIZE:
    case gridgaze_HEAD_HOLD:
      break;
    default:
      return reject(reason::kUnknownEnum, "behavior is " + std::to_string(enumValue(s.behavior)));
  }
  if (auto bad = finite(
          {{"target.x", s.target.x}, {"target.y", s.target.y}, {"pan", s.pan}, {"tilt", s.tilt}})) {
    return bad;
  }
  const auto candidates = elements(s.candidates);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto& c = candidates[i];
    const std::string n = "candidates[" + std::to_string(i) + "]";
    if (auto bad = finite({{n + ".target.x", c.target.x},
                           {n + ".target.y", c.target.y},
                           {n + ".pan", c.pan},
                           {n + ".tilt", c.tilt},
                           {n + ".entropy", c.entropy},
                           {n + ".weight", c.weight},
                           {n + ".fove", c.fove}})) {
      return bad;
    }
    if (c.weight < 0.0 || c.weight > 1.0 || c.entropy < 0.0) {
      return reject(reason::kOutOfRange, n + ": weight outside [0, 1] or negative entropy");
    }
  }
  return std::nullopt;
}

Validation validate(const gridgaze_ParamRequest& s) {
  if (auto bad = checkKey(s.robot, "param_request")) {
    return bad;
  }
  if (auto bad = checkName(s.requester, "requester", true)) {
    return bad;
  }
  if (auto bad = checkName(s.service, "service")) {
    return bad;
  }
  if (auto bad = checkName(s.name, "name")) {
    return bad;
  }
  return checkName(s.value, "value", true);
}

Validation validate(const gridgaze_ParamReply& s) {
  if (auto bad = checkKey(s.robot, "param_reply")) {
    return bad;
  }
  for (auto bad : {checkName(s.requester, "requester", true), checkName(s.service, "service"),
                   checkName(s.name, "name"), checkName(s.value, "value", true),
                   checkName(s.message, "message", true)}) {
    if (bad) {
      return bad;
    }
  }
  return std::nullopt;
}

Validation validate(const gridgaze_ServiceStatus& s) {
  if (auto bad = checkName(s.service, "service")) {
    return bad;
  }
  if (auto bad = checkTime(s.source_time)) {
    return bad;
  }
  if (auto bad = finite({{"cycle_time_min", s.cycle_time_min},
                         {"cycle_time_median", s.cycle_time_median},
                         {"cycle_time_max", s.cycle_time_max}})) {
    return bad;
  }
  if (s.cycle_time_min < 0.0 || s.cycle_time_min > s.cycle_time_median ||
      s.cycle_time_median > s.cycle_time_max) {
    return reject(reason::kInconsistent, "cycle times are not 0 <= min <= median <= max");
  }
  if (s.samples_rejected > s.samples_received) {
    return reject(reason::kInconsistent, "more samples rejected than received");
  }
  for (const auto& r : elements(s.rejections)) {
    if (auto bad = checkName(r.reason, "rejections.reason")) {
      return bad;
    }
  }
  // Cyclone's serialiser and deserialiser enforce the IDL bound; a sample built in this process
  // has been through neither.
  const auto stats = elements(s.stats);
  if (stats.size() > gridgaze_SERVICE_STATUS_MAX_STATS) {
    return reject(reason::kTooLarge, std::to_string(stats.size()) + " stats, at most " +
                                         std::to_string(gridgaze_SERVICE_STATUS_MAX_STATS));
  }
  for (const auto& v : stats) {
    if (auto bad = checkName(v.name, "stats.name")) {
      return bad;
    }
  }
  for (const auto& c : elements(s.parameter_changes)) {
    if (auto bad = checkName(c.name, "parameter_changes.name")) {
      return bad;
    }
    if (auto bad = checkName(c.value, "parameter_changes.value", true)) {
      return bad;
    }
  }
  return std::nullopt;
}

Validation validate(const nav_msgs_msg_dds__OccupancyGrid_& s) {
  const auto& info = s.info;
  if (!std::isfinite(info.resolution) || info.resolution <= 0.0F) {
    return reject(reason::kBadResolution, "resolution is " + std::to_string(info.resolution));
  }
  if (info.width == 0 || info.height == 0 || info.width > kMaxGridSide ||
      info.height > kMaxGridSide) {
    return reject(reason::kBadDimensions,
                  std::to_string(info.width) + " x " + std::to_string(info.height) + " cells");
  }
  const auto& o = info.origin;
  if (auto bad = finite({{"origin.position.x", o.position.x},
                         {"origin.position.y", o.position.y},
                         {"origin.position.z", o.position.z},
                         {"origin.orientation.x", o.orientation.x},
                         {"origin.orientation.y", o.orientation.y},
                         {"origin.orientation.z", o.orientation.z},
                         {"origin.orientation.w", o.orientation.w}})) {
    return bad;
  }
  const auto data = elements(s.data);
  if (data.size() != std::uint64_t{info.width} * info.height) {
    return reject(reason::kDataSizeMismatch, "data has " + std::to_string(data.size()) +
                                                 " cells, the dimensions need " +
                                                 std::to_string(info.width * info.height));
  }
  for (const std::int8_t value : data) {
    if (value < -1 || value > 100) {
      return reject(reason::kOutOfRange, "occupancy " + std::to_string(value));
    }
  }
  return std::nullopt;
}

// ---- conversions -------------------------------------------------------------------------

gridgaze_HeadState toDds(const grid::HeadState& h) {
  return {h.pan, h.tilt, h.panStdDev, h.tiltStdDev, h.panVelocity, h.tiltVelocity};
}

grid::HeadState fromDds(const gridgaze_HeadState& h) {
  return {h.pan, h.tilt, h.pan_std_dev, h.tilt_std_dev, h.pan_velocity, h.tilt_velocity};
}

Sample<gridgaze_Percepts> toDds(const grid::CameraFrame& frame, RobotId who,
                                std::uint32_t frameNumber) {
  Sample<gridgaze_Percepts> sample;
  gridgaze_Percepts& s = *sample;
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = frame.time;
  s.frame = frameNumber;
  s.head = toDds(frame.head);
  for (std::size_t i = 0; i < 4; ++i) {
    s.field_of_view.corners[i] = toVector(frame.fieldOfView.corners[i]);
  }
  s.field_of_view.upper_clipped = frame.fieldOfView.upperClipped;
  const auto lines =
      resizeSequence(s.scanlines, static_cast<std::uint32_t>(frame.scanlines.size()));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const grid::ScanlinePercept& p = frame.scanlines[i];
    gridgaze_PerceptClass kind = gridgaze_PERCEPT_FREE;
    switch (p.kind) {
      case grid::PerceptClass::Obstacle:
        kind = gridgaze_PERCEPT_OBSTACLE;
        break;
      case grid::PerceptClass::Partial:
        kind = gridgaze_PERCEPT_PARTIAL;
        break;
      case grid::PerceptClass::Free:
        kind = gridgaze_PERCEPT_FREE;
        break;
    }
    lines[i] = {kind, toVector(p.start), toVector(p.point)};
  }
  return sample;
}

grid::CameraFrame fromDds(const gridgaze_Percepts& s) {
  grid::CameraFrame frame;
  frame.time = s.source_time;
  frame.head = fromDds(s.head);
  for (std::size_t i = 0; i < 4; ++i) {
    frame.fieldOfView.corners[i] = fromVector(s.field_of_view.corners[i]);
  }
  frame.fieldOfView.upperClipped = s.field_of_view.upper_clipped;
  const auto lines = elements(s.scanlines);
  frame.scanlines.reserve(lines.size());
  for (const auto& line : lines) {
    grid::ScanlinePercept p;
    switch (enumValue(line.kind)) {
      case gridgaze_PERCEPT_OBSTACLE:
        p.kind = grid::PerceptClass::Obstacle;
        break;
      case gridgaze_PERCEPT_PARTIAL:
        p.kind = grid::PerceptClass::Partial;
        break;
      case gridgaze_PERCEPT_FREE:
        p.kind = grid::PerceptClass::Free;
        break;
      default:
        throw std::invalid_argument("unknown percept class");
    }
    p.start = fromVector(line.start);
    p.point = fromVector(line.point);
    frame.scanlines.push_back(p);
  }
  return frame;
}

gridgaze_RobotState toDds(const grid::RobotState& state, RobotId who) {
  gridgaze_RobotState s{};
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = state.time;
  s.pose = {state.pose.x, state.pose.y, state.pose.theta};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      s.covariance[r * 3 + c] = state.covariance(r, c);
    }
  }
  s.localization_reliability = state.localizationReliability;
  s.fallen = state.fallen;
  s.pose_jumped = state.poseJumped;
  return s;
}

grid::RobotState fromDds(const gridgaze_RobotState& s) {
  grid::RobotState state;
  state.time = s.source_time;
  state.pose = {s.pose.x, s.pose.y, s.pose.theta};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      state.covariance(r, c) = s.covariance[r * 3 + c];
    }
  }
  state.localizationReliability = s.localization_reliability;
  state.fallen = s.fallen;
  state.poseJumped = s.pose_jumped;
  return state;
}

gridgaze_BallModel toDds(const grid::BallModel& ball, RobotId who) {
  gridgaze_BallModel s{};
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = ball.time;
  s.position = toVector(ball.position);
  s.velocity = toVector(ball.velocity);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      s.covariance[r * 2 + c] = ball.covariance(r, c);
    }
  }
  s.validity = ball.validity;
  return s;
}

grid::BallModel fromDds(const gridgaze_BallModel& s) {
  grid::BallModel ball;
  ball.time = s.source_time;
  ball.position = fromVector(s.position);
  ball.velocity = fromVector(s.velocity);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      ball.covariance(r, c) = s.covariance[r * 2 + c];
    }
  }
  ball.validity = s.validity;
  return ball;
}

namespace {
std::vector<std::uint8_t>& threadOctets() {
  static thread_local std::vector<std::uint8_t> octets;
  return octets;
}
}  // namespace

Sample<gridgaze_Grid> toDds(gridgaze_GridKind kind, const grid::GridMapBase& geometry,
                            std::span<const float> values, double sourceTime, RobotId who,
                            gridgaze_GridEncoding encoding) {
  if (values.size() != geometry.cellCount()) {
    throw std::invalid_argument("grid values do not match the geometry");
  }
  Sample<gridgaze_Grid> sample;
  gridgaze_Grid& s = *sample;
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = sourceTime;
  s.kind = kind;
  s.width = static_cast<std::uint32_t>(geometry.sizeX());
  s.height = static_cast<std::uint32_t>(geometry.sizeY());
  s.resolution = geometry.resolution();
  s.origin = poseOf(geometry);
  s.encoding = encoding;
  std::vector<std::uint8_t>& octets = threadOctets();
  GridCodec::forThisThread().encode(values, encoding, octets);
  assignSequence(s.data, std::span<const std::uint8_t>(octets));
  return sample;
}

grid::GridMapBase gridGeometry(const gridgaze_Grid& s) {
  return geometryOf(s.width, s.height, s.resolution, s.origin);
}

grid::GridMapBase gridGeometry(const gridgaze_TeamShare& s) {
  return geometryOf(s.width, s.height, s.resolution, s.origin);
}

Validation gridValues(const gridgaze_Grid& s, std::vector<float>& values) {
  return GridCodec::forThisThread().decode(elements(s.data), s.encoding,
                                           std::size_t{s.width} * s.height, values);
}

std::vector<float> gridValues(const gridgaze_Grid& s) {
  std::vector<float> values;
  if (const Validation bad = gridValues(s, values)) {
    throw std::invalid_argument("grid data: " + bad->detail);
  }
  return values;
}

builtin_interfaces_msg_dds__Time_ rosTime(double sourceTime) {
  const auto nanoseconds = std::llround(sourceTime * 1e9);
  return {static_cast<std::int32_t>(nanoseconds / 1000000000),
          static_cast<std::uint32_t>(nanoseconds % 1000000000)};
}

Sample<tf2_msgs_msg_dds__TFMessage_> toRosTf(const grid::Pose2& worldTrobot, double sourceTime,
                                             RobotId who) {
  Sample<tf2_msgs_msg_dds__TFMessage_> sample;
  const auto transforms = resizeSequence(sample->transforms, 1);
  auto& t = transforms[0];
  t.header.stamp = rosTime(sourceTime);
  assignString(t.header.frame_id, "map");
  assignString(t.child_frame_id, rosBaseLinkFrame(who.team, who.robot));
  t.transform.translation = {worldTrobot.x, worldTrobot.y, 0.0};
  t.transform.rotation = {0.0, 0.0, std::sin(worldTrobot.theta / 2.0),
                          std::cos(worldTrobot.theta / 2.0)};
  return sample;
}

Sample<nav_msgs_msg_dds__OccupancyGrid_> toRosMap(const grid::GridMapBase& geometry,
                                                  std::span<const float> probabilities,
                                                  double sourceTime) {
  if (probabilities.size() != geometry.cellCount()) {
    throw std::invalid_argument("map values do not match the geometry");
  }
  Sample<nav_msgs_msg_dds__OccupancyGrid_> sample;
  auto& s = *sample;
  s.header.stamp = rosTime(sourceTime);
  // REP 105 calls the fixed frame of a map "map": ours is the field frame C_w (2.3).
  assignString(s.header.frame_id, "map");
  s.info.map_load_time = s.header.stamp;
  s.info.resolution = static_cast<float>(geometry.resolution());
  s.info.width = static_cast<std::uint32_t>(geometry.sizeX());
  s.info.height = static_cast<std::uint32_t>(geometry.sizeY());
  const gridgaze_Pose2 origin = poseOf(geometry);
  s.info.origin.position = {origin.x, origin.y, 0.0};
  s.info.origin.orientation = {0.0, 0.0, std::sin(origin.theta / 2.0),
                               std::cos(origin.theta / 2.0)};
  const auto cells = resizeSequence(s.data, static_cast<std::uint32_t>(probabilities.size()));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const float p = probabilities[i];
    // Unknown by the thresholds of table 6.1 (a cell neither free nor occupied), not only at
    // exactly 0.5: ROS tools then colour what gridgaze calls unknown as unknown.
    const bool unknown =
        !std::isfinite(p) || (p >= grid::kFreeThreshold && p <= grid::kOccupiedThreshold);
    cells[i] = unknown ? std::int8_t{-1}
                       : static_cast<std::int8_t>(std::lround(std::clamp(p, 0.0F, 1.0F) * 100.0F));
  }
  return sample;
}

}  // namespace gridgaze::dds
