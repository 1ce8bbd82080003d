#include "dds/gaze_feed.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "convert_detail.hpp"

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
  if (!pipeline::carriedToGaze(grid::guidKind(s.guid))) {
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
  if (length == 0) {
    return std::nullopt;
  }
  const std::uint32_t encoding = enumValue(s.coverage_encoding);
  if (encoding != gridgaze_GRID_ENCODING_UINT8 && encoding != gridgaze_GRID_ENCODING_FLOAT32) {
    return reject(isKnownEncoding(s.coverage_encoding) ? reason::kUnsupportedEncoding
                                                       : reason::kUnknownEncoding,
                  "team_coverage in encoding " + std::to_string(encoding));
  }
  if (encoding == gridgaze_GRID_ENCODING_FLOAT32) {
    if (length % sizeof(float) != 0) {
      return reject(reason::kDataSizeMismatch,
                    "team_coverage of " + std::to_string(length) + " octets is no float array");
    }
    for (std::size_t i = 0; i < length / sizeof(float); ++i) {
      float value = 0.0F;
      std::memcpy(&value, s.team_coverage._buffer + i * sizeof value, sizeof value);
      if (!(value >= 0.0F && value <= 1.0F)) {
        return reject(reason::kOutOfRange,
                      "team_coverage cell " + std::to_string(i) + " is not in [0, 1]");
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Sample<gridgaze_GazeFeed> toDds(const pipeline::GazeFeed& feed, RobotId who,
                                gridgaze_GridEncoding coverageEncoding) {
  static_assert(std::endian::native == std::endian::little,
                "GRID_ENCODING_FLOAT32 is little-endian; a big-endian host must swap");
  Sample<gridgaze_GazeFeed> sample;
  gridgaze_GazeFeed& s = *sample;
  s.team = who.team;
  s.robot = who.robot;
  s.source_time = feed.time;
  s.robot_state = toDds(feed.robot, who);
  s.head = toDds(feed.head);
  s.ball = toDds(feed.ball, who);
  const std::size_t n = std::min<std::size_t>(feed.objects.size(), 64);
  auto objects = resizeSequence(s.objects, static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    objects[i] = toDds(feed.objects[i]);
  }
  s.coverage_encoding = coverageEncoding;
  const std::size_t cells = feed.teamCoverage.size();
  if (enumValue(coverageEncoding) == gridgaze_GRID_ENCODING_FLOAT32) {
    auto octets = resizeSequence(s.team_coverage, static_cast<std::uint32_t>(cells * 4));
    std::memcpy(octets.data(), feed.teamCoverage.data(), cells * sizeof(float));
  } else {
    auto octets = resizeSequence(s.team_coverage, static_cast<std::uint32_t>(cells));
    for (std::size_t i = 0; i < cells; ++i) {
      octets[i] = static_cast<std::uint8_t>(std::lround(255.0F * feed.teamCoverage[i]));
    }
  }
  return sample;
}

Validation validate(const gridgaze_GazeFeed& s) {
  if (auto bad = checkSender(s.robot, s.source_time, "gaze_feed")) {
    return bad;
  }
  if (s.robot_state.team != s.team || s.robot_state.robot != s.robot || s.ball.team != s.team ||
      s.ball.robot != s.robot) {
    return reject(reason::kInconsistent, "robot_state or ball names another robot than the feed");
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

void fromDds(const gridgaze_GazeFeed& s, pipeline::GazeFeed& feed) {
  feed.time = s.source_time;
  feed.robot = fromDds(s.robot_state);
  feed.head = fromDds(s.head);
  feed.ball = fromDds(s.ball);
  feed.objects.clear();
  for (const gridgaze_MapObjectState& object : elements(s.objects)) {
    feed.objects.push_back(fromDds(object));
  }
  const auto octets = elements(s.team_coverage);
  if (enumValue(s.coverage_encoding) == gridgaze_GRID_ENCODING_FLOAT32) {
    feed.teamCoverage.resize(octets.size() / sizeof(float));
    std::memcpy(feed.teamCoverage.data(), octets.data(), feed.teamCoverage.size() * sizeof(float));
  } else {
    feed.teamCoverage.resize(octets.size());
    for (std::size_t i = 0; i < octets.size(); ++i) {
      feed.teamCoverage[i] = static_cast<float>(octets[i]) / 255.0F;
    }
  }
}

}  // namespace gridgaze::dds
