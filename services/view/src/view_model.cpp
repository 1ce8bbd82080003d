#include "view/view_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "grid/map_object.hpp"

namespace gridgaze::view {

namespace {

// "[a,b,...]" of numbers. Appended, not "[" + ...: GCC 12 warns (-Wrestrict) on a literal plus a
// temporary string once inlined (a false positive, GCC bug 105329).
std::string numbers(std::initializer_list<double> values) {
  std::string out = "[";
  for (const double v : values) {
    if (out.size() > 1) {
      out += ',';
    }
    out += jsonNumber(v);
  }
  out += ']';
  return out;
}

std::string point(double x, double y) {
  return numbers({x, y});
}

std::string segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return numbers({a.x(), a.y(), b.x(), b.y()});
}

std::string ballJson(const BallView& ball) {
  return "{\"x\":" + jsonNumber(ball.x) + ",\"y\":" + jsonNumber(ball.y) +
         ",\"validity\":" + jsonNumber(ball.validity) +
         ",\"team\":" + (ball.team ? "true" : "false") + "}";
}

const char* behaviorName(const gridgaze_HeadBehavior& behavior) {
  switch (behavior) {
    case gridgaze_HEAD_ENTROPY_GAZE:
      return "entropy_gaze";
    case gridgaze_HEAD_LOOK_AT_BALL:
      return "look_at_ball";
    case gridgaze_HEAD_SEARCH_BALL:
      return "search_ball";
    case gridgaze_HEAD_RELOCALIZE:
      return "relocalize";
    case gridgaze_HEAD_HOLD:
      return "hold";
  }
  return "unknown";
}

}  // namespace

std::string jsonString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) {
    return "null";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) |
                            std::uint32_t{bytes[i + 2]};
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (rest == 2) {
      v |= std::uint32_t{bytes[i + 1]} << 8;
    }
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::vector<std::uint8_t> cellOctets(std::span<const float> values) {
  std::vector<std::uint8_t> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    const float clamped = v > 0.0F ? (v < 1.0F ? v : 1.0F) : 0.0F;  // NaN fails both: 0
    out[i] = static_cast<std::uint8_t>(std::lround(255.0F * clamped));
  }
  return out;
}

std::string gridJson(const grid::GridMapBase& geometry, std::span<const float> values,
                     double sourceTime, double fullScale) {
  const Eigen::Isometry2d& worldTmap = geometry.worldTmap();
  const double heading = std::atan2(worldTmap.linear()(1, 0), worldTmap.linear()(0, 0));
  return "{\"width\":" + std::to_string(geometry.sizeX()) +
         ",\"height\":" + std::to_string(geometry.sizeY()) +
         ",\"resolution\":" + jsonNumber(geometry.resolution()) + ",\"origin\":[" +
         jsonNumber(worldTmap.translation().x()) + "," + jsonNumber(worldTmap.translation().y()) +
         "," + jsonNumber(heading) + "],\"time\":" + jsonNumber(sourceTime) +
         ",\"scale\":" + jsonNumber(fullScale) + ",\"cells\":\"" + base64(cellOctets(values)) +
         "\"}";
}

std::string fieldJson(const grid::FieldGeometry& field) {
  const grid::FieldDimensions& d = field.dimensions();
  const double hx = 0.5 * d.fieldLength;
  const double hy = 0.5 * d.fieldWidth;
  using V = Eigen::Vector2d;
  std::vector<std::pair<V, V>> lines{{V(-hx, -hy), V(hx, -hy)},
                                     {V(hx, -hy), V(hx, hy)},
                                     {V(hx, hy), V(-hx, hy)},
                                     {V(-hx, hy), V(-hx, -hy)},
                                     {V(0.0, -hy), V(0.0, hy)}};
  for (const double side : {-1.0, 1.0}) {
    const double x0 = side * hx;
    const double x1 = side * (hx - d.goalAreaLength);
    const double ay = 0.5 * d.goalAreaWidth;
    lines.push_back({V(x0, -ay), V(x1, -ay)});
    lines.push_back({V(x1, -ay), V(x1, ay)});
    lines.push_back({V(x1, ay), V(x0, ay)});
  }
  std::string out =
      "{\"carpet\":{\"origin\":" + point(field.carpetOrigin().x(), field.carpetOrigin().y()) +
      ",\"size\":" + point(field.carpetSize().x(), field.carpetSize().y()) +
      "},\"lineWidth\":" + jsonNumber(d.lineWidth) + ",\"lines\":[";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out += i > 0 ? "," : "";
    out += segment(lines[i].first, lines[i].second);
  }
  out += "],\"circles\":[[0,0," + jsonNumber(0.5 * d.centreCircleDiameter) + "]],\"goals\":[";
  const auto goals = field.goals();
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const grid::GoalBox& g = goals[i];
    out += std::string(i > 0 ? "," : "") + "{\"name\":" + jsonString(g.name) +
           ",\"centre\":" + point(g.centre.x(), g.centre.y()) +
           ",\"size\":" + point(g.size.x(), g.size.y()) + "}";
  }
  out += "],\"landmarks\":[";
  const auto landmarks = field.landmarks();
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const grid::Landmark& l = landmarks[i];
    out += std::string(i > 0 ? "," : "") + "{\"name\":" + jsonString(l.name) +
           ",\"pole\":" + (l.kind == grid::LandmarkKind::Pole ? "true" : "false") +
           ",\"at\":" + point(l.position.x(), l.position.y()) + "}";
  }
  return out + "],\"poleRadius\":" + jsonNumber(d.poleRadius) + "}";
}

void takeFeed(const gridgaze_GazeFeed& sample, RobotPicture& picture) {
  const gridgaze_RobotState& s = sample.robot_state;
  picture.pose = PoseView{s.pose.x, s.pose.y,     s.pose.theta, s.localization_reliability,
                          s.fallen, s.source_time};
  picture.gazeBall = BallView{sample.ball.position.x, sample.ball.position.y, sample.ball.validity,
                              sample.team_ball};
  picture.objects.clear();
  for (std::uint32_t i = 0; i < sample.objects._length; ++i) {
    const gridgaze_MapObjectState& o = sample.objects._buffer[i];
    // Only teammates and opponents travel (gaze_feed.idl); anything else is not drawn.
    const grid::MapObjectKind kind = grid::guidKind(o.guid);
    if (kind != grid::MapObjectKind::Teammate && kind != grid::MapObjectKind::Opponent) {
      continue;
    }
    picture.objects.push_back({kind == grid::MapObjectKind::Opponent, o.position.x, o.position.y,
                               o.confidence, o.size.x});
  }
}

void takeBall(const gridgaze_BallModel& sample, RobotPicture& picture) {
  picture.ownBall = BallView{sample.position.x, sample.position.y, sample.validity, false};
}

void takePercepts(const gridgaze_Percepts& sample, RobotPicture& picture) {
  std::array<Eigen::Vector2d, 4> corners;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    corners[i] = {sample.field_of_view.corners[i].x, sample.field_of_view.corners[i].y};
  }
  picture.fovRobot = corners;
}

void takeCommand(const gridgaze_GazeCommand& sample, RobotPicture& picture) {
  GazeView gaze{
      behaviorName(sample.behavior), sample.target.x, sample.target.y, sample.pan, sample.tilt, {}};
  for (std::uint32_t i = 0; i < sample.candidates._length; ++i) {
    const gridgaze_GazeCandidate& c = sample.candidates._buffer[i];
    gaze.candidates.push_back({c.target.x, c.target.y, c.entropy, c.weight, c.fove});
  }
  picture.gaze = std::move(gaze);
}

std::array<Eigen::Vector2d, 4> fovInWorld(const std::array<Eigen::Vector2d, 4>& corners,
                                          const PoseView& pose) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  std::array<Eigen::Vector2d, 4> out;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    out[i] = {pose.x + c * corners[i].x() - s * corners[i].y(),
              pose.y + s * corners[i].x() + c * corners[i].y()};
  }
  return out;
}

std::string robotJson(const RobotPicture& picture) {
  std::string out = "{\"robot\":" + std::to_string(picture.robot);
  if (picture.pose) {
    const PoseView& p = *picture.pose;
    out += ",\"pose\":{\"x\":" + jsonNumber(p.x) + ",\"y\":" + jsonNumber(p.y) +
           ",\"theta\":" + jsonNumber(p.theta) + ",\"reliability\":" + jsonNumber(p.reliability) +
           ",\"fallen\":" + (p.fallen ? "true" : "false") + ",\"time\":" + jsonNumber(p.time) + "}";
    if (picture.fovRobot) {
      out += ",\"fov\":[";
      const auto world = fovInWorld(*picture.fovRobot, p);
      for (std::size_t i = 0; i < world.size(); ++i) {
        out += i > 0 ? "," : "";
        out += point(world[i].x(), world[i].y());
      }
      out += "]";
    }
  }
  if (picture.ownBall) {
    out += ",\"ball\":" + ballJson(*picture.ownBall);
  }
  if (picture.gazeBall) {
    out += ",\"gazeBall\":" + ballJson(*picture.gazeBall);
  }
  out += ",\"objects\":[";
  for (std::size_t i = 0; i < picture.objects.size(); ++i) {
    const ObjectView& o = picture.objects[i];
    out += std::string(i > 0 ? "," : "") + "{\"opponent\":" + (o.opponent ? "true" : "false") +
           ",\"x\":" + jsonNumber(o.x) + ",\"y\":" + jsonNumber(o.y) +
           ",\"confidence\":" + jsonNumber(o.confidence) + ",\"size\":" + jsonNumber(o.size) + "}";
  }
  out += "]";
  if (picture.gaze) {
    const GazeView& g = *picture.gaze;
    out += ",\"gaze\":{\"behavior\":" + jsonString(g.behavior) + ",\"target\":" + point(g.x, g.y) +
           ",\"pan\":" + jsonNumber(g.pan) + ",\"tilt\":" + jsonNumber(g.tilt) +
           ",\"candidates\":[";
    for (std::size_t i = 0; i < g.candidates.size(); ++i) {
      const CandidateView& c = g.candidates[i];
      out += std::string(i > 0 ? "," : "") + "[" + jsonNumber(c.x) + "," + jsonNumber(c.y) + "," +
             jsonNumber(c.entropy) + "," + jsonNumber(c.weight) + "," + jsonNumber(c.fove) + "]";
    }
    out += "]}";
  }
  return out + "}";
}

void RateMeter::add(std::uint64_t cycles, double arrival) {
  if (last_ && cycles < last_->first) {
    last_.reset();  // the service restarted: its counter began again
    rate_.reset();
  }
  if (!last_) {
    last_ = {cycles, arrival};
    return;
  }
  const double span = arrival - last_->second;
  if (span < minSpan_) {
    return;  // two statuses in a burst: wait for one a period later
  }
  rate_ = static_cast<double>(cycles - last_->first) / span;
  last_ = {cycles, arrival};
}

std::string statusJson(const gridgaze_ServiceStatus& status, std::optional<double> rate) {
  std::string out =
      "{\"robot\":" + std::to_string(status.robot) + ",\"service\":" + jsonString(status.service) +
      ",\"rate\":" + (rate ? jsonNumber(*rate) : "null") +
      ",\"cycles\":" + std::to_string(status.cycles) +
      ",\"time\":" + jsonNumber(status.source_time) + ",\"cycleMs\":[" +
      jsonNumber(1e3 * status.cycle_time_min) + "," + jsonNumber(1e3 * status.cycle_time_median) +
      "," + jsonNumber(1e3 * status.cycle_time_max) +
      "],\"received\":" + std::to_string(status.samples_received) +
      ",\"rejected\":" + std::to_string(status.samples_rejected) + ",\"rejections\":{";
  for (std::uint32_t i = 0; i < status.rejections._length; ++i) {
    const gridgaze_RejectionCount& r = status.rejections._buffer[i];
    out += std::string(i > 0 ? "," : "") + jsonString(r.reason) + ":" + std::to_string(r.count);
  }
  out += "},\"stats\":{";
  for (std::uint32_t i = 0; i < status.stats._length; ++i) {
    const gridgaze_StatValue& s = status.stats._buffer[i];
    out += std::string(i > 0 ? "," : "") + jsonString(s.name) + ":" + std::to_string(s.value);
  }
  return out + "}}";
}

std::string eventJson(const Snapshot& snapshot,
                      std::map<std::pair<int, std::string>, std::uint64_t>& seen) {
  std::string maps;
  for (const auto& [key, map] : snapshot.maps) {
    auto& version = seen[key];
    if (map.version <= version) {
      continue;
    }
    version = map.version;
    // {"robot":R,"kind":"occupancy",<the grid's members>}
    maps += std::string(maps.empty() ? "" : ",") + "{\"robot\":" + std::to_string(key.first) +
            ",\"kind\":" + jsonString(key.second) + "," + map.json.substr(1);
  }
  std::string out = snapshot.dynamicJson;
  if (out.empty() || out.back() != '}') {
    out = "{}";
  }
  out.pop_back();
  return out + (out.size() > 1 ? "," : "") + "\"maps\":[" + maps + "]}";
}

}  // namespace gridgaze::view
