// What gridgaze-view (issue 18 item 1) shows of a team, kept apart from DDS and HTTP so that it
// can be tested: the samples of a robot's topics reduced to what the page draws (RobotPicture),
// grids as octets in base64, service statuses with a measured rate, and the JSON of the
// server-sent events that carry all of it to the page. The edge (view_main.cpp) only takes
// samples, validates them and calls these.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dds/types.hpp"
#include "grid/field_geometry.hpp"
#include "grid/grid_map.hpp"

namespace gridgaze::view {

// JSON text of a string (quoted, escaped) and of a number (null when not finite: JSON has no NaN).
std::string jsonString(std::string_view text);
std::string jsonNumber(double value);

// RFC 4648 base64 with padding.
std::string base64(std::span<const std::uint8_t> bytes);
// Cell values in [0, 1] as octets round(255 v), clamped; a value that is not a number becomes 0.
std::vector<std::uint8_t> cellOctets(std::span<const float> values);

// One grid for the page: geometry, source time, what value 1 means (1 for a probability,
// kEntropyMapFullScale bits for the entropy map) and the cells as base64 octets, row-major from
// cell (0, 0), x fastest.
std::string gridJson(const grid::GridMapBase& geometry, std::span<const float> values,
                     double sourceTime, double fullScale);

// The field for the page (world frame, m): carpet, outline, centre line, centre circle, goal areas
// as line segments and circles, goals, poles and line-crossing landmarks; drawn as
// grid::drawFieldLines draws them.
std::string fieldJson(const grid::FieldGeometry& field);

struct PoseView {
  double x = 0.0, y = 0.0, theta = 0.0;  // m, rad: worldTrobot
  double reliability = 0.0;
  bool fallen = false;
  double time = 0.0;  // s, source time
};
struct BallView {
  double x = 0.0, y = 0.0;  // m, world frame
  double validity = 0.0;
  bool team = false;  // the team ball (fused from the teammates'), not the robot's own
};
struct ObjectView {
  bool opponent = false;  // else a teammate
  double x = 0.0, y = 0.0, confidence = 0.0, size = 0.0;
};
struct CandidateView {
  double x = 0.0, y = 0.0, entropy = 0.0, weight = 0.0, fove = 0.0;
};
struct GazeView {
  std::string behavior;  // "entropy_gaze", "look_at_ball", ...
  double x = 0.0, y = 0.0, pan = 0.0, tilt = 0.0;
  std::vector<CandidateView> candidates;  // best first
};

// Everything but the maps the page draws for one robot, from the newest sample of each topic.
struct RobotPicture {
  int robot = 0;
  std::optional<PoseView> pose;                            // gaze_feed's robot_state
  std::optional<std::array<Eigen::Vector2d, 4>> fovRobot;  // percepts, robot frame
  std::optional<BallView> ownBall;                         // gridgaze/ball
  std::optional<BallView> gazeBall;                        // gaze_feed's ball (own or team)
  std::vector<ObjectView> objects;                         // gaze_feed's teammates and opponents
  std::optional<GazeView> gaze;                            // gaze_command
};

// Samples that gridgaze::dds::validate accepted into the picture.
void takeFeed(const gridgaze_GazeFeed& sample, RobotPicture& picture);
void takeBall(const gridgaze_BallModel& sample, RobotPicture& picture);
void takePercepts(const gridgaze_Percepts& sample, RobotPicture& picture);
void takeCommand(const gridgaze_GazeCommand& sample, RobotPicture& picture);

// The field of view's corners in the world frame: robot-frame corners placed at `pose`.
std::array<Eigen::Vector2d, 4> fovInWorld(const std::array<Eigen::Vector2d, 4>& corners,
                                          const PoseView& pose);
std::string robotJson(const RobotPicture& picture);

// A service's cycle rate from the cycle counter of its statuses and their arrival times: the
// cycles between the two newest statuses at least minSpan apart, divided by the time between them.
// A status a second (StatusReporter) gives a rate over about one second.
class RateMeter {
 public:
  explicit RateMeter(double minSpan = 0.5) : minSpan_(minSpan) {}
  void add(std::uint64_t cycles, double arrival);       // arrival in s of a steady clock
  std::optional<double> rate() const { return rate_; }  // Hz

 private:
  double minSpan_;
  std::optional<std::pair<std::uint64_t, double>> last_;
  std::optional<double> rate_;
};

// A service's status for the page's table: key, measured rate, cycle times (ms), received,
// rejected, rejections by reason, and its own stats (latencies among them).
std::string statusJson(const gridgaze_ServiceStatus& status, std::optional<double> rate);

// The state of the page at one instant: the dynamic part as one JSON object (without its closing
// brace it is extended by the maps) and each robot's maps, each with a version that changes when
// a new map arrived, so that a connection is sent a map only once.
struct Snapshot {
  std::uint64_t sequence = 0;
  std::string dynamicJson;  // {"t":..,"robots":[..],"services":[..],...}
  struct Map {
    std::uint64_t version = 0;
    std::string json;  // gridJson
  };
  std::map<std::pair<int, std::string>, Map> maps;  // (robot, "occupancy" | "entropy")
};

// The data of one server-sent event for a connection that has seen the maps of `seen` (updated
// to what this event carries): dynamicJson plus "maps":[{"robot":R,"kind":K,...grid},..] for the
// maps whose version is newer.
std::string eventJson(const Snapshot& snapshot,
                      std::map<std::pair<int, std::string>, std::uint64_t>& seen);

}  // namespace gridgaze::view
