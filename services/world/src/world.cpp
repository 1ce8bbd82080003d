#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace world {
namespace {

// A robot lying on the ground after a fall is a low obstacle.
constexpr double kFallenHeight = 0.2;  // m
// Walking: any translation or turn above these (the gait runs, the body sways).
constexpr double kWalkingSpeed = 0.02;  // m/s
constexpr double kWalkingTurn = 0.1;    // rad/s
constexpr int kPlacementAttempts = 200;

}  // namespace

struct World::SimRobot {
  RobotInfo info;
  RobotSpec spec;
  grid::Pose2 pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world frame
  std::unique_ptr<Motion> motion;
  HeadJoints head;
  SelfLocalization localization;
  FailureSchedule failures;
  FailureEvents events;
  BallModelFilter ballModel;
  Random motionRng;
  Random headRng;
  Random perceptionRng;
  Random localizationRng;
  Random failureRng;
  bool fallen = false;
  RobotFrame frame;
};

World::World(const Scenario& scenario) : World(scenario, scenario.seed) {}

World::World(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario),
      seed_(seed),
      field_(scenario.parameters.field),
      camera_(scenario.parameters.camera),
      headMeasurement_(scenario.parameters.headNoise),
      obstaclePerceptor_(camera_, scenario.parameters.obstaclePerceptor),
      ballPerceptor_(camera_, scenario.parameters.ballPerceptor),
      landmarkPerceptor_(camera_, scenario.parameters.landmarks),
      ball_(scenario.parameters.ball, {}, 0.5 * field_.carpetSize()),
      ballRng_(Random::forStream(seed, Stream::Ball)) {
  validateScenario(scenario_, scenario_.name);
  const WorldParameters& p = scenario_.parameters;
  sceneReach_ = std::max({p.camera.maxDistance, p.landmarks.maxDistance,
                          p.landmarks.lineCrossingMaxDistance, p.ballPerceptor.maxDistance});
  place();
  landmarks_ = worldLandmarks(field_, objects_);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::place() {
  const WorldParameters& p = scenario_.parameters;
  Random rng = Random::forStream(seed_, Stream::Placement);
  objects_ = fieldObjects(field_, p.fieldObjects);
  std::vector<Footprint> placed;
  for (const WorldObject& o : objects_) {
    placed.push_back(o.footprint);
  }
  const auto draw = [&](const Region& region, const std::string& what,
                        const auto& footprintAt) -> Eigen::Vector2d {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const Eigen::Vector2d c(rng.uniform(region.min.x(), region.max.x()),
                              rng.uniform(region.min.y(), region.max.y()));
      const Footprint f = footprintAt(c);
      const bool free = std::all_of(placed.begin(), placed.end(), [&](const Footprint& other) {
        return separation(f, other) >= p.placementClearance;
      });
      if (free) {
        return c;
      }
    }
    throw ScenarioError(scenario_.name, what + ".random-region",
                        "no free place found in " + std::to_string(kPlacementAttempts) +
                            " draws (region too small or too crowded)");
  };

  // Fixed robots first: objects may be placed relative to them.
  std::vector<grid::Pose2> robotPoses(scenario_.robots.size());
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    const RobotSpec& r = scenario_.robots[i];
    if (r.placement.position) {
      robotPoses[i] = {r.placement.position->x(), r.placement.position->y(), r.placement.heading};
      placed.push_back(Footprint::circle(r.placement.position.value(), r.radius));
    }
  }
  const auto resolve = [&](const Placement& placement, Eigen::Vector2d position, double& heading) {
    if (placement.relativeTo.empty()) {
      return position;
    }
    for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
      if (scenario_.robots[i].name == placement.relativeTo) {
        heading += robotPoses[i].theta;
        return Eigen::Vector2d(robotPoses[i].transform() * position);
      }
    }
    return position;
  };
  const auto objectFootprint = [](const ObjectSpec& o, const Eigen::Vector2d& c, double heading) {
    return o.kind == ObjectKind::Box ? Footprint::rectangle(c, o.size, heading)
                                     : Footprint::circle(c, o.radius);
  };
  std::vector<WorldObject> testObjects(scenario_.objects.size());
  std::vector<bool> done(scenario_.objects.size(), false);
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    const ObjectSpec& o = scenario_.objects[i];
    if (o.placement.position) {
      double heading = o.placement.heading;
      const Eigen::Vector2d c = resolve(o.placement, *o.placement.position, heading);
      testObjects[i].footprint = objectFootprint(o, c, heading);
      placed.push_back(testObjects[i].footprint);
      done[i] = true;
    }
  }
  Eigen::Vector2d ballPosition = Eigen::Vector2d::Zero();
  if (scenario_.ball.placement.position) {
    double unused = 0.0;
    ballPosition = resolve(scenario_.ball.placement, *scenario_.ball.placement.position, unused);
  }
  if (!scenario_.ball.placement.randomRegion) {
    placed.push_back(Footprint::circle(ballPosition, p.ball.radius));
  }
  // Then the random ones, in file order: objects, robots, ball.
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    const ObjectSpec& o = scenario_.objects[i];
    if (!done[i]) {
      const double heading = o.placement.heading;
      const Eigen::Vector2d c =
          draw(*o.placement.randomRegion, "objects[" + std::to_string(i) + "]",
               [&](const Eigen::Vector2d& at) { return objectFootprint(o, at, heading); });
      testObjects[i].footprint = objectFootprint(o, c, heading);
      placed.push_back(testObjects[i].footprint);
    }
  }
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    const RobotSpec& r = scenario_.robots[i];
    if (!r.placement.position) {
      const Eigen::Vector2d c =
          draw(*r.placement.randomRegion, "robots[" + std::to_string(i) + "]",
               [&](const Eigen::Vector2d& at) { return Footprint::circle(at, r.radius); });
      robotPoses[i] = {c.x(), c.y(), r.placement.heading};
      placed.push_back(Footprint::circle(c, r.radius));
    }
  }
  if (scenario_.ball.placement.randomRegion) {
    ballPosition =
        draw(*scenario_.ball.placement.randomRegion, "ball",
             [&](const Eigen::Vector2d& at) { return Footprint::circle(at, p.ball.radius); });
  }
  ball_.place({ballPosition, scenario_.ball.velocity});

  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    const ObjectSpec& o = scenario_.objects[i];
    WorldObject& w = testObjects[i];
    w.name = o.name;
    w.kind = o.kind;
    w.height = o.height;
    w.topScale = o.kind == ObjectKind::Pylon ? o.topScale : 1.0;
    objects_.push_back(w);
  }
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    const RobotSpec& r = scenario_.robots[i];
    WorldObject w;
    w.name = r.name;
    w.kind = ObjectKind::Robot;
    w.team = r.team;
    w.footprint = Footprint::circle(robotPoses[i].position(), r.radius);
    w.height = r.height;
    objects_.push_back(w);
  }
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    objects_[i].id = static_cast<int>(i);
  }

  const int firstRobotObject = static_cast<int>(objects_.size() - scenario_.robots.size());
  robots_.clear();
  robots_.reserve(scenario_.robots.size());
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    const RobotSpec& r = scenario_.robots[i];
    const std::uint64_t index = i + 1;
    Random localizationRng = Random::forStream(seed_, Stream::Localization, index);
    SelfLocalization localization(p.localization, r.failures, localizationRng);
    SimRobot sim{
        .info = {r.name, r.team, r.id, r.perceive, firstRobotObject + static_cast<int>(i), r.radius,
                 r.height},
        .spec = r,
        .pose = robotPoses[i],
        .velocity = Eigen::Vector3d::Zero(),
        .motion = makeMotion(r.motion, field_, ballPosition),
        .head = HeadJoints(camera_, p.head, r.head),
        .localization = localization,
        .failures = FailureSchedule(r.failures),
        .events = {},
        .ballModel = BallModelFilter(p.ballModel),
        .motionRng = Random::forStream(seed_, Stream::Motion, index),
        .headRng = Random::forStream(seed_, Stream::Head, index),
        .perceptionRng = Random::forStream(seed_, Stream::Perception, index),
        .localizationRng = localizationRng,
        .failureRng = Random::forStream(seed_, Stream::Failures, index),
        .fallen = false,
        .frame = {},
    };
    sim.frame.state.pose = sim.pose;
    for (Eigen::Vector2d& corner : sim.frame.camera.fieldOfView.corners) {
      corner.setZero();
    }
    sim.frame.truth.pose = sim.pose;
    robots_.push_back(std::move(sim));
  }
}

std::size_t World::robotCount() const {
  return robots_.size();
}

const RobotInfo& World::robot(std::size_t index) const {
  return robots_.at(index).info;
}

std::optional<std::size_t> World::findRobot(std::string_view name) const {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].info.name == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::optional<std::size_t> World::findRobot(int team, int id) const {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].info.team == team && robots_[i].info.id == id) {
      return i;
    }
  }
  return std::nullopt;
}

void World::setGazeCommand(std::size_t robot, const GazeCommand& command) {
  robots_.at(robot).head.command(command);
}

const RobotFrame& World::frame(std::size_t robot) const {
  return robots_.at(robot).frame;
}

TruthGrid World::truthGrid(double resolution, const TruthOptions& options) const {
  return rasterizeTruth(objects_, field_.carpetGrid(resolution), options);
}

void World::placeRobot(std::size_t robot, const grid::Pose2& pose) {
  SimRobot& r = robots_.at(robot);
  r.pose = pose;
  updateRobotObject(r);
}

void World::updateRobotObject(const SimRobot& robot) {
  WorldObject& o = objects_[static_cast<std::size_t>(robot.info.object)];
  o.footprint.centre = robot.pose.position();
  o.velocity = robot.velocity.head<2>();
  o.height = robot.fallen ? kFallenHeight : robot.info.height;
}

void World::resolveCollisions() {
  // A robot that walks into something stops at its surface (it is pushed out along the
  // contact normal); two robots share the push. Index order keeps it deterministic.
  const Eigen::Vector2d half = 0.5 * field_.carpetSize();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    SimRobot& r = robots_[i];
    for (const WorldObject& o : objects_) {
      if (o.id == r.info.object || !o.obstacle) {
        continue;
      }
      const Contact c = o.footprint.contact(r.pose.position());
      const double penetration = r.info.radius - c.distance;
      if (penetration <= 0.0) {
        continue;
      }
      if (o.kind == ObjectKind::Robot) {
        // Robots are found by id: object ids of robots follow the scenario's order.
        SimRobot& other = robots_[static_cast<std::size_t>(o.id - robots_.front().info.object)];
        r.pose.x += 0.5 * penetration * c.normal.x();
        r.pose.y += 0.5 * penetration * c.normal.y();
        other.pose.x -= 0.5 * penetration * c.normal.x();
        other.pose.y -= 0.5 * penetration * c.normal.y();
        updateRobotObject(other);
      } else {
        r.pose.x += penetration * c.normal.x();
        r.pose.y += penetration * c.normal.y();
      }
      updateRobotObject(r);
    }
    r.pose.x = std::clamp(r.pose.x, -half.x() + r.info.radius, half.x() - r.info.radius);
    r.pose.y = std::clamp(r.pose.y, -half.y() + r.info.radius, half.y() - r.info.radius);
    updateRobotObject(r);
  }
}

void World::refereeBall(double now) {
  const WorldParameters& p = scenario_.parameters;
  const Eigen::Vector2d half(0.5 * p.field.fieldLength, 0.5 * p.field.fieldWidth);
  const Eigen::Vector2d position = ball_.state().position;
  const bool out = (position.cwiseAbs() - half).maxCoeff() > p.ball.radius;
  if (!out || p.ballOutTime <= 0.0) {
    ballOutSince_ = -1.0;
    return;
  }
  if (ballOutSince_ < 0.0) {
    ballOutSince_ = now;
  }
  if (now - ballOutSince_ >= p.ballOutTime - 1e-9) {
    const Eigen::Vector2d inside = half - Eigen::Vector2d::Constant(0.3);
    ball_.place({position.cwiseMax(-inside).cwiseMin(inside), Eigen::Vector2d::Zero()});
    ballOutSince_ = -1.0;
  }
}

void World::step() {
  const WorldParameters& p = scenario_.parameters;
  const double dt = stepDuration();
  const double before = time_;
  // Time from the frame count, not summed up, so that t = 1 s is exactly the 30th frame.
  const double after = static_cast<double>(frame_ + 1) / p.frameRate;

  for (SimRobot& r : robots_) {
    r.events = r.failures.step(before, after, r.failureRng);
    r.fallen = r.events.fallen;
  }

  // Every motion decides on the same state, then all move.
  struct Kick {
    std::size_t robot;
    Eigen::Vector2d velocity;
  };
  std::vector<Kick> kicks;
  std::vector<Eigen::Vector3d> commands(robots_.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    SimRobot& r = robots_[i];
    if (r.fallen) {
      continue;
    }
    MotionContext context;
    context.time = before;
    context.dt = dt;
    context.pose = r.pose;
    context.self = r.info.object;
    context.radius = r.info.radius;
    context.ball = ball_.state().position;
    context.ballVelocity = ball_.state().velocity;
    context.ballRadius = p.ball.radius;
    context.kickReach = p.kickReach;
    context.objects = objects_;
    context.field = &field_;
    context.limits = p.walk;
    context.rng = &r.motionRng;
    const MotionCommand command = r.motion->update(context);
    commands[i] = clampToLimits(command.velocity, p.walk);
    if (command.kick) {
      kicks.push_back({i, command.kickVelocity});
    }
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    SimRobot& r = robots_[i];
    const Eigen::Vector3d& v = commands[i];
    // Midpoint heading: a turning robot walks an arc.
    const double midHeading = r.pose.theta + 0.5 * v.z() * dt;
    const Eigen::Vector2d worldVelocity = Eigen::Rotation2Dd(midHeading) * v.head<2>();
    r.pose.x += worldVelocity.x() * dt;
    r.pose.y += worldVelocity.y() * dt;
    r.pose.theta = grid::normalizeAngle(r.pose.theta + v.z() * dt);
    r.velocity << worldVelocity, v.z();
    updateRobotObject(r);
  }
  resolveCollisions();

  for (const ScheduledKick& k : scenario_.ball.kicks) {
    if (k.time > before && k.time <= after) {
      ball_.kick(k.velocity);
    }
  }
  for (const Kick& k : kicks) {
    const SimRobot& r = robots_[k.robot];
    const double reach = r.info.radius + p.ball.radius + p.kickReach;
    if ((ball_.state().position - r.pose.position()).norm() <= reach) {
      ball_.kick(k.velocity);
    }
  }
  ball_.step(dt, objects_);
  refereeBall(after);

  time_ = after;
  ++frame_;
  for (SimRobot& r : robots_) {
    // The head control converts world targets with the last pose estimate it has.
    r.head.step(dt, r.frame.state.pose);
    RobotFrame& f = r.frame;
    f.frame = frame_;
    f.truth.pose = r.pose;
    f.truth.velocity = r.velocity;
    f.truth.walking =
        r.velocity.head<2>().norm() > kWalkingSpeed || std::abs(r.velocity.z()) > kWalkingTurn;
    f.truth.head = r.head.angles();
    f.truth.headVelocity = r.head.velocity();
    if (r.info.perceive) {
      perceive(r, dt);
    }
  }
}

void World::perceive(SimRobot& r, double dt) {
  const WorldParameters& p = scenario_.parameters;
  RobotFrame& f = r.frame;
  RobotTruth& truth = f.truth;

  const HeadReading reading = headMeasurement_.read(truth.head, truth.headVelocity, truth.walking,
                                                    p.obstaclePerceptor.basePointStdDev, r.headRng);
  truth.headError = reading.error;
  truth.imageJointOffset = reading.imageJointOffset;
  const grid::PanTilt measured{reading.state.pan, reading.state.tilt};

  f.camera.time = time_;
  f.camera.head = reading.state;
  f.landmarks.clear();
  f.ballPercept.reset();
  if (!r.fallen) {
    const Eigen::Isometry2d robotTworld = r.pose.transform().inverse();
    scene_.build(objects_, robotTworld, r.info.object, p.camera.height, sceneReach_);
    obstaclePerceptor_.perceive(truth.head, measured, scene_, r.perceptionRng, f.camera.scanlines,
                                &truth.scanlines);
    f.camera.fieldOfView = camera_.fieldOfView(measured);
    f.ballPercept = ballPerceptor_.perceive(time_, truth.head, reading.state,
                                            robotTworld * ball_.state().position, p.ball.radius,
                                            scene_, r.perceptionRng);
    landmarkPerceptor_.perceive(landmarks_, robotTworld, truth.head, measured, scene_, f.landmarks);
    f.perceived = true;
  } else {
    f.camera.scanlines.clear();
    truth.scanlines.clear();
    // No camera matrix, no field of view. (FieldOfView{} would leave the Eigen corners
    // uninitialised: Eigen does not zero on value-initialisation.)
    for (Eigen::Vector2d& corner : f.camera.fieldOfView.corners) {
      corner.setZero();
    }
    f.camera.fieldOfView.upperClipped = false;
    f.perceived = false;
  }
  f.state = r.localization.update(time_, dt, r.pose, static_cast<int>(f.landmarks.size()),
                                  truth.walking, r.events, r.localizationRng);
  truth.poseError = r.localization.error();
  f.ballModel = r.ballModel.update(time_, f.ballPercept, f.state);
}

}  // namespace world
