#include "world/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

namespace world {
namespace {

constexpr double kMilli = 1e-3;  // mm → m, ms → s, mm/s → m/s

// A YAML mapping with its key path, reading values with the scenario's units and failing with
// the key's full path.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, const std::string& source)
      : node_(std::move(node)), path_(std::move(path)), source_(&source) {
    if (!node_.IsMap()) {
      throw ScenarioError(*source_, path_.empty() ? "<top level>" : path_, "expected a mapping");
    }
  }

  std::string keyPath(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const {
    throw ScenarioError(*source_, keyPath(key), problem);
  }

  // Refuses any key not in `known`, listing the known ones.
  void allowOnly(std::initializer_list<std::string_view> known) const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      bool found = false;
      for (std::string_view k : known) {
        found = found || k == key;
      }
      if (!found) {
        std::string list;
        for (std::string_view k : known) {
          list += (list.empty() ? "" : ", ") + std::string(k);
        }
        fail(key, "unknown key (known: " + list + ")");
      }
    }
  }

  bool has(std::string_view key) const { return static_cast<bool>(node_[std::string(key)]); }
  const YAML::Node& node() const { return node_; }
  const std::string* source() const { return source_; }

  double number(std::string_view key, double fallback, double scale = 1.0) const {
    if (!has(key)) {
      return fallback;
    }
    return scalar(node_[std::string(key)], key) * scale;
  }
  double length(std::string_view key, double fallback) const {
    return number(key, fallback, kMilli);
  }
  double time(std::string_view key, double fallback) const { return number(key, fallback, kMilli); }
  double positive(std::string_view key, double fallback, double scale = 1.0) const {
    const double v = number(key, fallback, scale);
    if (!(v > 0.0)) {
      fail(key, "must be greater than zero");
    }
    return v;
  }
  double nonNegative(std::string_view key, double fallback, double scale = 1.0) const {
    const double v = number(key, fallback, scale);
    if (!(v >= 0.0)) {
      fail(key, "must not be negative");
    }
    return v;
  }
  double fraction(std::string_view key, double fallback) const {
    const double v = number(key, fallback);
    if (!(v >= 0.0 && v <= 1.0)) {
      fail(key, "must lie in [0, 1]");
    }
    return v;
  }
  int integer(std::string_view key, int fallback, int minimum) const {
    if (!has(key)) {
      return fallback;
    }
    const double v = scalar(node_[std::string(key)], key);
    if (v != std::floor(v) || v < minimum || v > 1e9) {
      fail(key, "must be a whole number of at least " + std::to_string(minimum));
    }
    return static_cast<int>(v);
  }
  bool boolean(std::string_view key, bool fallback) const {
    if (!has(key)) {
      return fallback;
    }
    try {
      return node_[std::string(key)].as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }
  std::string text(std::string_view key, const std::string& fallback) const {
    if (!has(key)) {
      return fallback;
    }
    const YAML::Node n = node_[std::string(key)];
    if (!n.IsScalar()) {
      fail(key, "expected a string");
    }
    return n.as<std::string>();
  }
  std::vector<double> numbers(std::string_view key, std::size_t count, double scale) const {
    const YAML::Node n = node_[std::string(key)];
    if (!n.IsSequence() || (count != 0 && n.size() != count)) {
      fail(key, count != 0 ? "expected a list of " + std::to_string(count) + " numbers"
                           : "expected a list of numbers");
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < n.size(); ++i) {
      values.push_back(scalar(n[i], key) * scale);
    }
    return values;
  }
  Eigen::Vector2d vector2(std::string_view key, double scale) const {
    const std::vector<double> v = numbers(key, 2, scale);
    return {v[0], v[1]};
  }
  std::optional<Eigen::Vector2d> optionalVector2(std::string_view key, double scale) const {
    if (!has(key)) {
      return std::nullopt;
    }
    return vector2(key, scale);
  }
  Region region(std::string_view key) const {
    const std::vector<double> v = numbers(key, 4, kMilli);
    if (!(v[0] < v[2] && v[1] < v[3])) {
      fail(key, "expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1");
    }
    return {{v[0], v[1]}, {v[2], v[3]}};
  }
  std::optional<Reader> child(std::string_view key) const {
    if (!has(key)) {
      return std::nullopt;
    }
    return Reader(node_[std::string(key)], keyPath(key), *source_);
  }
  // The mappings of a list under `key`, with paths key[i].
  std::vector<Reader> list(std::string_view key) const {
    std::vector<Reader> items;
    if (!has(key)) {
      return items;
    }
    const YAML::Node n = node_[std::string(key)];
    if (!n.IsSequence()) {
      fail(key, "expected a list");
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      items.emplace_back(n[i], keyPath(key) + "[" + std::to_string(i) + "]", *source_);
    }
    return items;
  }

 private:
  double scalar(const YAML::Node& n, std::string_view key) const {
    if (!n.IsScalar()) {
      fail(key, "expected a number");
    }
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.as<std::string>() + "'");
    }
    if (!std::isfinite(v)) {
      fail(key, "must be finite");
    }
    return v;
  }

  YAML::Node node_;
  std::string path_;
  const std::string* source_;
};

void readField(const Reader& r, WorldParameters& p) {
  r.allowOnly({"length", "width", "goal-depth", "goal-width", "goal-area-length", "goal-area-width",
               "penalty-mark-distance", "centre-circle-diameter", "border-strip-width",
               "pole-distance-to-field", "pole-radius", "goal-post-radius", "line-width",
               "goal-height", "pole-height"});
  grid::FieldDimensions& f = p.field;
  f.fieldLength = r.positive("length", f.fieldLength, kMilli);
  f.fieldWidth = r.positive("width", f.fieldWidth, kMilli);
  f.goalDepth = r.positive("goal-depth", f.goalDepth, kMilli);
  f.goalWidth = r.positive("goal-width", f.goalWidth, kMilli);
  f.goalAreaLength = r.positive("goal-area-length", f.goalAreaLength, kMilli);
  f.goalAreaWidth = r.positive("goal-area-width", f.goalAreaWidth, kMilli);
  f.penaltyMarkDistance = r.positive("penalty-mark-distance", f.penaltyMarkDistance, kMilli);
  f.centreCircleDiameter = r.positive("centre-circle-diameter", f.centreCircleDiameter, kMilli);
  f.borderStripWidth = r.positive("border-strip-width", f.borderStripWidth, kMilli);
  f.poleDistanceToField = r.nonNegative("pole-distance-to-field", f.poleDistanceToField, kMilli);
  f.poleRadius = r.positive("pole-radius", f.poleRadius, kMilli);
  f.goalPostRadius = r.positive("goal-post-radius", f.goalPostRadius, kMilli);
  f.lineWidth = r.positive("line-width", f.lineWidth, kMilli);
  p.fieldObjects.goalHeight = r.positive("goal-height", p.fieldObjects.goalHeight, kMilli);
  p.fieldObjects.poleHeight = r.positive("pole-height", p.fieldObjects.poleHeight, kMilli);
}

// ---- camera (issue 15: the world's own camera, world::CameraParameters) ----------------------

CameraModelKind cameraModel(const Reader& r, const std::string& model) {
  if (model == "realistic") {
    return CameraModelKind::Realistic;
  }
  if (model == "idealised") {
    return CameraModelKind::Idealised;
  }
  r.fail("model", "expected realistic or idealised, got '" + model + "'");
}

void readCameraErrors(const Reader& r, CameraParameters& c) {
  c.cameraForward = r.number("camera-forward", c.cameraForward, kMilli);
  c.cameraUp = r.number("camera-up", c.cameraUp, kMilli);
  c.hipHeight = r.nonNegative("hip-height", c.hipHeight, kMilli);
  c.mountingStdDev = r.nonNegative("mounting-std-dev", c.mountingStdDev);
  c.gaitFrequency = r.nonNegative("gait-frequency", c.gaitFrequency);
  c.swayRollAmplitude = r.nonNegative("sway-roll-amplitude", c.swayRollAmplitude);
  c.swayPitchAmplitude = r.nonNegative("sway-pitch-amplitude", c.swayPitchAmplitude);
  c.turnSwayGain = r.nonNegative("turn-sway-gain", c.turnSwayGain);
  c.kickSwayPitch = r.nonNegative("kick-sway-pitch", c.kickSwayPitch);
  c.kickDuration = r.nonNegative("kick-duration", c.kickDuration, kMilli);
  c.nominalImageJointOffset =
      r.nonNegative("nominal-image-joint-offset", c.nominalImageJointOffset, kMilli);
  c.blurSpeedThreshold = r.nonNegative("blur-speed-threshold", c.blurSpeedThreshold);
  c.blurMissPerSpeed = r.nonNegative("blur-miss-per-speed", c.blurMissPerSpeed);
  c.blurStdDevPerSpeed = r.nonNegative("blur-std-dev-per-speed", c.blurStdDevPerSpeed);
  c.missRateNear = r.fraction("miss-rate-near", c.missRateNear);
  c.missRateFar = r.fraction("miss-rate-far", c.missRateFar);
  c.missRateHidden = r.fraction("miss-rate-hidden", c.missRateHidden);
  c.falsePositiveRate = r.fraction("false-positive-rate", c.falsePositiveRate);
  c.phantomRate = r.fraction("phantom-rate", c.phantomRate);
  c.phantomLifetime = r.nonNegative("phantom-lifetime", c.phantomLifetime, kMilli);
  c.phantomRadius = r.positive("phantom-radius", c.phantomRadius, kMilli);
  c.phantomDetection = r.fraction("phantom-detection", c.phantomDetection);
  c.ballObstacleRate = r.fraction("ball-obstacle-rate", c.ballObstacleRate);
  c.goalPostObstacleRate = r.fraction("goal-post-obstacle-rate", c.goalPostObstacleRate);
}

// `camera: idealised` or a mapping; `model: idealised` switches every error source off first,
// so that keys given with it still apply.
void readCamera(const YAML::Node& node, const Reader& top, CameraParameters& c) {
  if (node.IsScalar()) {
    const std::string model = node.as<std::string>();
    if (model == "idealised") {
      c = CameraParameters::idealised();
    } else if (model != "realistic") {
      top.fail("camera", "expected realistic, idealised or a mapping, got '" + model + "'");
    }
    return;
  }
  const Reader r(node, "camera", *top.source());
  r.allowOnly({"model",
               "height",
               "horizontal-opening-angle",
               "vertical-opening-angle",
               "max-distance",
               "min-pan",
               "max-pan",
               "min-tilt",
               "max-tilt",
               "camera-forward",
               "camera-up",
               "hip-height",
               "mounting-std-dev",
               "gait-frequency",
               "sway-roll-amplitude",
               "sway-pitch-amplitude",
               "turn-sway-gain",
               "kick-sway-pitch",
               "kick-duration",
               "nominal-image-joint-offset",
               "blur-speed-threshold",
               "blur-miss-per-speed",
               "blur-std-dev-per-speed",
               "miss-rate-near",
               "miss-rate-far",
               "miss-rate-hidden",
               "false-positive-rate",
               "phantom-rate",
               "phantom-lifetime",
               "phantom-radius",
               "phantom-detection",
               "ball-obstacle-rate",
               "goal-post-obstacle-rate"});
  if (r.has("model") &&
      cameraModel(r, r.text("model", "realistic")) == CameraModelKind::Idealised) {
    c = CameraParameters::idealised();
  }
  c.height = r.positive("height", c.height, kMilli);
  c.horizontalOpeningAngle = r.positive("horizontal-opening-angle", c.horizontalOpeningAngle);
  c.verticalOpeningAngle = r.positive("vertical-opening-angle", c.verticalOpeningAngle);
  c.maxDistance = r.positive("max-distance", c.maxDistance, kMilli);
  c.minPan = r.number("min-pan", c.minPan);
  c.maxPan = r.number("max-pan", c.maxPan);
  c.minTilt = r.number("min-tilt", c.minTilt);
  c.maxTilt = r.number("max-tilt", c.maxTilt);
  if (c.horizontalOpeningAngle >= 3.0 || c.verticalOpeningAngle >= 3.0) {
    r.fail("horizontal-opening-angle", "opening angles must be below π");
  }
  if (!(c.minPan < c.maxPan)) {
    r.fail("min-pan", "must be less than max-pan");
  }
  if (!(c.minTilt < c.maxTilt)) {
    r.fail("min-tilt", "must be less than max-tilt");
  }
  readCameraErrors(r, c);
  if (c.cameraUp >= c.height) {
    r.fail("camera-up", "must be less than height");
  }
}

// ---- end of camera ----------------------------------------------------------------------------

void readHead(const Reader& r, HeadParameters& h) {
  r.allowOnly({"max-pan-speed", "max-tilt-speed", "position-gain"});
  h.maxPanSpeed = r.positive("max-pan-speed", h.maxPanSpeed);
  h.maxTiltSpeed = r.positive("max-tilt-speed", h.maxTiltSpeed);
  h.positionGain = r.positive("position-gain", h.positionGain);
}

void readHeadNoise(const Reader& r, HeadNoiseParameters& n) {
  r.allowOnly({"image-joint-offset-min", "image-joint-offset-max", "pan-std-dev", "tilt-std-dev",
               "walking-pan-std-dev", "walking-tilt-std-dev"});
  n.imageJointOffsetMin = r.nonNegative("image-joint-offset-min", n.imageJointOffsetMin, kMilli);
  n.imageJointOffsetMax = r.nonNegative("image-joint-offset-max", n.imageJointOffsetMax, kMilli);
  if (n.imageJointOffsetMax < n.imageJointOffsetMin) {
    r.fail("image-joint-offset-max", "must not be less than image-joint-offset-min");
  }
  n.panStdDev = r.nonNegative("pan-std-dev", n.panStdDev);
  n.tiltStdDev = r.nonNegative("tilt-std-dev", n.tiltStdDev);
  n.walkingPanStdDev = r.nonNegative("walking-pan-std-dev", n.walkingPanStdDev);
  n.walkingTiltStdDev = r.nonNegative("walking-tilt-std-dev", n.walkingTiltStdDev);
}

void readObstaclePerceptor(const Reader& r, ObstaclePerceptorParameters& o) {
  r.allowOnly({"scanlines", "base-point-std-dev", "outlier-rate", "outlier-min-height",
               "outlier-max-height"});
  o.scanlineCount = r.integer("scanlines", o.scanlineCount, 1);
  o.basePointStdDev = r.nonNegative("base-point-std-dev", o.basePointStdDev);
  o.outlierRate = r.fraction("outlier-rate", o.outlierRate);
  o.outlierMinHeight = r.fraction("outlier-min-height", o.outlierMinHeight);
  o.outlierMaxHeight = r.fraction("outlier-max-height", o.outlierMaxHeight);
  if (o.outlierMaxHeight < o.outlierMinHeight) {
    r.fail("outlier-max-height", "must not be less than outlier-min-height");
  }
}

void readBallPerceptor(const Reader& r, BallPerceptorParameters& b) {
  r.allowOnly({"max-distance", "detection-probability", "pixel-std-dev"});
  b.maxDistance = r.positive("max-distance", b.maxDistance, kMilli);
  b.detectionProbability = r.fraction("detection-probability", b.detectionProbability);
  b.pixelStdDev = r.nonNegative("pixel-std-dev", b.pixelStdDev);
}

void readBallModel(const Reader& r, BallModelParameters& b) {
  r.allowOnly(
      {"validity-decay-time", "acceleration-std-dev", "rolling-deceleration", "reset-distance"});
  b.validityDecayTime = r.positive("validity-decay-time", b.validityDecayTime, kMilli);
  b.accelerationStdDev = r.nonNegative("acceleration-std-dev", b.accelerationStdDev, kMilli);
  b.rollingDeceleration = r.nonNegative("rolling-deceleration", b.rollingDeceleration, kMilli);
  b.resetDistance = r.positive("reset-distance", b.resetDistance);
}

void readLandmarks(const Reader& r, LandmarkPerceptorParameters& l) {
  r.allowOnly({"max-distance", "line-crossing-max-distance"});
  l.maxDistance = r.positive("max-distance", l.maxDistance, kMilli);
  l.lineCrossingMaxDistance =
      r.positive("line-crossing-max-distance", l.lineCrossingMaxDistance, kMilli);
}

void readLocalization(const Reader& r, LocalizationParameters& l) {
  r.allowOnly({"initial-reliability", "rise-rate", "decay-rate", "walking-decay-rate",
               "min-position-std-dev", "max-position-std-dev", "min-heading-std-dev",
               "max-heading-std-dev", "error-correlation-time", "jump-reliability-loss",
               "fall-reliability-factor"});
  l.initialReliability = r.fraction("initial-reliability", l.initialReliability);
  l.riseRate = r.nonNegative("rise-rate", l.riseRate);
  l.decayRate = r.nonNegative("decay-rate", l.decayRate);
  l.walkingDecayRate = r.nonNegative("walking-decay-rate", l.walkingDecayRate);
  l.minPositionStdDev = r.nonNegative("min-position-std-dev", l.minPositionStdDev, kMilli);
  l.maxPositionStdDev = r.nonNegative("max-position-std-dev", l.maxPositionStdDev, kMilli);
  l.minHeadingStdDev = r.nonNegative("min-heading-std-dev", l.minHeadingStdDev);
  l.maxHeadingStdDev = r.nonNegative("max-heading-std-dev", l.maxHeadingStdDev);
  l.errorCorrelationTime = r.positive("error-correlation-time", l.errorCorrelationTime, kMilli);
  l.jumpReliabilityLoss = r.fraction("jump-reliability-loss", l.jumpReliabilityLoss);
  l.fallReliabilityFactor = r.fraction("fall-reliability-factor", l.fallReliabilityFactor);
  if (l.maxPositionStdDev < l.minPositionStdDev) {
    r.fail("max-position-std-dev", "must not be less than min-position-std-dev");
  }
  if (l.maxHeadingStdDev < l.minHeadingStdDev) {
    r.fail("max-heading-std-dev", "must not be less than min-heading-std-dev");
  }
}

void readWalk(const Reader& r, WorldParameters& p) {
  r.allowOnly({"max-forward-speed", "max-backward-speed", "max-sideways-speed", "max-turn-speed",
               "kick-reach"});
  WalkLimits& w = p.walk;
  w.maxForwardSpeed = r.positive("max-forward-speed", w.maxForwardSpeed, kMilli);
  w.maxBackwardSpeed = r.positive("max-backward-speed", w.maxBackwardSpeed, kMilli);
  w.maxSidewaysSpeed = r.positive("max-sideways-speed", w.maxSidewaysSpeed, kMilli);
  w.maxTurnSpeed = r.positive("max-turn-speed", w.maxTurnSpeed);
  p.kickReach = r.nonNegative("kick-reach", p.kickReach, kMilli);
}

// position / random-region / relative-to / heading of an object, robot or the ball.
Placement readPlacement(const Reader& r, bool required, bool withPose) {
  Placement p;
  if (withPose && r.has("pose")) {
    const std::vector<double> v = r.numbers("pose", 3, 1.0);
    p.position = Eigen::Vector2d(v[0] * kMilli, v[1] * kMilli);
    p.heading = v[2];
  } else if (!withPose) {
    p.position = r.optionalVector2("position", kMilli);
    p.heading = r.number("heading", 0.0);
  } else {
    p.heading = r.number("heading", 0.0);
  }
  if (r.has("random-region")) {
    if (p.position) {
      r.fail("random-region", withPose ? "give either pose or random-region"
                                       : "give either position or random-region");
    }
    p.randomRegion = r.region("random-region");
  }
  if (r.has("relative-to")) {
    p.relativeTo = r.text("relative-to", "");
    if (p.randomRegion) {
      r.fail("relative-to", "applies to a position, not to a random-region");
    }
  }
  if (required && !p.position && !p.randomRegion) {
    r.fail(withPose ? "pose" : "position", "required (or random-region)");
  }
  return p;
}

// The ball's placement rule (BallPlacementRule): placement, seen-from, sight-margin.
BallPlacementRule readBallPlacementRule(const Reader& r, const Placement& placement) {
  BallPlacementRule rule;
  const std::string kind = r.text("placement", "anywhere");
  if (kind == "in-front-unshadowed") {
    rule.kind = BallPlacementRule::Kind::InFrontUnshadowed;
  } else if (kind != "anywhere") {
    r.fail("placement", "unknown rule '" + kind + "' (anywhere or in-front-unshadowed)");
  }
  if (rule.kind == BallPlacementRule::Kind::Anywhere &&
      (r.has("seen-from") || r.has("sight-margin"))) {
    r.fail(r.has("seen-from") ? "seen-from" : "sight-margin",
           "applies to placement: in-front-unshadowed");
  }
  if (rule.kind != BallPlacementRule::Kind::Anywhere && !placement.randomRegion) {
    r.fail("placement", "a placement rule needs a random-region to draw from");
  }
  rule.seenFrom = r.text("seen-from", rule.seenFrom);
  rule.sightMargin = r.nonNegative("sight-margin", rule.sightMargin, kMilli);
  return rule;
}

void readBall(const Reader& r, Scenario& s) {
  r.allowOnly({"position", "random-region", "velocity", "radius", "rolling-deceleration",
               "restitution", "border-restitution", "out-time", "kicks", "placement", "seen-from",
               "sight-margin"});
  s.ball.placement = readPlacement(r, false, false);
  s.ball.rule = readBallPlacementRule(r, s.ball.placement);
  s.ball.velocity = r.optionalVector2("velocity", kMilli).value_or(Eigen::Vector2d::Zero());
  BallParameters& b = s.parameters.ball;
  b.radius = r.positive("radius", b.radius, kMilli);
  b.rollingDeceleration = r.nonNegative("rolling-deceleration", b.rollingDeceleration, kMilli);
  b.restitution = r.fraction("restitution", b.restitution);
  b.borderRestitution = r.fraction("border-restitution", b.borderRestitution);
  s.parameters.ballOutTime = r.nonNegative("out-time", s.parameters.ballOutTime, kMilli);
  for (const Reader& k : r.list("kicks")) {
    k.allowOnly({"time", "velocity"});
    if (!k.has("time") || !k.has("velocity")) {
      k.fail(k.has("time") ? "velocity" : "time", "required");
    }
    s.ball.kicks.push_back({k.time("time", 0.0), k.vector2("velocity", kMilli)});
  }
}

ObjectKind objectKind(const Reader& r) {
  if (!r.has("type")) {
    r.fail("type", "required (pole, pylon or box)");
  }
  const std::string type = r.text("type", "");
  if (type == "pole") {
    return ObjectKind::Pole;
  }
  if (type == "pylon") {
    return ObjectKind::Pylon;
  }
  if (type == "box") {
    return ObjectKind::Box;
  }
  r.fail("type", "unknown object type '" + type + "' (pole, pylon or box)");
}

ObjectSpec readObject(const Reader& r, std::size_t index) {
  r.allowOnly({"type", "name", "position", "random-region", "relative-to", "radius", "size",
               "heading", "height", "top-scale"});
  ObjectSpec o;
  o.kind = objectKind(r);
  o.name = r.text("name", std::string(toString(o.kind)) + "-" + std::to_string(index + 1));
  o.placement = readPlacement(r, true, false);
  switch (o.kind) {
    case ObjectKind::Pylon:
      o.radius = r.positive("radius", 0.1, kMilli);
      o.height = r.positive("height", 0.3, kMilli);
      o.topScale = r.fraction("top-scale", 0.2);
      break;
    case ObjectKind::Box:
      o.size = r.optionalVector2("size", kMilli).value_or(o.size);
      if (!(o.size.x() > 0.0 && o.size.y() > 0.0)) {
        r.fail("size", "must be greater than zero");
      }
      o.height = r.positive("height", 0.3, kMilli);
      break;
    default:
      o.radius = r.positive("radius", 0.05, kMilli);
      o.height = r.positive("height", 0.6, kMilli);
      break;
  }
  if (o.kind != ObjectKind::Box && (r.has("size") || r.has("heading"))) {
    r.fail(r.has("size") ? "size" : "heading", "only a box has a size and a heading");
  }
  if (o.kind == ObjectKind::Box && r.has("radius")) {
    r.fail("radius", "a box has a size, not a radius");
  }
  if (o.kind != ObjectKind::Pylon && r.has("top-scale")) {
    r.fail("top-scale", "only a pylon has a top-scale");
  }
  return o;
}

MotionSpec readMotion(const Reader& r) {
  r.allowOnly({"type", "speed", "size", "centre", "clockwise", "kick-target", "kick-speed",
               "behind-distance", "pause-after-kick", "repeat", "goal", "clear-margin", "region",
               "clearance"});
  MotionSpec m;
  const std::string type = r.text("type", "standing");
  if (type == "standing") {
    m.type = MotionType::Standing;
  } else if (type == "rectangle-around-ball") {
    m.type = MotionType::RectangleAroundBall;
  } else if (type == "curve-approach") {
    m.type = MotionType::CurveApproach;
  } else if (type == "goalie") {
    m.type = MotionType::Goalie;
  } else if (type == "random-walk") {
    m.type = MotionType::RandomWalk;
  } else {
    r.fail("type", "unknown motion '" + type +
                       "' (standing, rectangle-around-ball, curve-approach, goalie, random-walk)");
  }
  m.speed = r.nonNegative("speed", m.speed, kMilli);
  m.rectangleSize = r.optionalVector2("size", kMilli).value_or(m.rectangleSize);
  if (!(m.rectangleSize.x() > 0.0 && m.rectangleSize.y() > 0.0)) {
    r.fail("size", "must be greater than zero");
  }
  m.centre = r.optionalVector2("centre", kMilli);
  m.clockwise = r.boolean("clockwise", m.clockwise);
  m.kickTarget = r.optionalVector2("kick-target", kMilli);
  m.kickSpeed = r.nonNegative("kick-speed", m.kickSpeed, kMilli);
  if (r.has("behind-distance")) {
    m.behindDistance = r.positive("behind-distance", 0.0, kMilli);
  }
  m.pauseAfterKick = r.nonNegative("pause-after-kick", m.pauseAfterKick, kMilli);
  m.repeat = r.boolean("repeat", m.repeat);
  const std::string goal = r.text("goal", "own");
  if (goal == "own") {
    m.goal = GoalSide::Own;
  } else if (goal == "opponent") {
    m.goal = GoalSide::Opponent;
  } else {
    r.fail("goal", "expected own or opponent, got '" + goal + "'");
  }
  m.clearMargin = r.nonNegative("clear-margin", m.clearMargin, kMilli);
  if (r.has("region")) {
    m.region = r.region("region");
  }
  m.clearance = r.nonNegative("clearance", m.clearance, kMilli);
  return m;
}

FailureParameters readFailures(const Reader& r) {
  r.allowOnly({"jump-times", "jump-mean-interval", "jump-distance", "jump-angle", "jump-duration",
               "fall-times", "fall-mean-interval", "fall-duration"});
  FailureParameters f;
  if (r.has("jump-times")) {
    f.jumpTimes = r.numbers("jump-times", 0, kMilli);
  }
  f.jumpMeanInterval = r.nonNegative("jump-mean-interval", f.jumpMeanInterval, kMilli);
  f.jumpDistance = r.nonNegative("jump-distance", f.jumpDistance, kMilli);
  f.jumpAngle = r.nonNegative("jump-angle", f.jumpAngle);
  f.jumpDuration = r.positive("jump-duration", f.jumpDuration, kMilli);
  if (r.has("fall-times")) {
    f.fallTimes = r.numbers("fall-times", 0, kMilli);
  }
  f.fallMeanInterval = r.nonNegative("fall-mean-interval", f.fallMeanInterval, kMilli);
  f.fallDuration = r.positive("fall-duration", f.fallDuration, kMilli);
  return f;
}

RobotSpec readRobot(const Reader& r) {
  r.allowOnly({"name", "team", "id", "pose", "random-region", "heading", "radius", "height",
               "perceive", "head", "motion", "failures"});
  RobotSpec robot;
  if (!r.has("name")) {
    r.fail("name", "required");
  }
  robot.name = r.text("name", "");
  robot.team = r.integer("team", robot.team, 1);
  robot.id = r.integer("id", robot.id, 1);
  robot.placement = readPlacement(r, true, true);
  if (r.has("heading") && r.has("pose")) {
    r.fail("heading", "the heading is the pose's third value");
  }
  robot.radius = r.positive("radius", robot.radius, kMilli);
  robot.height = r.positive("height", robot.height, kMilli);
  robot.perceive = r.boolean("perceive", robot.perceive);
  if (const std::optional<Reader> head = r.child("head")) {
    head->allowOnly({"pan", "tilt"});
    robot.head.pan = head->number("pan", robot.head.pan);
    robot.head.tilt = head->number("tilt", robot.head.tilt);
  }
  if (const std::optional<Reader> motion = r.child("motion")) {
    robot.motion = readMotion(*motion);
  }
  if (const std::optional<Reader> failures = r.child("failures")) {
    robot.failures = readFailures(*failures);
  }
  return robot;
}

Scenario readScenario(const Reader& r, const std::string& source, const std::string& stem) {
  r.allowOnly({"name", "seed", "duration", "frame-rate", "placement-clearance", "field", "camera",
               "head", "head-noise", "obstacle-perceptor", "ball-perceptor", "ball-model",
               "landmarks", "localization", "walk", "ball", "objects", "robots"});
  Scenario s;
  s.name = r.text("name", stem);
  if (r.has("seed")) {
    const double seed = r.number("seed", 0.0);
    if (seed < 0.0 || seed != std::floor(seed) || seed > 9.007199254740992e15) {
      r.fail("seed", "must be a whole number from 0 to 2^53");
    }
    s.seed = static_cast<std::uint64_t>(seed);
  }
  s.duration = r.positive("duration", s.duration, kMilli);
  WorldParameters& p = s.parameters;
  p.frameRate = r.positive("frame-rate", p.frameRate);
  p.placementClearance = r.nonNegative("placement-clearance", p.placementClearance, kMilli);
  if (auto c = r.child("field")) readField(*c, p);
  if (r.has("camera")) readCamera(r.node()["camera"], r, p.camera);
  if (auto c = r.child("head")) readHead(*c, p.head);
  if (auto c = r.child("head-noise")) readHeadNoise(*c, p.headNoise);
  if (auto c = r.child("obstacle-perceptor")) readObstaclePerceptor(*c, p.obstaclePerceptor);
  if (auto c = r.child("ball-perceptor")) readBallPerceptor(*c, p.ballPerceptor);
  if (auto c = r.child("ball-model")) readBallModel(*c, p.ballModel);
  if (auto c = r.child("landmarks")) readLandmarks(*c, p.landmarks);
  if (auto c = r.child("localization")) readLocalization(*c, p.localization);
  if (auto c = r.child("walk")) readWalk(*c, p);
  if (auto c = r.child("ball")) readBall(*c, s);
  const std::vector<Reader> objects = r.list("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    s.objects.push_back(readObject(objects[i], i));
  }
  for (const Reader& robot : r.list("robots")) {
    s.robots.push_back(readRobot(robot));
  }
  (void)source;
  return s;
}

// A rule needs a drawn ball and a robot to see it from.
void validateBallPlacementRule(const Scenario& s, const std::string& source) {
  const BallPlacementRule& rule = s.ball.rule;
  if (rule.kind == BallPlacementRule::Kind::Anywhere) {
    return;
  }
  if (!s.ball.placement.randomRegion) {
    throw ScenarioError(source, "ball.placement", "a placement rule needs a random-region");
  }
  if (s.robots.empty()) {
    throw ScenarioError(source, "ball.placement", "in-front-unshadowed needs a robot");
  }
  if (!rule.seenFrom.empty() &&
      std::none_of(s.robots.begin(), s.robots.end(),
                   [&](const RobotSpec& r) { return r.name == rule.seenFrom; })) {
    throw ScenarioError(source, "ball.seen-from", "no robot named '" + rule.seenFrom + "'");
  }
}

}  // namespace

ScenarioError::ScenarioError(const std::string& source, const std::string& key,
                             const std::string& problem)
    : std::runtime_error(source + ": " + key + ": " + problem), key_(key) {}

void validateScenario(const Scenario& s, std::string_view sourceView) {
  const std::string source(sourceView);
  std::set<std::string> names;
  std::set<std::pair<int, int>> ids;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    const std::string path = "robots[" + std::to_string(i) + "]";
    if (r.name.empty()) {
      throw ScenarioError(source, path + ".name", "must not be empty");
    }
    if (!names.insert(r.name).second) {
      throw ScenarioError(source, path + ".name", "'" + r.name + "' is used twice");
    }
    if (!ids.insert({r.team, r.id}).second) {
      throw ScenarioError(
          source, path + ".id",
          "team " + std::to_string(r.team) + " has robot " + std::to_string(r.id) + " twice");
    }
    if (!r.placement.relativeTo.empty()) {
      throw ScenarioError(source, path + ".relative-to", "robots are placed in the world frame");
    }
  }
  const auto checkRelative = [&](const Placement& p, const std::string& path) {
    if (p.relativeTo.empty()) {
      return;
    }
    for (const RobotSpec& r : s.robots) {
      if (r.name == p.relativeTo) {
        if (r.placement.randomRegion) {
          throw ScenarioError(source, path + ".relative-to",
                              "robot '" + p.relativeTo + "' has a random position");
        }
        return;
      }
    }
    throw ScenarioError(source, path + ".relative-to", "no robot named '" + p.relativeTo + "'");
  };
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    if (!names.insert(s.objects[i].name).second) {
      throw ScenarioError(source, path + ".name", "'" + s.objects[i].name + "' is used twice");
    }
    checkRelative(s.objects[i].placement, path);
  }
  checkRelative(s.ball.placement, "ball");
  validateBallPlacementRule(s, source);
  if (s.parameters.obstaclePerceptor.scanlineCount < 1) {
    throw ScenarioError(source, "obstacle-perceptor.scanlines", "must be at least 1");
  }
  if (!(s.parameters.frameRate > 0.0)) {
    throw ScenarioError(source, "frame-rate", "must be greater than zero");
  }
}

Scenario parseScenario(std::string_view yaml, std::string_view sourceView) {
  const std::string source(sourceView);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  std::string stem = std::filesystem::path(source).stem().string();
  if (stem.empty() || stem.front() == '<') {
    stem = "scenario";
  }
  Scenario s = root.IsNull() ? Scenario{} : readScenario(Reader(root, "", source), source, stem);
  if (root.IsNull()) {
    s.name = stem;
  }
  validateScenario(s, source);
  return s;
}

Scenario loadScenario(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError(path.string(), "<file>", "cannot be opened");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path.string());
}

}  // namespace world
