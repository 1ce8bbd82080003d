#include "grid/obstacle_map_modeling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace grid {
namespace {

std::shared_ptr<const MapObjectDrawing> gaussianDrawing() {
  static const auto drawing = std::make_shared<const MapObjectDrawingGaussian>();
  return drawing;
}
std::shared_ptr<const MapObjectDrawing> noDrawing() {
  static const auto drawing = std::make_shared<const MapObjectDrawingNone>();
  return drawing;
}
std::shared_ptr<const EntropyEstimator> gaussianEstimator() {
  static const auto estimator = std::make_shared<const MapObjectEntropyEstimatorGaussian>();
  return estimator;
}

// Kinds whose data a teammate sent, and which max-teammodel-age therefore ages out.
bool fromTeammates(MapObjectKind kind) {
  return kind == MapObjectKind::Teammate || kind == MapObjectKind::TeamShare ||
         kind == MapObjectKind::Opponent;
}

}  // namespace

const char* toString(FrameStatus status) {
  switch (status) {
    case FrameStatus::Updated:
      return "updated";
    case FrameStatus::Suspended:
      return "suspended";
    case FrameStatus::Disabled:
      return "disabled";
    case FrameStatus::Rejected:
      return "rejected";
  }
  return "unknown";
}

const char* toString(SuspendReason reason) {
  switch (reason) {
    case SuspendReason::None:
      return "none";
    case SuspendReason::NoCameraFrame:
      return "no-camera-frame";
    case SuspendReason::Fallen:
      return "fallen";
    case SuspendReason::PoseJump:
      return "pose-jump";
    case SuspendReason::PoseSettling:
      return "pose-settling";
  }
  return "unknown";
}

ObstacleMapModeling::ObstacleMapModeling(const FieldGeometry& field, const CameraModel& camera,
                                         const MappingParameters& parameters)
    : field_(field),
      params_(parameters),
      table_(mappingParameterTable(params_)),
      builtResolution_(parameters.resolution),
      builtCell_(obstacleCell(parameters)),
      obstacleMap_(field.carpetGrid(parameters.resolution), builtCell_),
      occupancyMap_(field.carpetGrid(parameters.resolution)),
      staticObjects_(field),
      sensorModel_(camera, CameraSensorModelParameters::from(parameters)) {
  table_.onChange([this](const std::string&) { applyParameters(); });
  stale_.reserve(16);
}

void ObstacleMapModeling::setParameters(const MappingParameters& parameters) {
  params_ = parameters;
  applyParameters();
}

void ObstacleMapModeling::applyParameters() {
  sensorModel_.setParameters(CameraSensorModelParameters::from(params_));
  const CountGridCell cell = obstacleCell(params_);
  if (params_.resolution != builtResolution_ || cell.maxCount() != builtCell_.maxCount() ||
      cell.priorCount() != builtCell_.priorCount()) {
    // A new geometry or cell model (c_max, prior) needs new cells; what the old map knew cannot
    // be carried over without resampling, and a map that is relearnt within a few seconds is not
    // worth it.
    obstacleMap_ = ObstacleGridMap(field_.carpetGrid(params_.resolution), cell);
    occupancyMap_ = OccupancyGridMap(field_.carpetGrid(params_.resolution));
    builtResolution_ = params_.resolution;
    builtCell_ = cell;
  }
  // The ball's drawing follows draw-ball.
  const Guid ball = makeGuid(MapObjectKind::Ball, 0);
  if (const MapObject* existing = dynamicObjects_.find(ball)) {
    MapObject copy = *existing;
    copy.drawing = params_.drawBall ? gaussianDrawing() : noDrawing();
    dynamicObjects_.upsert(ball, std::move(copy));
  }
}

void ObstacleMapModeling::reset() {
  obstacleMap_.reset();
  occupancyMap_.reset();
  dynamicObjects_.clear();
  counters_ = MappingCounters{};
  haveLast_ = false;
  haveFieldOfView_ = false;
  lastTime_ = 0.0;
  settling_ = false;
  settleStart_ = 0.0;
}

const char* ObstacleMapModeling::validate(const RobotState& robot) {
  if (!std::isfinite(robot.time)) {
    return "robot state time is not finite";
  }
  if (!robot.pose.isFinite()) {
    return "robot pose is not finite";
  }
  if (!robot.covariance.allFinite()) {
    return "robot pose covariance is not finite";
  }
  if (!(robot.localizationReliability >= 0.0 && robot.localizationReliability <= 1.0)) {
    return "localization reliability is not in [0, 1]";
  }
  return nullptr;
}

FrameResult ObstacleMapModeling::reject(const char* reason) {
  ++counters_.rejected;
  counters_.lastRejection = reason;
  FrameResult result;
  result.status = FrameStatus::Rejected;
  result.rejection = reason;
  result.updateIndex = obstacleMap_.currentUpdateIndex();
  return result;
}

bool ObstacleMapModeling::trackPose(const RobotState& robot, double now) {
  bool jumped = robot.poseJumped;
  if (haveLast_ && !jumped) {
    const double distance = (robot.pose.position() - lastRobot_.pose.position()).norm();
    const double turn = std::abs(normalizeAngle(robot.pose.theta - lastRobot_.pose.theta));
    jumped = distance > params_.poseJumpDistance || turn > params_.poseJumpAngle;
  }
  if (jumped) {
    // 6.2.1: "jumps in self-localization suspend building of the grid map, until the robot is
    // located at one pose again" — the pose must then stay consistent for pose-settle-time.
    settling_ = true;
    settleStart_ = now;
    ++counters_.poseJumps;
  } else if (settling_ && now - settleStart_ >= params_.poseSettleTime) {
    settling_ = false;
  }
  lastRobot_ = robot;
  haveLast_ = true;
  return jumped;
}

FrameResult ObstacleMapModeling::update(const CameraFrame& frame, const RobotState& robot) {
  return process(&frame, robot);
}

FrameResult ObstacleMapModeling::update(const RobotState& robot) {
  return process(nullptr, robot);
}

FrameResult ObstacleMapModeling::process(const CameraFrame* frame, const RobotState& robot) {
  // Bad input changes nothing, not even the aging clock.
  if (const char* reason = validate(robot)) {
    return reject(reason);
  }
  if (frame != nullptr) {
    if (const char* reason = CameraSensorModel::validate(*frame)) {
      return reject(reason);
    }
  }
  const double now = frame != nullptr ? frame->time : robot.time;
  if (haveLast_ && now < lastTime_) {
    return reject("frame time runs backwards");
  }
  const double elapsed = haveLast_ ? now - lastTime_ : 0.0;
  lastTime_ = now;
  ++counters_.frames;
  if (frame != nullptr) {
    lastFieldOfView_ = frame->fieldOfView;
    haveFieldOfView_ = true;
  }

  FrameResult result;
  const bool jumped = trackPose(robot, now);
  // A new UpdateIndex every frame, updated or not, so that aging sees every cell as not updated
  // in a frame without percepts.
  result.updateIndex = obstacleMap_.beginFrame();

  if (!params_.generateObstaclesMap) {
    result.status = FrameStatus::Disabled;
    ++counters_.disabled;
    if (!params_.keepLastState) {
      obstacleMap_.reset();
    }
  } else {
    if (frame == nullptr) {
      result.suspendReason = SuspendReason::NoCameraFrame;
      ++counters_.suspendedNoCamera;
    } else if (robot.fallen) {
      result.suspendReason = SuspendReason::Fallen;
      ++counters_.suspendedFallen;
    } else if (jumped) {
      result.suspendReason = SuspendReason::PoseJump;
      ++counters_.suspendedPose;
    } else if (settling_) {
      result.suspendReason = SuspendReason::PoseSettling;
      ++counters_.suspendedPose;
    }
    if (result.suspendReason == SuspendReason::None) {
      if (params_.clearBeforeUpdate) {
        obstacleMap_.reset();
      }
      const float scaling = static_cast<float>(robot.localizationReliability);
      result.sensor = sensorModel_.update(obstacleMap_, *frame, robot.pose, scaling);
      counters_.sensor += result.sensor;
      ++counters_.updated;
      result.status = FrameStatus::Updated;
    } else {
      result.status = FrameStatus::Suspended;
    }
    // 6.2: "Afterwards all non updated cells are aged"; 6.2.1: "The map's aging process is still
    // executed in any failure case".
    if (params_.doAging && elapsed > 0.0) {
      obstacleMap_.ageNotUpdated(static_cast<float>(elapsed), static_cast<float>(params_.maxAge));
      result.aged = true;
    }
  }

  result.teammodelsRemoved = removeOldTeammodels(now);
  counters_.teammodelsRemoved += static_cast<std::uint64_t>(result.teammodelsRemoved);
  if (params_.generateOccupancyMap && composeEachFrame_) {
    composeOccupancyMap();
    result.occupancyGenerated = true;
  }
  return result;
}

void ObstacleMapModeling::composeOccupancyMap() {
  // 6.2: "all values are copied into the OccupancyGridMap. Afterwards ... the DynamicMapObjectList
  // is regularly aggregated into the target map using a Bayesian update. In contrast, the
  // StaticMapObjectList is added by overwriting all cell values".
  if (params_.addObstaclesMap) {
    occupancyMap_.copyValuesFrom(obstacleMap_);
  } else {
    occupancyMap_.reset();
  }
  if (params_.addDynamicModel) {
    dynamicObjects_.drawInto(occupancyMap_);
  }
  if (params_.addStaticModel) {
    staticObjects_.drawInto(occupancyMap_);
  }
}

int ObstacleMapModeling::removeOldTeammodels(double now) {
  stale_.clear();
  for (const auto& [guid, object] : dynamicObjects_.objects()) {
    if (fromTeammates(object.kind) && now - object.model.time > params_.maxTeammodelAge) {
      stale_.push_back(guid);
    }
  }
  for (const Guid guid : stale_) {
    dynamicObjects_.remove(guid);
  }
  return static_cast<int>(stale_.size());
}

bool ObstacleMapModeling::updateTeammate(std::uint32_t id, const Pose2& pose, double time,
                                         double reliability,
                                         const std::optional<Eigen::Matrix2d>& covariance) {
  MapObjectModel model;
  model.position = pose.position();
  model.orientation = pose.theta;
  model.size = Eigen::Vector2d::Constant(params_.teammateDiameter);
  model.confidence = std::isfinite(reliability) ? std::clamp(reliability, 0.0, 1.0) : reliability;
  model.covariance = covariance;
  model.time = time;
  if (!model.isFinite()) {
    ++counters_.rejectedModels;
    return false;
  }
  const Guid guid = makeGuid(MapObjectKind::Teammate, id);
  if (!dynamicObjects_.update(guid, model)) {
    dynamicObjects_.upsert(
        guid, MapObject{MapObjectKind::Teammate, "teammate-" + std::to_string(id), model,
                        gaussianDrawing(), gaussianEstimator()});
  }
  return true;
}

bool ObstacleMapModeling::updateBall(const BallModel& ball) {
  MapObjectModel model;
  model.position = ball.position;
  model.size = Eigen::Vector2d::Constant(kBallDiameter);
  model.confidence =
      std::isfinite(ball.validity) ? std::clamp(ball.validity, 0.0, 1.0) : ball.validity;
  model.covariance = ball.covariance;
  model.time = ball.time;
  if (!model.isFinite() || !ball.velocity.allFinite()) {
    ++counters_.rejectedModels;
    return false;
  }
  const Guid guid = makeGuid(MapObjectKind::Ball, 0);
  if (!dynamicObjects_.update(guid, model)) {
    dynamicObjects_.upsert(
        guid, MapObject{MapObjectKind::Ball, "ball", model,
                        params_.drawBall ? gaussianDrawing() : noDrawing(), gaussianEstimator()});
  }
  return true;
}

}  // namespace grid
