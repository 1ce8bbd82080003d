#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

namespace world {
namespace {

// A robot lying on the ground after a fall is a low obstacle.
constexpr double kFallenHeight = 0.2;  // m
// Walking: any translation or turn above these (the gait runs, the body sways).
constexpr double kWalkingSpeed = 0.02;  // m/s
constexpr double kWalkingTurn = 0.1;    // rad/s
constexpr int kPlacementAttempts = 200;

// Draws random places for place(): a candidate is taken when its footprint keeps
// placement-clearance to every footprint taken before it.
class Placer {
 public:
  Placer(Random rng, double clearance, const std::string& scenario)
      : rng_(rng), clearance_(clearance), scenario_(scenario) {}

  void take(const Footprint& footprint) { placed_.push_back(footprint); }

  // A free centre in `region` for the footprint `footprintAt(centre)`; throws ScenarioError
  // naming `what` when kPlacementAttempts draws found none. Does not take the footprint.
  template <class FootprintAt>
  Eigen::Vector2d draw(const Region& region, const std::string& what,
                       const FootprintAt& footprintAt) {
    return draw(region, what, footprintAt, [](const Eigen::Vector2d&) { return true; });
  }
  // The same, taking only centres that `accept` takes as well (a placement rule).
  template <class FootprintAt, class Accept>
  Eigen::Vector2d draw(const Region& region, const std::string& what,
                       const FootprintAt& footprintAt, const Accept& accept) {
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const Eigen::Vector2d c(rng_.uniform(region.min.x(), region.max.x()),
                              rng_.uniform(region.min.y(), region.max.y()));
      if (isFree(footprintAt(c)) && accept(c)) {
        return c;
      }
    }
    throw ScenarioError(scenario_, what + ".random-region",
                        "no free place found in " + std::to_string(kPlacementAttempts) +
                            " draws (region too small or too crowded, or the placement rule "
                            "holds nowhere in it)");
  }

 private:
  bool isFree(const Footprint& f) const {
    return std::all_of(placed_.begin(), placed_.end(),
                       [&](const Footprint& other) { return separation(f, other) >= clearance_; });
  }

  Random rng_;
  double clearance_;
  std::string scenario_;
  std::vector<Footprint> placed_;
};

// Where the scenario's test objects, robots and ball start.
struct Layout {
  std::vector<Footprint> objects;   // one per scenario object
  std::vector<grid::Pose2> robots;  // one per scenario robot
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
};

Footprint objectFootprint(const ObjectSpec& o, const Eigen::Vector2d& c, double heading) {
  return o.kind == ObjectKind::Box ? Footprint::rectangle(c, o.size, heading)
                                   : Footprint::circle(c, o.radius);
}

// A fixed position in the world frame: one given relative to a robot moves and turns with the
// robot's pose as placed so far (a randomly placed robot is drawn later, so it is still at the
// origin here).
Eigen::Vector2d resolve(const Scenario& s, const Layout& layout, const Placement& placement,
                        const Eigen::Vector2d& position, double& heading) {
  if (placement.relativeTo.empty()) {
    return position;
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].name == placement.relativeTo) {
      heading += layout.robots[i].theta;
      return Eigen::Vector2d(layout.robots[i].transform() * position);
    }
  }
  return position;
}

// Fixed robots first (objects may be placed relative to them), then fixed objects and the
// ball when it is fixed. Returns which objects it placed.
std::vector<bool> placeFixed(const Scenario& s, Placer& placer, Layout& layout) {
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    if (r.placement.position) {
      layout.robots[i] = {r.placement.position->x(), r.placement.position->y(),
                          r.placement.heading};
      placer.take(Footprint::circle(r.placement.position.value(), r.radius));
    }
  }
  std::vector<bool> placed(s.objects.size(), false);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    if (o.placement.position) {
      double heading = o.placement.heading;
      const Eigen::Vector2d c = resolve(s, layout, o.placement, *o.placement.position, heading);
      layout.objects[i] = objectFootprint(o, c, heading);
      placer.take(layout.objects[i]);
      placed[i] = true;
    }
  }
  if (s.ball.placement.position) {
    double unused = 0.0;
    layout.ball = resolve(s, layout, s.ball.placement, *s.ball.placement.position, unused);
  }
  if (!s.ball.placement.randomRegion) {
    placer.take(Footprint::circle(layout.ball, s.parameters.ball.radius));
  }
  return placed;
}

// --- The ball's placement rule (BallPlacementRule, scenario.hpp) ---------------------------

// Steps along the line of sight at which its clearance to a footprint is taken.
constexpr double kSightStep = 0.01;  // m

// Whether `ball` satisfies the scenario's rule, everything else placed (`field`: the field's
// objects; the scenario's objects and robots are in `layout`).
bool ballPlacementHolds(const Scenario& s, const Layout& layout, std::span<const WorldObject> field,
                        const Eigen::Vector2d& ball) {
  const BallPlacementRule& rule = s.ball.rule;
  if (rule.kind == BallPlacementRule::Kind::Anywhere) {
    return true;
  }
  std::size_t seer = 0;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (s.robots[i].name == rule.seenFrom) {
      seer = i;
    }
  }
  const grid::Pose2& eye = layout.robots[seer];
  const Eigen::Vector2d sight = ball - eye.position();
  const double bearing =
      std::remainder(std::atan2(sight.y(), sight.x()) - eye.theta, 2.0 * std::numbers::pi);
  if (std::abs(bearing) > rule.maxBearing) {
    return false;
  }
  const double clearance = s.parameters.ball.radius + rule.sightMargin;
  const int steps = std::max(1, static_cast<int>(std::ceil(sight.norm() / kSightStep)));
  const auto clears = [&](const Footprint& f) {
    for (int k = 0; k <= steps; ++k) {
      if (f.contact(eye.position() + sight * (static_cast<double>(k) / steps)).distance <
          clearance) {
        return false;
      }
    }
    return true;
  };
  for (const WorldObject& o : field) {
    if (o.obstacle && !clears(o.footprint)) {
      return false;
    }
  }
  for (const Footprint& f : layout.objects) {
    if (!clears(f)) {
      return false;
    }
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (i != seer && !clears(Footprint::circle(layout.robots[i].position(), s.robots[i].radius))) {
      return false;
    }
  }
  return true;
}

// Then the random ones, in file order: objects, robots, ball (the order of the draws, so that
// a seed gives the same world).
void placeRandom(const Scenario& s, const std::vector<bool>& placedObjects,
                 std::span<const WorldObject> field, Placer& placer, Layout& layout) {
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    if (!placedObjects[i]) {
      const double heading = o.placement.heading;
      const Eigen::Vector2d c =
          placer.draw(*o.placement.randomRegion, "objects[" + std::to_string(i) + "]",
                      [&](const Eigen::Vector2d& at) { return objectFootprint(o, at, heading); });
      layout.objects[i] = objectFootprint(o, c, heading);
      placer.take(layout.objects[i]);
    }
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    if (!r.placement.position) {
      const Eigen::Vector2d c =
          placer.draw(*r.placement.randomRegion, "robots[" + std::to_string(i) + "]",
                      [&](const Eigen::Vector2d& at) { return Footprint::circle(at, r.radius); });
      layout.robots[i] = {c.x(), c.y(), r.placement.heading};
      placer.take(Footprint::circle(c, r.radius));
    }
  }
  if (s.ball.placement.randomRegion) {
    layout.ball = placer.draw(
        *s.ball.placement.randomRegion, "ball",
        [&](const Eigen::Vector2d& at) { return Footprint::circle(at, s.parameters.ball.radius); },
        [&](const Eigen::Vector2d& at) { return ballPlacementHolds(s, layout, field, at); });
  }
}

Layout layOut(const Scenario& s, std::span<const WorldObject> field, Placer& placer) {
  Layout layout;
  layout.objects.resize(s.objects.size());
  layout.robots.resize(s.robots.size());
  const std::vector<bool> placed = placeFixed(s, placer, layout);
  placeRandom(s, placed, field, placer, layout);
  return layout;
}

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
  Random cameraRng;
  CameraState camera;
  bool fallen = false;
  RobotFrame frame;
};

World::World(const Scenario& scenario) : World(scenario, scenario.seed) {}

World::World(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario),
      seed_(seed),
      field_(scenario.parameters.field),
      camera_(scenario.parameters.camera),
      headMeasurement_(scenario.parameters.headNoise, scenario.parameters.camera),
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
  objects_ = fieldObjects(field_, p.fieldObjects);
  Placer placer(Random::forStream(seed_, Stream::Placement), p.placementClearance, scenario_.name);
  for (const WorldObject& o : objects_) {
    placer.take(o.footprint);
  }
  const Layout layout = layOut(scenario_, objects_, placer);
  ball_.place({layout.ball, scenario_.ball.velocity});
  addScenarioObjects(layout.objects, layout.robots);
  const int firstRobotObject = static_cast<int>(objects_.size() - scenario_.robots.size());
  robots_.clear();
  robots_.reserve(scenario_.robots.size());
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    robots_.push_back(
        makeRobot(i, layout.robots[i], layout.ball, firstRobotObject + static_cast<int>(i)));
  }
}

void World::addScenarioObjects(std::span<const Footprint> objects,
                               std::span<const grid::Pose2> robotPoses) {
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    const ObjectSpec& o = scenario_.objects[i];
    WorldObject w;
    w.footprint = objects[i];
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
}

World::SimRobot World::makeRobot(std::size_t i, const grid::Pose2& pose,
                                 const Eigen::Vector2d& ball, int object) const {
  const WorldParameters& p = scenario_.parameters;
  const RobotSpec& r = scenario_.robots[i];
  const std::uint64_t index = i + 1;
  Random localizationRng = Random::forStream(seed_, Stream::Localization, index);
  SelfLocalization localization(p.localization, r.failures, localizationRng);
  SimRobot sim{
      .info = {r.name, r.team, r.id, r.perceive, object, r.radius, r.height},
      .spec = r,
      .pose = pose,
      .velocity = Eigen::Vector3d::Zero(),
      .motion = makeMotion(r.motion, field_, ball),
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
      .cameraRng = Random::forStream(seed_, Stream::Camera, index),
      .camera = {},
      .fallen = false,
      .frame = {},
  };
  sim.camera = CameraState::draw(p.camera, sim.cameraRng);
  sim.frame.truth.mounting = sim.camera.mounting;
  sim.frame.state.pose = sim.pose;
  for (Eigen::Vector2d& corner : sim.frame.camera.fieldOfView.corners) {
    corner.setZero();
  }
  sim.frame.truth.pose = sim.pose;
  return sim;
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
      robots_[k.robot].camera.kickStart = before;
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
    if (f.truth.walking) {
      r.camera.gaitPhase = std::fmod(r.camera.gaitPhase + p.camera.gaitFrequency * dt, 1.0);
    }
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
  const PanTilt measured{reading.state.pan, reading.state.tilt};
  // The image is exposed at the true joint angles and the torso's sway of now; the perception
  // projects with its nominal chain from the joints as read (4.2, issue 15).
  const double turnFraction = std::abs(r.velocity.z()) / std::max(p.walk.maxTurnSpeed, 1e-9);
  truth.sway = gaitSway(p.camera, r.camera, truth.walking, turnFraction, time_);
  truth.camera = camera_.pose({truth.head, truth.sway, r.camera.mounting});
  const Eigen::Isometry3d nominal = camera_.nominalPose(measured);
  const Eigen::Vector2d sceneOrigin = truth.camera.translation().head<2>();

  f.camera.time = time_;
  f.camera.head = reading.state;
  f.landmarks.clear();
  f.ballPercept.reset();
  if (!r.fallen) {
    const Eigen::Isometry2d robotTworld = r.pose.transform().inverse();
    // Shadows are cast from the true optical centre: the scene lives in the frame below it.
    scene_.build(objects_, Eigen::Translation2d(-sceneOrigin) * robotTworld, r.info.object,
                 truth.camera.translation().z(), sceneReach_);
    const Eigen::Vector2d ball = robotTworld * ball_.state().position;
    CameraView view;
    view.trueCamera = truth.camera;
    view.nominalCamera = nominal;
    view.panSpeed = truth.headVelocity.pan;
    view.time = time_;
    view.sceneOrigin = sceneOrigin;
    view.ball = ball;
    view.ballRadius = p.ball.radius;
    view.robotTworld = robotTworld;
    obstaclePerceptor_.perceive(view, scene_, r.perceptionRng, r.cameraRng, &r.camera,
                                f.camera.scanlines, &truth.scanlines);
    f.camera.fieldOfView = camera_.fieldOfView(nominal);
    f.ballPercept = ballPerceptor_.perceive(time_, truth.camera, nominal, reading.state, ball,
                                            p.ball.radius, scene_, sceneOrigin, r.perceptionRng);
    landmarkPerceptor_.perceive(landmarks_, robotTworld, truth.camera, nominal, scene_, sceneOrigin,
                                f.landmarks);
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
