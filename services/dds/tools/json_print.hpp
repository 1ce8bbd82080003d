// JSON text of gridgaze samples for gridgaze-inspect. Hand-written printers of the generated C
// structs: this is display, not serialisation (DDS does that). Large arrays are printed as
// their length and a short prefix, so that one sample stays one readable line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "dds/types.hpp"

namespace gridgaze::dds::inspect {

// A minimal JSON writer that places the commas itself. Non-finite numbers become null (JSON
// has no NaN), which keeps a malformed sample printable.
class Json {
 public:
  Json& beginObject();
  Json& endObject();
  Json& beginArray();
  Json& endArray();
  Json& key(std::string_view name);
  Json& value(double v);
  Json& value(std::int64_t v);
  Json& value(std::uint64_t v);
  Json& value(std::int32_t v) { return value(static_cast<std::int64_t>(v)); }
  Json& value(std::uint32_t v) { return value(static_cast<std::uint64_t>(v)); }
  Json& value(std::uint16_t v) { return value(static_cast<std::uint64_t>(v)); }
  Json& value(bool v);
  Json& value(std::string_view v);
  Json& value(const char* v) { return value(v == nullptr ? std::string_view() : v); }
  Json& null();

  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  bool needComma_ = false;
};

// Arrays longer than this are printed as {"length": n, "prefix": [first kPrefix elements]}.
inline constexpr std::size_t kPrefix = 8;

void print(Json& json, const gridgaze_Percepts& s);
void print(Json& json, const gridgaze_RobotState& s);
void print(Json& json, const gridgaze_BallModel& s);
void print(Json& json, const gridgaze_Grid& s);
void print(Json& json, const gridgaze_TeamShare& s);
void print(Json& json, const gridgaze_GazeCommand& s);
void print(Json& json, const gridgaze_GazeFeed& s);
void print(Json& json, const gridgaze_ParamRequest& s);
void print(Json& json, const gridgaze_ParamReply& s);
void print(Json& json, const gridgaze_ServiceStatus& s);
void print(Json& json, const nav_msgs_msg_dds__OccupancyGrid_& s);
void print(Json& json, const gridgaze_Path& s);
void print(Json& json, const nav_msgs_msg_dds__Path_& s);
void print(Json& json, const tf2_msgs_msg_dds__TFMessage_& s);

// The key fields only (what an invalid sample, the notice of an instance's end, carries).
template <class T>
void printKey(Json& json, const T& s) {
  if constexpr (RobotKeyed<T>) {
    json.key("team").value(s.team).key("robot").value(s.robot);
  }
}

}  // namespace gridgaze::dds::inspect
