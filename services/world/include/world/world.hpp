// The simulated RoboCup KidSize world (issue 3), gridgaze's stand-in for MuRoSimF (3.2): steps
// robots, ball and heads at the camera's 30 Hz and gives every perceiving robot, per camera
// frame, what a robot's perception delivers to mapping and gaze control (5.2, 6.1.6: percepts,
// field of view, head state, pose with reliability, ball model), together with the truth.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grid/field_geometry.hpp"
#include "grid/percepts.hpp"
#include "world/ball.hpp"
#include "world/ball_model.hpp"
#include "world/ball_perceptor.hpp"
#include "world/camera_rig.hpp"
#include "world/detection_errors.hpp"
#include "world/failures.hpp"
#include "world/ground_truth.hpp"
#include "world/head.hpp"
#include "world/head_measurement.hpp"
#include "world/landmarks.hpp"
#include "world/localization.hpp"
#include "world/motion.hpp"
#include "world/objects.hpp"
#include "world/obstacle_perceptor.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"
#include "world/scenario.hpp"

namespace world {

// What the world knows about a robot's frame that its perception does not.
struct RobotTruth {
  grid::Pose2 pose;                                     // worldTrobot
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   // world frame: vx, vy (m/s), ω (rad/s)
  PanTilt head;                                         // joint angles at the image
  PanTilt headVelocity;                                 // rad/s
  PanTilt headError;                                    // read − true
  double imageJointOffset = 0.0;                        // s
  Eigen::Vector3d poseError = Eigen::Vector3d::Zero();  // estimate − truth (x, y, θ)
  bool walking = false;
  // The world's camera (issue 15): torso sway at the image, the robot's fixed mounting error
  // (roll, pitch, yaw) and the true camera pose robotTcamera the image was taken with.
  Sway sway;
  Eigen::Vector3d mounting = Eigen::Vector3d::Zero();
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  std::vector<ScanlineTruth> scanlines;  // one per percept
};

// One robot's outputs of the last step. `camera`, `state` and `ballModel` are the grid types
// the mapping pipeline and gaze control consume; on a real robot its perception fills them.
// For a robot that does not perceive (a scripted opponent) only `frame` and `truth` (pose,
// velocity, head) are kept up to date.
struct RobotFrame {
  std::uint64_t frame = 0;  // camera frame counter (the step number)
  // Percepts were produced. False while the robot lies on the ground (6.2.1: no camera
  // matrix, so no percepts and no field of view) and for robots that do not perceive.
  bool perceived = false;
  grid::CameraFrame camera;
  grid::RobotState state;
  grid::BallModel ballModel;
  std::optional<BallPercept> ballPercept;
  std::vector<LandmarkPercept> landmarks;  // indices into World::landmarks()
  RobotTruth truth;
};

struct RobotInfo {
  std::string name;
  int team = 1;
  int id = 1;
  bool perceive = true;
  int object = -1;  // its WorldObject id
  double radius = 0.0;
  double height = 0.0;
};

class World {
 public:
  // Places everything (random placements from the seed) and runs no step yet. The seed
  // defaults to the scenario's. Throws ScenarioError when a random placement finds no room.
  explicit World(const Scenario& scenario);
  World(const Scenario& scenario, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances by one camera frame (1 / frame-rate s): failures, motions, collisions, kicks,
  // ball (and the referee putting a ball that is out back in), heads; then the perception of
  // every perceiving robot at the new time.
  void step();

  double time() const { return time_; }
  std::uint64_t frameCount() const { return frame_; }
  double stepDuration() const { return 1.0 / scenario_.parameters.frameRate; }

  std::size_t robotCount() const;
  const RobotInfo& robot(std::size_t index) const;
  std::optional<std::size_t> findRobot(std::string_view name) const;
  std::optional<std::size_t> findRobot(int team, int id) const;

  // The head follows this from the next step on (replaces the scenario's initial angles).
  void setGazeCommand(std::size_t robot, const GazeCommand& command);
  const RobotFrame& frame(std::size_t robot) const;

  // Ground truth: every object (field objects, test objects, robots) with its footprint now.
  std::span<const WorldObject> objects() const { return objects_; }
  std::span<const WorldLandmark> landmarks() const { return landmarks_; }
  const BallState& ball() const { return ball_.state(); }
  TruthGrid truthGrid(double resolution, const TruthOptions& options = {}) const;

  // Interventions (tests, tools): kick the ball now; move a robot.
  void kickBall(const Eigen::Vector2d& velocity) { ball_.kick(velocity); }
  void placeRobot(std::size_t robot, const grid::Pose2& pose);

  const Scenario& scenario() const { return scenario_; }
  std::uint64_t seed() const { return seed_; }
  const grid::FieldGeometry& field() const { return field_; }
  const CameraRig& camera() const { return camera_; }

 private:
  struct SimRobot;

  // Places everything the scenario names: field objects, the test objects, robots and ball
  // (fixed ones first, then the random draws), and makes each robot's simulation state.
  void place();
  // The test objects and robots as WorldObjects after the field's, ids by position.
  void addScenarioObjects(std::span<const Footprint> objects,
                          std::span<const grid::Pose2> robotPoses);
  // Scenario robot `index` at `pose`, its motion aiming at the initial `ball`, as WorldObject
  // `object`; each random stream of its own.
  SimRobot makeRobot(std::size_t index, const grid::Pose2& pose, const Eigen::Vector2d& ball,
                     int object) const;
  void perceive(SimRobot& robot, double dt);
  void resolveCollisions();
  void refereeBall(double now);
  void updateRobotObject(const SimRobot& robot);

  Scenario scenario_;
  std::uint64_t seed_;
  grid::FieldGeometry field_;
  CameraRig camera_;
  HeadMeasurement headMeasurement_;
  ObstaclePerceptor obstaclePerceptor_;
  BallPerceptor ballPerceptor_;
  LandmarkPerceptor landmarkPerceptor_;
  double sceneReach_ = 0.0;
  std::vector<WorldObject> objects_;
  std::vector<WorldLandmark> landmarks_;
  Ball ball_;
  Random ballRng_;
  std::vector<SimRobot> robots_;
  OcclusionScene scene_;  // scratch, rebuilt per robot and frame
  double time_ = 0.0;
  std::uint64_t frame_ = 0;
  double ballOutSince_ = -1.0;  // s, when the ball left the field; −1 while it is in
};

}  // namespace world
