#include "dds/gaze_feed.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "convert_detail.hpp"
#include "dds/grid_codec.hpp"

namespace gridgaze::dds {

namespace {

using namespace detail;

gridgaze_MapObjectState toDds(const pipeline::MapObjectState& object) {
  const grid::MapObjectModel& m = object.model;
  gridgaze_MapObjectState s{};
  s.guid = object.guid;
  s.position = toVector(m.position);
  s.orientation = m.orientation;
  s.size = toVector(m.size);
  s.confidence = m.confidence;
  s.has_covariance = m.covariance.has_value();
  if (m.covariance) {
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) {
        s.covariance[r * 2 + c] = (*m.covariance)(r, c);
      }
    }
  }
  s.uncertainty_stretch = toVector(m.uncertaintyStretch);
  s.source_time = m.time;
  return s;
}

pipeline::MapObjectState fromDds(const gridgaze_MapObjectState& s) {
  pipeline::MapObjectState object;
  object.guid = s.guid;
  grid::MapObjectModel& m = object.model;
  m.position = fromVector(s.position);
  m.orientation = s.orientation;
  m.size = fromVector(s.size);
  m.confidence = s.confidence;
  if (s.has_covariance) {
    Eigen::Matrix2d c;
    c << s.covariance[0], s.covariance[1], s.covariance[2], s.covariance[3];
    m.covariance = c;
  }
  m.uncertaintyStretch = fromVector(s.uncertainty_stretch);
  m.time = s.source_time;
  return object;
}

Validation checkObject(const gridgaze_MapObjectState& s, std::size_t index) {
  const std::string name = "objects[" + std::to_string(index) + "]";
  const grid::MapObjectKind kind = grid::guidKind(s.guid & 0xFF'FFFF'FFFFULL);
  if (s.guid != grid::makeGuid(kind, static_cast<std::uint32_t>(s.guid)) ||
      !pipeline::carriedToGaze(kind)) {
    return reject(reason::kUnknownEnum, name + " has the GUID of a kind the feed does not carry");
  }
  if (auto bad = finite({{name + ".position.x", s.position.x},
                         {name + ".position.y", s.position.y},
                         {name + ".orientation", s.orientation},
                         {name + ".size.x", s.size.x},
                         {name + ".size.y", s.size.y},
                         {name + ".uncertainty_stretch.x", s.uncertainty_stretch.x},
                         {name + ".uncertainty_stretch.y", s.uncertainty_stretch.y},
                         {name + ".source_time", s.source_time}})) {
    return bad;
  }
  if (s.size.x < 0.0 || s.size.y < 0.0 || s.uncertainty_stretch.x < 0.0 ||
      s.uncertainty_stretch.y < 0.0) {
    return reject(reason::kOutOfRange, name + " has a negative size or stretch");
  }
  if (auto bad = checkUnitInterval(s.confidence, name + ".confidence")) {
    return bad;
  }
  return s.has_covariance ? checkCovariance(s.covariance, 2, name + ".covariance") : std::nullopt;
}

Validation checkCoverage(const gridgaze_GazeFeed& s) {
  const std::size_t length = s.team_coverage._buffer == nullptr ? 0 : s.team_coverage._length;
  if (s.coverage_cells == 0) {
    if (length == 0) {
      return std::nullopt;
    }
    return reject(reason::kDataSizeMismatch,
                  "team_coverage of " + std::to_string(length) + " octets for 0 cells");
  }
  if (s.coverage_cells > kMaxGridCells) {
    return reject(reason::kBadDimensions,
                  "team_coverage of " + std::to_string(s.coverage_cells) + " cells");
  }
  if (!GridCodec::supports(s.coverage_encoding)) {
    return reject(isKnownEncoding(s.coverage_encoding) ? reason::kUnsupportedEncoding
                                                       : reason::kUnknownEncoding,
                  "team_coverage in encoding " + std::to_string(enumValue(s.coverage_encoding)));
  }
  // Raw: the size; compressed: the envelope (the frame itself is checked as it is decoded).
  if (const std::size_t perCell = bytesPerCell(s.coverage_encoding); perCell > 0) {
    if (length != std::size_t{s.coverage_cells} * perCell) {
      return reject(reason::kDataSizeMismatch, "team_coverage of " + std::to_string(length) +
                                                   " octets for " +
                                                   std::to_string(s.coverage_cells) + " cells");
    }
    return std::nullopt;
  }
  const std::size_t raw =
      std::size_t{s.coverage_cells} *
      (enumValue(s.coverage_encoding) == gridgaze_GRID_ENCODING_FLOAT32_ZSTD ? sizeof(float) : 1U);
  const team::FrameCheck frame =
      team::checkFrameEnvelope(std::span<const std::uint8_t>(s.team_coverage._buffer, length), raw);
  if (!frame.ok()) {
    return reject(reason::kBadZstdFrame, "team_coverage: " + frame.detail);
  }
  return std::nullopt;
}

}  // namespace

Sample<gridgaze_GazeFeed> toDds(const pipeline::GazeFeed& feed, const gridgaze_Grid& obstacleMap,
                                RobotId who, gridgaze_GridEncoding coverageEncoding) {
  static_assert(std::endian::native == std::endian::little,
                "GRID_ENCODING_FLOAT32 is little-endian; a big-endian host must swap");
  Sample<gridgaze_GazeFeed> sample;
  gridgaze_GazeFeed& s = *sample;
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = feed.time;
  gridgaze_Grid& map = s.obstacle_map;
  map.team = obstacleMap.team;
  map.robot = obstacleMap.robot;
  map.source_time = obstacleMap.source_time;
  map.kind = obstacleMap.kind;
  map.width = obstacleMap.width;
  map.height = obstacleMap.height;
  map.resolution = obstacleMap.resolution;
  map.origin = obstacleMap.origin;
  map.encoding = obstacleMap.encoding;
  assignSequence(map.data, elements(obstacleMap.data));
  s.robot_state = toDds(feed.robot, who);
  s.head = toDds(feed.head);
  s.ball = toDds(feed.ball, who);
  s.team_ball = feed.ballSource == pipeline::BallSource::Team;
  const std::size_t n = std::min<std::size_t>(feed.objects.size(), 64);
  auto objects = resizeSequence(s.objects, static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    objects[i] = toDds(feed.objects[i]);
  }
  s.coverage_encoding = coverageEncoding;
  s.coverage_cells = static_cast<std::uint32_t>(feed.teamCoverage.size());
  if (!feed.teamCoverage.empty()) {
    std::vector<std::uint8_t> octets;
    GridCodec::forThisThread().encode(feed.teamCoverage, coverageEncoding, octets);
    assignSequence(s.team_coverage, std::span<const std::uint8_t>(octets));
  }
  return sample;
}

Validation validate(const gridgaze_GazeFeed& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "gaze_feed")) {
    return bad;
  }
  const gridgaze_Grid& map = s.obstacle_map;
  if (s.robot_state.team != s.team || s.robot_state.robot != s.robot || s.ball.team != s.team ||
      s.ball.robot != s.robot || map.team != s.team || map.robot != s.robot) {
    return reject(reason::kInconsistent,
                  "obstacle_map, robot_state or ball names another robot than the feed");
  }
  if (auto bad = validate(map)) {
    return Rejection{bad->reason, "obstacle_map: " + bad->detail};
  }
  if (enumValue(map.kind) != gridgaze_GRID_OBSTACLE || map.source_time != s.source_time) {
    return reject(reason::kInconsistent,
                  "obstacle_map is no ObstacleGridMap of the feed's source time");
  }
  if (s.coverage_cells != 0 && s.coverage_cells != std::uint64_t{map.width} * map.height) {
    return reject(reason::kInconsistent, "team_coverage of " + std::to_string(s.coverage_cells) +
                                             " cells for an obstacle map of " +
                                             std::to_string(std::uint64_t{map.width} * map.height));
  }
  if (auto bad = validate(s.robot_state)) {
    return Rejection{bad->reason, "robot_state: " + bad->detail};
  }
  if (auto bad = checkHead(s.head)) {
    return bad;
  }
  if (auto bad = validate(s.ball)) {
    return Rejection{bad->reason, "ball: " + bad->detail};
  }
  const auto objects = elements(s.objects);
  if (objects.size() > 64) {
    return reject(reason::kTooLarge, std::to_string(objects.size()) + " objects");
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (auto bad = checkObject(objects[i], i)) {
      return bad;
    }
  }
  return checkCoverage(s);
}

Validation fromDds(const gridgaze_GazeFeed& s, pipeline::GazeFeed& feed) {
  feed.time = s.source_time;
  feed.robot = fromDds(s.robot_state);
  feed.head = fromDds(s.head);
  feed.ball = fromDds(s.ball);
  feed.ballSource = s.team_ball ? pipeline::BallSource::Team : pipeline::BallSource::Own;
  feed.objects.clear();
  for (const gridgaze_MapObjectState& object : elements(s.objects)) {
    feed.objects.push_back(fromDds(object));
  }
  feed.teamCoverage.clear();
  if (s.coverage_cells == 0) {
    return std::nullopt;
  }
  if (Validation bad = GridCodec::forThisThread().decode(
          elements(s.team_coverage), s.coverage_encoding, s.coverage_cells, feed.teamCoverage)) {
    feed.teamCoverage.clear();
    return Rejection{bad->reason, "team_coverage: " + bad->detail};
  }
  // The team evidence as probabilities (team::TeamCoverage): within [0, 1], or no probability.
  for (std::size_t i = 0; i < feed.teamCoverage.size(); ++i) {
    if (!(feed.teamCoverage[i] >= 0.0F && feed.teamCoverage[i] <= 1.0F)) {
      feed.teamCoverage.clear();
      return Rejection{reason::kOutOfRange,
                       "team_coverage: cell " + std::to_string(i) + " is not in [0, 1]"};
    }
  }
  return std::nullopt;
}

}  // namespace gridgaze::dds
