// Scenario files of the simulated world (issue 3; the set-ups of figures 6.6, 7.2-7.4 and table
// 7.4 are scenario files under config/scenarios/): field, objects, robots with their motions,
// ball, failures and every noise parameter, loaded from YAML with errors that name the key.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "grid/field_geometry.hpp"
#include "world/ball.hpp"
#include "world/ball_model.hpp"
#include "world/ball_perceptor.hpp"
#include "world/camera_rig.hpp"
#include "world/failures.hpp"
#include "world/head.hpp"
#include "world/head_measurement.hpp"
#include "world/landmarks.hpp"
#include "world/localization.hpp"
#include "world/motion.hpp"
#include "world/objects.hpp"
#include "world/obstacle_perceptor.hpp"

namespace world {

// ## Scenario format
// Units as everywhere in gridgaze's YAML (DESIGN.md): lengths mm, times ms, angles rad, speeds
// mm/s or rad/s; converted to SI once, at load. Every key is optional unless marked; an
// unknown key is an error (so a typo never silently falls back to a default).
//
//   name: figure-7.2              # default: the file name without extension
//   seed: 1                       # default seed of all random streams (the World may override)
//   duration: 60000               # ms a tool runs the scenario for
//   frame-rate: 30                # Hz of the camera and the simulation step
//   placement-clearance: 300      # mm kept between randomly placed things and everything else
//   field:   {length, width, goal-depth, goal-width, goal-area-length, goal-area-width,
//             penalty-mark-distance, centre-circle-diameter, border-strip-width,
//             pole-distance-to-field, pole-radius, goal-post-radius, line-width,
//             goal-height, pole-height}                                     # mm, table 2.1
//   camera:  {height, max-distance: mm; horizontal-opening-angle, vertical-opening-angle,
//             min-pan, max-pan, min-tilt, max-tilt: rad; and the world camera of issue 15,
//             defaults in world::CameraParameters (camera_rig.hpp):
//             model: realistic | idealised (idealised first resets every error below to off);
//             camera-forward, camera-up, hip-height: mm; mounting-std-dev: rad;
//             gait-frequency: Hz; sway-roll-amplitude, sway-pitch-amplitude, kick-sway-pitch:
//             rad; turn-sway-gain; kick-duration, nominal-image-joint-offset: ms;
//             blur-speed-threshold: rad/s; blur-miss-per-speed: per rad/s;
//             blur-std-dev-per-speed: rad per rad/s; miss-rate-near, miss-rate-far,
//             miss-rate-hidden, false-positive-rate, phantom-rate, phantom-detection,
//             ball-obstacle-rate, goal-post-obstacle-rate: fractions; phantom-lifetime: ms;
//             phantom-radius: mm}
//   camera: idealised             # short for camera: {model: idealised}
//   head:    {max-pan-speed, max-tilt-speed: rad/s; position-gain: 1/s}
//   head-noise: {image-joint-offset-min, image-joint-offset-max: ms; pan-std-dev,
//             tilt-std-dev, walking-pan-std-dev, walking-tilt-std-dev: rad}
//   obstacle-perceptor: {scanlines: count; base-point-std-dev: rad; outlier-rate,
//             outlier-min-height, outlier-max-height: fractions}
//   ball-perceptor: {max-distance: mm; detection-probability; pixel-std-dev: rad}
//   ball-model: {validity-decay-time: ms; acceleration-std-dev: mm/s²;
//             rolling-deceleration: mm/s²; reset-distance: χ²}
//   landmarks: {max-distance, line-crossing-max-distance: mm}
//   localization: {initial-reliability; rise-rate, decay-rate, walking-decay-rate: 1/s;
//             min-position-std-dev, max-position-std-dev: mm; min-heading-std-dev,
//             max-heading-std-dev: rad; error-correlation-time: ms; jump-reliability-loss;
//             fall-reliability-factor}
//   walk:    {max-forward-speed, max-backward-speed, max-sideways-speed: mm/s;
//             max-turn-speed: rad/s; kick-reach: mm}
//   ball:
//     position: [x, y]            # mm, world frame (default [0, 0]) ...
//     random-region: [x0, y0, x1, y1]   # ... or drawn uniformly here from the seed
//     velocity: [vx, vy]          # mm/s
//     radius: 40                  # mm; also rolling-deceleration (mm/s²), restitution,
//                                 # border-restitution
//     out-time: 2000              # ms off the field before the referee puts it back (0: never)
//     kicks: [{time: 5000, velocity: [1500, 0]}]   # ms, mm/s
//     placement: anywhere         # with random-region: where in it the ball may be drawn
//                                 # (BallPlacementRule): anywhere | in-front-unshadowed
//     seen-from: robot-1          # in-front-unshadowed: the robot (default: the first)
//     sight-margin: 100           # in-front-unshadowed, mm
//   objects:                      # test objects; goals and centre-line poles are always there
//     - type: pole | pylon | box  # required
//       name: pole-1              # default: type and number
//       position: [x, y]          # mm, required unless random-region
//       random-region: [x0, y0, x1, y1]
//       relative-to: robot-1      # position (and heading) in that robot's initial frame
//       radius: 50                # mm (pole 50, pylon 100)
//       size: [400, 300]          # mm (box)
//       heading: 0                # rad (box)
//       height: 600               # mm (pole 600, pylon 300, box 300)
//       top-scale: 0.2            # pylon: top radius / base radius
//   robots:
//     - name: robot-1             # required, unique
//       team: 1                   # team number (>= 1)
//       id: 1                     # robot number within the team (>= 1), unique per team
//       pose: [x, y, theta]       # mm, mm, rad; required unless random-region
//       random-region: [x0, y0, x1, y1]   # with heading: rad
//       radius: 200               # mm
//       height: 550               # mm
//       perceive: true            # produce camera frames, pose and ball model
//       head: {pan: 0, tilt: 0.45}  # rad, initial angles (also the standing command)
//       motion:
//         type: standing | rectangle-around-ball | curve-approach | goalie | random-walk
//         speed: 0                # mm/s, 0: the walk limit
//         size: [2000, 1600]      # rectangle-around-ball, mm
//         centre: [x, y]          # rectangle-around-ball, mm (default: the ball's start)
//         clockwise: false        # rectangle-around-ball
//         kick-target: [x, y]     # curve-approach, mm (goalies kick away from their goal)
//         kick-speed: 2500        # mm/s
//         behind-distance: 300    # mm, robot centre to ball centre when lining up
//         pause-after-kick: 2000  # ms
//         repeat: true            # curve-approach: go for the ball again after a kick
//         goal: own | opponent    # goal the robot's team defends (own: x < 0)
//         clear-margin: 400       # goalie, mm around the goal area
//         region: [x0, y0, x1, y1]  # random-walk, mm
//         clearance: 250          # random-walk, mm
//       failures:
//         jump-times: [10000]     # ms; jump-mean-interval: ms (0: no random jumps)
//         jump-distance: 1000     # mm; jump-angle: rad; jump-duration: ms
//         fall-times: [20000]     # ms; fall-mean-interval: ms; fall-duration: ms

struct WorldParameters {
  grid::FieldDimensions field;
  FieldObjectParameters fieldObjects;
  CameraParameters camera;
  HeadParameters head;
  HeadNoiseParameters headNoise;
  ObstaclePerceptorParameters obstaclePerceptor;
  BallPerceptorParameters ballPerceptor;
  BallModelParameters ballModel;
  LandmarkPerceptorParameters landmarks;
  LocalizationParameters localization;
  BallParameters ball;
  WalkLimits walk;
  double kickReach = 0.1;  // m beyond touching within which a kick reaches the ball
  // The referee: a ball that has been off the field (beyond the lines by its radius) for this
  // long is put back 0.3 m inside the field, nearest to where it lies; 0 leaves it there.
  double ballOutTime = 2.0;         // s
  double frameRate = 30.0;          // Hz
  double placementClearance = 0.3;  // m
};

// A position given directly, relative to a robot's initial pose, or drawn in a region.
struct Placement {
  std::optional<Eigen::Vector2d> position;  // world frame, or the robot's if relativeTo
  std::optional<Region> randomRegion;       // world frame
  std::string relativeTo;                   // robot name or empty
  double heading = 0.0;                     // rad
};

struct ObjectSpec {
  ObjectKind kind = ObjectKind::Pole;
  std::string name;
  Placement placement;
  double radius = 0.05;                              // m (pole, pylon)
  Eigen::Vector2d size = Eigen::Vector2d(0.4, 0.3);  // m (box)
  double height = 0.6;                               // m
  double topScale = 1.0;
};

struct RobotSpec {
  std::string name;
  int team = 1;
  int id = 1;
  Placement placement;
  double radius = 0.2;   // m
  double height = 0.55;  // m
  bool perceive = true;
  PanTilt head{0.0, 0.45};
  MotionSpec motion;
  FailureParameters failures;
};

struct ScheduledKick {
  double time = 0.0;                                   // s
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

// Where in its random-region a ball may be drawn, stated by the scenario before any run, so that
// an experiment never picks its seeds by what the world turned out to be (issue 15). 7.4's
// experiment 1 (figure 7.4) has the robot "observing the scenario": in-front-unshadowed draws the
// ball only where it lies in front of the robot `seen-from` (|bearing| from its heading at most
// max-bearing) and where the ground line from that robot's position to the ball clears every
// obstacle's footprint (other than the robot's own) by the ball's radius plus sight-margin. A
// ground point hidden by an object lies on a line from below the camera through the object's
// footprint (world/shadow.hpp: the shadow is the union of segments [p, k·p], p in the
// footprint), so such a ball lies outside every object's shadow as seen from the robot, whatever
// the object's height. The rule is a condition on the draw (draws that break it are redrawn), not
// a filter on outcomes: the ball's later motion and the perception are not consulted.
struct BallPlacementRule {
  enum class Kind : std::uint8_t { Anywhere, InFrontUnshadowed };
  Kind kind = Kind::Anywhere;
  std::string seenFrom;                        // robot name; empty: the scenario's first robot
  double maxBearing = 0.5 * std::numbers::pi;  // rad: the half plane before the robot
  double sightMargin = 0.1;                    // m beyond the ball's radius
};

struct BallSpec {
  Placement placement;     // default: the kick-off point
  BallPlacementRule rule;  // applies to a random-region placement
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  std::vector<ScheduledKick> kicks;
};

struct Scenario {
  std::string name = "scenario";
  std::uint64_t seed = 1;
  double duration = 60.0;  // s
  WorldParameters parameters;
  BallSpec ball;
  std::vector<ObjectSpec> objects;
  std::vector<RobotSpec> robots;
};

// Raised for every bad scenario; what() reads "<source>: <key path>: <problem>", key() is the
// path (e.g. "robots[1].motion.speed").
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& source, const std::string& key, const std::string& problem);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

Scenario loadScenario(const std::filesystem::path& path);
// `source` names the text in error messages.
Scenario parseScenario(std::string_view yaml, std::string_view source = "<scenario>");
// Consistency checks that do not depend on YAML (names unique, relative-to known, values in
// range); parseScenario calls it, programmatic scenarios may too.
void validateScenario(const Scenario& scenario, std::string_view source = "<scenario>");

}  // namespace world
