// ObstacleMapModeling (thesis 6.1, 6.2, 6.2.1): the per-frame mapping pipeline of one robot.
// It owns the ObstacleGridMap (CountGridCell, updated by the camera sensor model and aged), the
// Static- and DynamicMapObjectList, and composes the OccupancyGridMap from them; it suspends
// updates while the robot lies on the ground or its localization has jumped.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/camera_model.hpp"
#include "grid/camera_sensor_model.hpp"
#include "grid/field_geometry.hpp"
#include "grid/map_object.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/maps.hpp"
#include "grid/parameter_table.hpp"
#include "grid/percepts.hpp"

namespace grid {

enum class FrameStatus : std::uint8_t {
  Updated,    // the ObstacleGridMap was updated from the frame's percepts
  Suspended,  // failure handling (6.2.1): no update, aging went on
  Disabled,   // generate-obstacles-map is off
  Rejected,   // bad input: nothing changed at all
};
enum class SuspendReason : std::uint8_t {
  None,
  NoCameraFrame,  // update() without an image (e.g. no camera matrix)
  Fallen,         // the robot lies on the ground
  PoseJump,       // the localization jumped in this frame
  PoseSettling,   // after a jump, the pose has not been consistent for pose-settle-time yet
};
const char* toString(FrameStatus status);
const char* toString(SuspendReason reason);

// What one call of update() did.
struct FrameResult {
  FrameStatus status = FrameStatus::Updated;
  SuspendReason suspendReason = SuspendReason::None;
  const char* rejection = nullptr;  // why a frame was rejected (static text)
  int updateIndex = 0;              // UpdateIndex of the frame
  SensorUpdateStats sensor;
  bool aged = false;
  bool occupancyGenerated = false;
  int teammodelsRemoved = 0;  // by max-teammodel-age
};

// Running totals since construction (or reset()).
struct MappingCounters {
  std::uint64_t frames = 0;
  std::uint64_t updated = 0;
  std::uint64_t suspendedNoCamera = 0;
  std::uint64_t suspendedFallen = 0;
  std::uint64_t suspendedPose = 0;  // jump or settling
  std::uint64_t disabled = 0;
  std::uint64_t rejected = 0;
  std::uint64_t poseJumps = 0;
  std::uint64_t teammodelsRemoved = 0;
  std::uint64_t rejectedModels = 0;  // teammate or ball models with non-finite numbers
  SensorUpdateStats sensor;
  std::string lastRejection;
};

class ObstacleMapModeling {
 public:
  explicit ObstacleMapModeling(const FieldGeometry& field = FieldGeometry{},
                               const CameraModel& camera = CameraModel{},
                               const MappingParameters& parameters = MappingParameters{});
  // The parameter table points into this object.
  ObstacleMapModeling(const ObstacleMapModeling&) = delete;
  ObstacleMapModeling& operator=(const ObstacleMapModeling&) = delete;

  // One camera frame (6.2): the ObstacleGridMap is updated from the percepts through the camera
  // sensor model, scaled by the localization reliability, then every cell not updated is aged;
  // the OccupancyGridMap is composed. Updates are suspended while `robot.fallen`, in the frame
  // of a localization jump and until the pose has settled (6.2.1); aging goes on. A frame or
  // state with non-finite numbers (or time running backwards) is rejected and changes nothing.
  FrameResult update(const CameraFrame& frame, const RobotState& robot);
  // A frame without an image (6.2.1: no camera matrix while fallen, so no percepts): aging, pose
  // tracking and composition only.
  FrameResult update(const RobotState& robot);

  // Models pushed into the DynamicMapObjectList by GUID (6.2: "pushes their information back
  // into the corresponding MapObject identified by its GUID"). A teammate is drawn as a Gaussian
  // of its footprint (or of `covariance`), with its localization reliability as confidence;
  // teammates older than max-teammodel-age are removed. False for non-finite input.
  bool updateTeammate(std::uint32_t id, const Pose2& pose, double time, double reliability,
                      const std::optional<Eigen::Matrix2d>& covariance = std::nullopt);
  // The own ball model, with validity as confidence (drawn only with draw-ball; always there
  // for its entropy, 6.3.1).
  bool updateBall(const BallModel& ball);

  // Composes the OccupancyGridMap now from the current ObstacleGridMap and object lists (6.2),
  // as update() does at the end of every frame; for a consumer that changed the dynamic list
  // between frames (e.g. a teammate's shared grid arrived).
  void composeOccupancyMap();
  // Whether update() composes the OccupancyGridMap at the end of every frame (on by default, as
  // 6.2 describes it). A pipeline that publishes the OccupancyGridMap at a lower rate turns this
  // off and calls composeOccupancyMap() when it needs the map.
  void setComposeEachFrame(bool on) { composeEachFrame_ = on; }

  const ObstacleGridMap& obstacleMap() const { return obstacleMap_; }
  const OccupancyGridMap& occupancyMap() const { return occupancyMap_; }
  const StaticMapObjectList& staticObjects() const { return staticObjects_; }
  const DynamicMapObjectList& dynamicObjects() const { return dynamicObjects_; }
  // For team/: teammates' shared grids and opponents go in here (kinds TeamShare, Opponent
  // are aged by max-teammodel-age like teammates, since their data comes from teammates).
  DynamicMapObjectList& dynamicObjects() { return dynamicObjects_; }
  const CameraSensorModel& sensorModel() const { return sensorModel_; }
  const FieldGeometry& field() const { return field_; }

  const MappingParameters& parameters() const { return params_; }
  // Replaces all parameters; a new map-resolution or max-count rebuilds (and so clears) the
  // maps. Values are taken as given: validate them through parameterTable() first when they
  // come from outside.
  void setParameters(const MappingParameters& parameters);
  // Table 6.1 (and the extra keys) bound to the live parameters: set()/setFromString() or
  // loadParameterFile() on it take effect on the next frame.
  ParameterTable& parameterTable() { return table_; }

  const MappingCounters& counters() const { return counters_; }
  // Forgets the maps, the teammates, the ball, the pose history and the counters.
  void reset();

  // Failure handling state (6.2.1).
  bool settling() const { return settling_; }
  const RobotState* lastRobotState() const { return haveLast_ ? &lastRobot_ : nullptr; }
  // The projected field of view of the last accepted camera frame (robot frame), for pictures.
  const FieldOfView* lastFieldOfView() const {
    return haveFieldOfView_ ? &lastFieldOfView_ : nullptr;
  }
  double lastTime() const { return lastTime_; }

 private:
  FrameResult process(const CameraFrame* frame, const RobotState& robot);
  static const char* validate(const RobotState& robot);
  FrameResult reject(const char* reason);
  bool trackPose(const RobotState& robot, double now);
  int removeOldTeammodels(double now);
  void applyParameters();

  FieldGeometry field_;
  MappingParameters params_;
  ParameterTable table_;
  // What the maps were built with, to notice when a parameter change needs a rebuild.
  double builtResolution_;
  CountGridCell builtCell_;  // the cell parameters (c_max, prior) the ObstacleGridMap was made with
  ObstacleGridMap obstacleMap_;
  OccupancyGridMap occupancyMap_;
  StaticMapObjectList staticObjects_;
  DynamicMapObjectList dynamicObjects_;
  CameraSensorModel sensorModel_;
  MappingCounters counters_;

  bool haveLast_ = false;
  RobotState lastRobot_;
  bool haveFieldOfView_ = false;
  FieldOfView lastFieldOfView_;
  double lastTime_ = 0.0;
  bool settling_ = false;
  double settleStart_ = 0.0;
  bool composeEachFrame_ = true;
  std::vector<Guid> stale_;  // scratch of removeOldTeammodels
};

}  // namespace grid
