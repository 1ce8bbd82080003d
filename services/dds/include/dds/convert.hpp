// The edge between DDS samples and library types: conversions of the percepts.hpp types (and of
// grid maps) to and from the idlc-generated structs, and validation that rejects a malformed
// sample with a reason before any of it reaches a map (DESIGN.md: bad input is rejected with a
// clear message, counted, and the service goes on). Libraries never see DDS types.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dds/sample.hpp"
#include "dds/topics.hpp"
#include "dds/types.hpp"
#include "grid/grid_map.hpp"
#include "grid/percepts.hpp"

namespace gridgaze::dds {

// Stable reason keys: services count rejections by these (ServiceStatus.rejections).
namespace reason {
inline constexpr std::string_view kNonFinite = "non_finite";  // NaN or infinity
inline constexpr std::string_view kNegativeTime = "negative_time";
inline constexpr std::string_view kBadRobotId = "bad_robot_id";  // robot 0 as a sender
inline constexpr std::string_view kReliabilityOutOfRange = "reliability_out_of_range";
inline constexpr std::string_view kOutOfRange = "out_of_range";  // other values off their range
inline constexpr std::string_view kBadCovariance = "bad_covariance";  // asymmetric, negative var.
inline constexpr std::string_view kUnknownEnum = "unknown_enum";      // class, kind, behaviour
inline constexpr std::string_view kUnknownEncoding = "unknown_encoding";
inline constexpr std::string_view kUnsupportedEncoding = "unsupported_encoding";
inline constexpr std::string_view kBadResolution = "bad_resolution";  // <= 0 or not finite
inline constexpr std::string_view kBadDimensions = "bad_dimensions";  // 0 or over the limits
inline constexpr std::string_view kDataSizeMismatch = "data_size_mismatch";
inline constexpr std::string_view kBadZstdFrame = "bad_zstd_frame";  // no magic, over the bound
inline constexpr std::string_view kTooLarge = "too_large";
inline constexpr std::string_view kUnsupportedVersion = "unsupported_version";
inline constexpr std::string_view kBadString = "bad_string";  // empty or unterminated
inline constexpr std::string_view kInconsistent = "inconsistent";
inline constexpr std::string_view kInvalidBall = "invalid_ball";  // a team share's ball
}  // namespace reason

// Why a sample was rejected: `reason` is one of the keys above, `detail` names the field.
struct Rejection {
  std::string_view reason;
  std::string detail;
};
using Validation = std::optional<Rejection>;  // nullopt: the sample is fine

// Limits (scanlines: grid::kMaxScanlines, the camera sensor model's): a 7.4 m x 5.4 m carpet at
// 1 cm is 740 x 540 cells; these leave room and still bound
// the memory a single sample can make a service allocate.
inline constexpr std::uint32_t kMaxGridSide = 4096;
inline constexpr std::uint64_t kMaxGridCells = 4u << 20;

Validation validate(const gridgaze_Percepts& sample);
Validation validate(const gridgaze_RobotState& sample);
Validation validate(const gridgaze_BallModel& sample);
Validation validate(const gridgaze_Grid& sample);
Validation validate(const gridgaze_TeamShare& sample);
Validation validate(const gridgaze_GazeCommand& sample);
Validation validate(const gridgaze_ParamRequest& sample);
Validation validate(const gridgaze_ParamReply& sample);
Validation validate(const gridgaze_ServiceStatus& sample);
Validation validate(const nav_msgs_msg_dds__OccupancyGrid_& sample);

// Octets per cell of a raw encoding (0 for the compressed ones), and whether it is known.
// By reference: an unknown value must not be loaded through the enum type (sample.hpp).
std::size_t bytesPerCell(const gridgaze_GridEncoding& encoding);
bool isKnownEncoding(const gridgaze_GridEncoding& encoding);

// Library type -> sample. `who` fills the key. The fromDds functions expect a sample that
// validate() accepted; they throw std::invalid_argument on an unknown enumerator.
Sample<gridgaze_Percepts> toDds(const grid::CameraFrame& frame, RobotId who,
                                std::uint32_t frameNumber);
gridgaze_RobotState toDds(const grid::RobotState& state, RobotId who);  // no dynamic members
gridgaze_BallModel toDds(const grid::BallModel& ball, RobotId who);     // no dynamic members

gridgaze_HeadState toDds(const grid::HeadState& head);
grid::CameraFrame fromDds(const gridgaze_Percepts& sample);
grid::HeadState fromDds(const gridgaze_HeadState& head);
grid::RobotState fromDds(const gridgaze_RobotState& sample);
grid::BallModel fromDds(const gridgaze_BallModel& sample);

// A grid map's geometry and cell values (row-major, x fastest, one float per cell in [0, 1]) as
// a Grid sample: GRID_ENCODING_FLOAT32 (exact), GRID_ENCODING_UINT8 (round(255·p), a quarter of
// the bytes, error ≤ 1/510), or either as a zstd frame (grid_codec.hpp: what a robot's maps cross
// a lossy link in). Not the team share's eleven levels.
Sample<gridgaze_Grid> toDds(gridgaze_GridKind kind, const grid::GridMapBase& geometry,
                            std::span<const float> values, double sourceTime, RobotId who,
                            gridgaze_GridEncoding encoding = gridgaze_GRID_ENCODING_FLOAT32);
// The geometry of a Grid or TeamShare sample (validated).
grid::GridMapBase gridGeometry(const gridgaze_Grid& sample);
grid::GridMapBase gridGeometry(const gridgaze_TeamShare& sample);
// The cell values of a validated Grid sample in any of its encodings, or why they cannot be read
// (a corrupt zstd frame, cells out of [0, 1]).
Validation gridValues(const gridgaze_Grid& sample, std::vector<float>& values);
// The same, throwing std::invalid_argument when they cannot be read (tools and tests).
std::vector<float> gridValues(const gridgaze_Grid& sample);

// builtin_interfaces/Time of a source time (s, >= 0): whole seconds and nanoseconds in [0, 1e9).
builtin_interfaces_msg_dds__Time_ rosTime(double sourceTime);
// rt/tf (tf2_msgs/TFMessage): one transform map -> team<T>/robot<R>/base_link, the robot's pose
// estimate worldTrobot at `sourceTime` (the map frame is the field frame C_w, as toRosMap's).
Sample<tf2_msgs_msg_dds__TFMessage_> toRosTf(const grid::Pose2& worldTrobot, double sourceTime,
                                             RobotId who);

// nav_msgs/OccupancyGrid of a probability map for RViz2: frame "map" (REP 105; our world frame),
// origin the world pose of cell (0, 0)'s corner, data round(100 p); a cell unknown by table 6.1's
// thresholds (free 0.45 <= p <= 0.55 occupied) becomes -1, ROS's "unknown". sourceTime >= 0 (a
// validated sample's).
Sample<nav_msgs_msg_dds__OccupancyGrid_> toRosMap(const grid::GridMapBase& geometry,
                                                  std::span<const float> probabilities,
                                                  double sourceTime);

}  // namespace gridgaze::dds
