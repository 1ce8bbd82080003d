#include "json_print.hpp"

#include <cmath>
#include <cstdio>

#include "dds/sample.hpp"

namespace gridgaze::dds::inspect {

void Json::separate() {
  if (needComma_) {
    out_ += ',';
  }
  needComma_ = false;
}

Json& Json::beginObject() {
  separate();
  out_ += '{';
  return *this;
}
Json& Json::endObject() {
  out_ += '}';
  needComma_ = true;
  return *this;
}
Json& Json::beginArray() {
  separate();
  out_ += '[';
  return *this;
}
Json& Json::endArray() {
  out_ += ']';
  needComma_ = true;
  return *this;
}
Json& Json::key(std::string_view name) {
  value(name);
  out_ += ':';
  needComma_ = false;
  return *this;
}
Json& Json::value(double v) {
  if (!std::isfinite(v)) {
    return null();
  }
  separate();
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  out_ += buffer;
  needComma_ = true;
  return *this;
}
Json& Json::value(std::int64_t v) {
  separate();
  out_ += std::to_string(v);
  needComma_ = true;
  return *this;
}
Json& Json::value(std::uint64_t v) {
  separate();
  out_ += std::to_string(v);
  needComma_ = true;
  return *this;
}
Json& Json::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  needComma_ = true;
  return *this;
}
Json& Json::value(std::string_view v) {
  separate();
  out_ += '"';
  for (const char c : v) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out_ += buffer;
        } else {
          out_ += c;
        }
    }
  }
  out_ += '"';
  needComma_ = true;
  return *this;
}
Json& Json::null() {
  separate();
  out_ += "null";
  needComma_ = true;
  return *this;
}

namespace {

void vector(Json& j, std::string_view name, const gridgaze_Vector2& v) {
  j.key(name).beginObject().key("x").value(v.x).key("y").value(v.y).endObject();
}

void pose(Json& j, std::string_view name, const gridgaze_Pose2& p) {
  j.key(name).beginObject();
  j.key("x").value(p.x).key("y").value(p.y).key("theta").value(p.theta);
  j.endObject();
}

void doubles(Json& j, std::string_view name, const double* values, std::size_t n) {
  j.key(name).beginArray();
  for (std::size_t i = 0; i < n; ++i) {
    j.value(values[i]);
  }
  j.endArray();
}

// A sequence printed whole when short, else as its length and a prefix.
template <class Seq, class F>
void sequence(Json& j, std::string_view name, const Seq& seq, F&& element) {
  const auto items = elements(seq);
  j.key(name);
  const bool cut = items.size() > kPrefix;
  if (cut) {
    j.beginObject().key("length").value(static_cast<std::uint64_t>(items.size())).key("prefix");
  }
  j.beginArray();
  for (std::size_t i = 0; i < items.size() && i < kPrefix; ++i) {
    element(items[i]);
  }
  j.endArray();
  if (cut) {
    j.endObject();
  }
}

std::string_view perceptClass(const gridgaze_PerceptClass& c) {
  switch (enumValue(c)) {
    case gridgaze_PERCEPT_OBSTACLE:
      return "obstacle";
    case gridgaze_PERCEPT_PARTIAL:
      return "partial";
    case gridgaze_PERCEPT_FREE:
      return "free";
  }
  return "unknown";
}

std::string_view gridKind(const gridgaze_GridKind& k) {
  switch (enumValue(k)) {
    case gridgaze_GRID_OBSTACLE:
      return "obstacle";
    case gridgaze_GRID_OCCUPANCY:
      return "occupancy";
    case gridgaze_GRID_ENTROPY:
      return "entropy";
  }
  return "unknown";
}

std::string_view encoding(const gridgaze_GridEncoding& e) {
  switch (enumValue(e)) {
    case gridgaze_GRID_ENCODING_FLOAT32:
      return "float32";
    case gridgaze_GRID_ENCODING_UINT8:
      return "uint8";
    case gridgaze_GRID_ENCODING_FLOAT32_ZSTD:
      return "float32+zstd";
    case gridgaze_GRID_ENCODING_UINT8_ZSTD:
      return "uint8+zstd";
    case gridgaze_GRID_ENCODING_LEVELS11_ZSTD:
      return "levels11+zstd";
  }
  return "unknown";
}

std::string_view behavior(const gridgaze_HeadBehavior& b) {
  switch (enumValue(b)) {
    case gridgaze_HEAD_ENTROPY_GAZE:
      return "entropy-gaze";
    case gridgaze_HEAD_LOOK_AT_BALL:
      return "look-at-ball";
    case gridgaze_HEAD_SEARCH_BALL:
      return "search-ball";
    case gridgaze_HEAD_RELOCALIZE:
      return "relocalize";
    case gridgaze_HEAD_HOLD:
      return "hold";
  }
  return "unknown";
}

void octets(Json& j, std::string_view name, const dds_sequence_octet& data) {
  sequence(j, name, data, [&](std::uint8_t v) { j.value(static_cast<std::uint64_t>(v)); });
}

void head(Json& j, const gridgaze_HeadState& h) {
  j.key("head").beginObject();
  j.key("pan").value(h.pan).key("tilt").value(h.tilt);
  j.key("pan_std_dev").value(h.pan_std_dev).key("tilt_std_dev").value(h.tilt_std_dev);
  j.key("pan_velocity").value(h.pan_velocity).key("tilt_velocity").value(h.tilt_velocity);
  j.endObject();
}

}  // namespace

void print(Json& j, const gridgaze_Percepts& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time).key("frame").value(s.frame);
  head(j, s.head);
  j.key("field_of_view").beginObject().key("corners").beginArray();
  for (const auto& c : s.field_of_view.corners) {
    j.beginObject().key("x").value(c.x).key("y").value(c.y).endObject();
  }
  j.endArray().key("upper_clipped").value(s.field_of_view.upper_clipped).endObject();
  sequence(j, "scanlines", s.scanlines, [&](const gridgaze_ScanlinePercept& p) {
    j.beginObject().key("kind").value(perceptClass(p.kind));
    vector(j, "start", p.start);
    vector(j, "point", p.point);
    j.endObject();
  });
  j.endObject();
}

void print(Json& j, const gridgaze_RobotState& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time);
  pose(j, "pose", s.pose);
  doubles(j, "covariance", s.covariance, 9);
  j.key("localization_reliability").value(s.localization_reliability);
  j.key("fallen").value(s.fallen).key("pose_jumped").value(s.pose_jumped);
  j.endObject();
}

void print(Json& j, const gridgaze_BallModel& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time);
  vector(j, "position", s.position);
  vector(j, "velocity", s.velocity);
  doubles(j, "covariance", s.covariance, 4);
  j.key("validity").value(s.validity);
  j.endObject();
}

void print(Json& j, const gridgaze_Grid& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time).key("kind").value(gridKind(s.kind));
  j.key("width").value(s.width).key("height").value(s.height);
  j.key("resolution").value(s.resolution);
  pose(j, "origin", s.origin);
  j.key("encoding").value(encoding(s.encoding));
  octets(j, "data", s.data);
  j.endObject();
}

void print(Json& j, const gridgaze_TeamShare& s) {
  j.beginObject();
  j.key("version").value(s.version);
  printKey(j, s);
  j.key("sequence_number").value(s.sequence_number).key("source_time").value(s.source_time);
  pose(j, "pose", s.pose);
  j.key("localization_reliability").value(s.localization_reliability);
  j.key("width").value(s.width).key("height").value(s.height);
  j.key("resolution").value(s.resolution);
  pose(j, "origin", s.origin);
  j.key("encoding").value(encoding(s.encoding));
  j.key("ball").beginObject();
  j.key("validity").value(s.ball.validity).key("age").value(s.ball.age);
  j.key("position").beginObject().key("x").value(s.ball.position[0]);
  j.key("y").value(s.ball.position[1]).endObject();
  j.key("velocity").beginObject().key("x").value(s.ball.velocity[0]);
  j.key("y").value(s.ball.velocity[1]).endObject();
  j.key("covariance").beginObject().key("xx").value(s.ball.covariance[0]);
  j.key("xy").value(s.ball.covariance[1]).key("yy").value(s.ball.covariance[2]).endObject();
  j.endObject();
  octets(j, "payload", s.payload);
  j.endObject();
}

// FrameTimes (ns of the DDS clock) as "times": {...}.
static void frameTimes(Json& j, const gridgaze_FrameTimes& t) {
  j.key("times").beginObject().key("mapper_received").value(t.mapper_received);
  j.key("mapper_sent").value(t.mapper_sent).key("gaze_received").value(t.gaze_received);
  j.key("gaze_sent").value(t.gaze_sent).endObject();
}

void print(Json& j, const gridgaze_GazeCommand& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time).key("sequence_number").value(s.sequence_number);
  j.key("behavior").value(behavior(s.behavior));
  vector(j, "target", s.target);
  j.key("pan").value(s.pan).key("tilt").value(s.tilt);
  sequence(j, "candidates", s.candidates, [&](const gridgaze_GazeCandidate& c) {
    j.beginObject();
    vector(j, "target", c.target);
    j.key("pan").value(c.pan).key("tilt").value(c.tilt).key("entropy").value(c.entropy);
    j.key("weight").value(c.weight).key("fove").value(c.fove);
    j.endObject();
  });
  frameTimes(j, s.times);
  j.endObject();
}

void print(Json& j, const gridgaze_GazeFeed& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time);
  j.key("robot_state");
  print(j, s.robot_state);
  head(j, s.head);
  j.key("ball");
  print(j, s.ball);
  j.key("team_ball").value(static_cast<bool>(s.team_ball));
  sequence(j, "objects", s.objects, [&](const gridgaze_MapObjectState& o) {
    j.beginObject().key("guid").value(o.guid);
    vector(j, "position", o.position);
    j.key("orientation").value(o.orientation);
    vector(j, "size", o.size);
    j.key("confidence").value(o.confidence).key("has_covariance").value(o.has_covariance);
    doubles(j, "covariance", o.covariance, 4);
    vector(j, "uncertainty_stretch", o.uncertainty_stretch);
    j.key("source_time").value(o.source_time);
    j.endObject();
  });
  j.key("coverage_encoding").value(encoding(s.coverage_encoding));
  octets(j, "team_coverage", s.team_coverage);
  frameTimes(j, s.times);
  j.endObject();
}

void print(Json& j, const gridgaze_ParamRequest& s) {
  j.beginObject();
  printKey(j, s);
  j.key("request_id").value(s.request_id).key("requester").value(stringOf(s.requester));
  j.key("service").value(stringOf(s.service)).key("name").value(stringOf(s.name));
  j.key("value").value(stringOf(s.value));
  j.endObject();
}

void print(Json& j, const gridgaze_ParamReply& s) {
  j.beginObject();
  printKey(j, s);
  j.key("request_id").value(s.request_id).key("requester").value(stringOf(s.requester));
  j.key("service").value(stringOf(s.service)).key("name").value(stringOf(s.name));
  j.key("accepted").value(s.accepted).key("value").value(stringOf(s.value));
  j.key("message").value(stringOf(s.message));
  j.endObject();
}

void print(Json& j, const gridgaze_ServiceStatus& s) {
  j.beginObject();
  printKey(j, s);
  j.key("service").value(stringOf(s.service)).key("source_time").value(s.source_time);
  j.key("cycles").value(s.cycles);
  j.key("cycle_time_min").value(s.cycle_time_min);
  j.key("cycle_time_median").value(s.cycle_time_median);
  j.key("cycle_time_max").value(s.cycle_time_max);
  j.key("samples_received").value(s.samples_received);
  j.key("samples_rejected").value(s.samples_rejected);
  j.key("rejections").beginArray();
  for (const auto& r : elements(s.rejections)) {
    j.beginObject().key("reason").value(stringOf(r.reason)).key("count").value(r.count);
    j.endObject();
  }
  j.endArray();
  j.key("stats").beginArray();
  for (const auto& v : elements(s.stats)) {
    j.beginObject().key("name").value(stringOf(v.name)).key("value").value(v.value).endObject();
  }
  j.endArray();
  j.key("parameter_changes").beginArray();
  for (const auto& c : elements(s.parameter_changes)) {
    j.beginObject().key("source_time").value(c.source_time);
    j.key("name").value(stringOf(c.name)).key("value").value(stringOf(c.value)).endObject();
  }
  j.endArray();
  j.endObject();
}

void print(Json& j, const nav_msgs_msg_dds__OccupancyGrid_& s) {
  j.beginObject();
  j.key("header").beginObject();
  j.key("stamp").beginObject().key("sec").value(s.header.stamp.sec);
  j.key("nanosec").value(s.header.stamp.nanosec).endObject();
  j.key("frame_id").value(stringOf(s.header.frame_id)).endObject();
  const auto& info = s.info;
  j.key("info").beginObject();
  j.key("resolution").value(static_cast<double>(info.resolution));
  j.key("width").value(info.width).key("height").value(info.height);
  j.key("origin").beginObject();
  j.key("position").beginObject().key("x").value(info.origin.position.x);
  j.key("y").value(info.origin.position.y).key("z").value(info.origin.position.z).endObject();
  j.key("orientation").beginObject().key("x").value(info.origin.orientation.x);
  j.key("y").value(info.origin.orientation.y).key("z").value(info.origin.orientation.z);
  j.key("w").value(info.origin.orientation.w).endObject();
  j.endObject().endObject();
  sequence(j, "data", s.data, [&](std::int8_t v) { j.value(static_cast<std::int64_t>(v)); });
  j.endObject();
}

void print(Json& j, const gridgaze_Path& s) {
  j.beginObject();
  printKey(j, s);
  j.key("source_time").value(s.source_time);
  j.key("status").value(static_cast<std::int64_t>(s.status));
  j.key("planner").value(static_cast<std::int64_t>(s.planner));
  vector(j, "goal", s.goal);
  j.key("length").value(s.length).key("cost").value(s.cost);
  sequence(j, "waypoints", s.waypoints, [&](const gridgaze_Vector2& v) {
    j.beginObject().key("x").value(v.x).key("y").value(v.y).endObject();
  });
  j.endObject();
}

void print(Json& j, const nav_msgs_msg_dds__Path_& s) {
  j.beginObject();
  j.key("header").beginObject();
  j.key("stamp").beginObject().key("sec").value(s.header.stamp.sec);
  j.key("nanosec").value(s.header.stamp.nanosec).endObject();
  j.key("frame_id").value(stringOf(s.header.frame_id)).endObject();
  sequence(j, "poses", s.poses, [&](const geometry_msgs_msg_dds__PoseStamped_& p) {
    j.beginObject().key("x").value(p.pose.position.x).key("y").value(p.pose.position.y);
    j.endObject();
  });
  j.endObject();
}

void print(Json& j, const tf2_msgs_msg_dds__TFMessage_& s) {
  j.beginObject();
  sequence(j, "transforms", s.transforms, [&](const geometry_msgs_msg_dds__TransformStamped_& t) {
    j.beginObject().key("stamp").beginObject().key("sec").value(t.header.stamp.sec);
    j.key("nanosec").value(t.header.stamp.nanosec).endObject();
    j.key("frame_id").value(stringOf(t.header.frame_id));
    j.key("child_frame_id").value(stringOf(t.child_frame_id));
    const auto& v = t.transform.translation;
    const auto& q = t.transform.rotation;
    j.key("translation").beginObject().key("x").value(v.x).key("y").value(v.y);
    j.key("z").value(v.z).endObject();
    j.key("rotation").beginObject().key("x").value(q.x).key("y").value(q.y).key("z").value(q.z);
    j.key("w").value(q.w).endObject();
    j.endObject();
  });
  j.endObject();
}

}  // namespace gridgaze::dds::inspect
