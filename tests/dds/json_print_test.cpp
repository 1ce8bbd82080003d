// The JSON printers of gridgaze-inspect: every type prints as one well-formed JSON object with
// its fields, long arrays as length and prefix, non-finite numbers as null.
#include "json_print.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <limits>

#include "dds/convert.hpp"

namespace gridgaze::dds::inspect {
namespace {

// A strict recursive-descent check of JSON syntax (RFC 8259), enough to catch a missing comma
// or bracket in the printers.
class JsonChecker {
 public:
  explicit JsonChecker(std::string_view text) : s_(text) {}
  bool valid() {
    skip();
    if (!value()) {
      return false;
    }
    skip();
    return i_ == s_.size();
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) {
      ++i_;
    }
  }
  bool literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) {
      return false;
    }
    i_ += word.size();
    return true;
  }
  bool string() {
    if (i_ >= s_.size() || s_[i_] != '"') {
      return false;
    }
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\\') {
        ++i_;
      } else if (s_[i_] == '"') {
        ++i_;
        return true;
      } else if (static_cast<unsigned char>(s_[i_]) < 0x20) {
        return false;
      }
    }
    return false;
  }
  bool number() {
    const std::size_t start = i_;
    if (i_ < s_.size() && s_[i_] == '-') {
      ++i_;
    }
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' ||
                              s_[i_] == 'e' || s_[i_] == 'E' || s_[i_] == '+' || s_[i_] == '-')) {
      ++i_;
    }
    return i_ > start;
  }
  template <class F>
  bool list(char close, F&& element) {
    ++i_;
    skip();
    if (i_ < s_.size() && s_[i_] == close) {
      ++i_;
      return true;
    }
    for (;;) {
      skip();
      if (!element()) {
        return false;
      }
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == close) {
        ++i_;
        return true;
      }
      return false;
    }
  }
  bool value() {
    if (i_ >= s_.size()) {
      return false;
    }
    switch (s_[i_]) {
      case '{':
        return list('}', [this] {
          if (!string()) {
            return false;
          }
          skip();
          if (i_ >= s_.size() || s_[i_] != ':') {
            return false;
          }
          ++i_;
          skip();
          return value();
        });
      case '[':
        return list(']', [this] { return value(); });
      case '"':
        return string();
      case 't':
        return literal("true");
      case 'f':
        return literal("false");
      case 'n':
        return literal("null");
      default:
        return number();
    }
  }
  std::string_view s_;
  std::size_t i_ = 0;
};

template <class T>
std::string json(const T& sample) {
  Json j;
  print(j, sample);
  return j.str();
}

void expectJson(const std::string& text, std::initializer_list<std::string_view> parts) {
  EXPECT_TRUE(JsonChecker(text).valid()) << text;
  for (const auto part : parts) {
    EXPECT_NE(text.find(part), std::string::npos) << part << " missing in " << text;
  }
}

TEST(JsonPrint, TheCheckerRejectsBrokenJson) {
  EXPECT_TRUE(JsonChecker(R"({"a":[1,2,{"b":null}],"c":"x\"y"})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":1 "b":2})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":[1,2})").valid());
  EXPECT_FALSE(JsonChecker(R"({"a":1,})").valid());
}

TEST(JsonPrint, EveryTypePrintsAsOneJsonObjectWithItsFields) {
  grid::CameraFrame frame;
  frame.time = 2.5;
  frame.fieldOfView.corners.fill(Eigen::Vector2d(1.0, 2.0));
  frame.scanlines.resize(20);
  expectJson(json(*toDds(frame, {1, 2}, 7)),
             {R"("robot":2)", R"("frame":7)", R"("scanlines":{"length":20,"prefix":[)",
              R"("kind":"free")", R"("corners":[{"x":1,"y":2})"});

  grid::RobotState state;
  state.pose.theta = std::numeric_limits<double>::quiet_NaN();
  expectJson(json(toDds(state, {1, 2})),
             {R"("theta":null)", R"("covariance":[)", R"("pose_jumped":false)"});
  expectJson(json(toDds(grid::BallModel{}, {1, 2})), {R"("validity":0)", R"("velocity":)"});

  const grid::GridMapBase geometry = grid::GridMapBase::covering({0, 0}, {2, 2}, 0.5);
  const std::vector<float> cells(geometry.cellCount(), 0.5F);
  expectJson(json(*toDds(gridgaze_GRID_ENTROPY, geometry, cells, 1.0, {1, 2})),
             {R"("kind":"entropy")", R"("encoding":"float32")", R"("data":{"length":64,)",
              R"("width":4)"});

  Sample<gridgaze_TeamShare> share;
  share->version = 1;
  share->encoding = gridgaze_GRID_ENCODING_UINT8_ZSTD;
  expectJson(json(*share), {R"("version":1)", R"("encoding":"uint8+zstd")", R"("payload":[])"});

  Sample<gridgaze_GazeCommand> gaze;
  gaze->behavior = gridgaze_HEAD_SEARCH_BALL;
  resizeSequence(gaze->candidates, 2);
  expectJson(json(*gaze), {R"("behavior":"search-ball")", R"("candidates":[{"target")"});

  gridgaze_ParamRequest request{};
  assignString(request.name, "max-age");
  assignString(request.value, "say \"4000\"\n");
  expectJson(json(request), {R"("name":"max-age")", R"("value":"say \"4000\"\n")"});
  gridgaze_ParamReply reply{};
  reply.accepted = true;
  expectJson(json(reply), {R"("accepted":true)", R"("message":"")"});

  Sample<gridgaze_ServiceStatus> status;
  assignString(status->service, "gaze");
  const auto r = resizeSequence(status->rejections, 1);
  assignString(r[0].reason, "non_finite");
  r[0].count = 3;
  const auto v = resizeSequence(status->stats, 2);
  assignString(v[0].name, "targets_chosen");
  v[0].value = 5;
  assignString(v[1].name, "teammates_alive");
  v[1].value = 2;
  expectJson(
      json(*status),
      {R"("service":"gaze")", R"("rejections":[{"reason":"non_finite","count":3}])",
       R"("stats":[{"name":"targets_chosen","value":5},{"name":"teammates_alive","value":2}])",
       R"("parameter_changes":[])"});

  const std::vector<float> p(geometry.cellCount(), 0.2F);
  expectJson(json(*toRosMap(geometry, p, 3.0)),
             {R"("frame_id":"map")", R"("sec":3)", R"("data":{"length":16,"prefix":[20,)"});
}

TEST(JsonPrint, UnknownEnumeratorsPrintAsUnknown) {
  gridgaze_GazeCommand gaze{};
  setEnumValue(gaze.behavior, 99U);
  expectJson(json(gaze), {R"("behavior":"unknown")"});
}

}  // namespace
}  // namespace gridgaze::dds::inspect
