#include "gaze/active_gaze_control.hpp"

#include <algorithm>
#include <cmath>

namespace gaze {
namespace {

HeadContext headContext(const GazeInput& in) {
  return {in.time, in.robot, in.ball, in.head};
}

bool followsBall(HeadBehavior b) {
  return b == HeadBehavior::BallTracking || b == HeadBehavior::LookAtBall ||
         b == HeadBehavior::LookLateral;
}

}  // namespace

ActiveGazeControl::ActiveGazeControl(const grid::GridMapBase& geometry,
                                     const grid::CameraModel& camera,
                                     const GazeParameters& parameters,
                                     const HeadBehaviorParameters& behaviors, std::uint32_t seed)
    : camera_(camera),
      params_(parameters),
      map_(geometry, seed),
      fove_(camera),
      behaviors_(camera, behaviors) {
  addGazeParameters(table_, params_);
  decision_.candidates.reserve(64);
  syncParameters();
}

void ActiveGazeControl::request(HeadBehavior behavior,
                                const std::optional<Eigen::Vector2d>& point) {
  requested_ = behavior;
  requestedPoint_ = point;
}

void ActiveGazeControl::syncParameters() {
  if (params_.excludeBody != bodyOn_ || params_.bodyMinPan != bodyPan_ ||
      params_.bodyMinTilt != bodyTilt_) {
    bodyOn_ = params_.excludeBody;
    bodyPan_ = params_.bodyMinPan;
    bodyTilt_ = params_.bodyMinTilt;
    body_ = bodyOn_ ? BodyExclusion::shoulders(bodyPan_, bodyTilt_, camera_.parameters())
                    : BodyExclusion();
  }
  inhibition_.setParameters(InhibitionParameters::from(params_));
}

void ActiveGazeControl::rankCandidates(const grid::Pose2& pose) {
  std::vector<GazeCandidate>& out = decision_.candidates;
  out.clear();
  const Eigen::Isometry2d robotTworld = pose.transform().inverse();
  const FoveWeight weight = params_.foveGaussianWeight ? FoveWeight::Gaussian : FoveWeight::Clamped;
  auto add = [&](const Particle& p) {
    GazeCandidate c;
    c.world = map_.cellCentreToWorld(p.cell);
    c.robot = robotTworld * c.world;
    c.entropy = p.entropy;
    c.weight = p.weight;
    c.origin = p.origin;
    const FoveView view = fove_.view(c.robot, pose);
    c.angles = view.head;
    c.view = view.ellipse;
    if (params_.useFove) {
      c.fove = fove_.evaluate(map_, view.ellipse, weight).mean;
    }
    out.push_back(c);
  };
  for (const Particle& p : map_.particles().forced()) {
    add(p);
  }
  for (const Particle& p : map_.particles().particles()) {
    add(p);
  }
  // Best first. The last tie-break (the cell) makes the order total, so that std::sort (which,
  // unlike std::stable_sort, needs no scratch buffer) is deterministic.
  auto particleOrder = [](const GazeCandidate& a, const GazeCandidate& b) {
    const Particle pa{{}, a.entropy, a.weight, a.origin};
    const Particle pb{{}, b.entropy, b.weight, b.origin};
    if (particleLess(pb, pa) || particleLess(pa, pb)) {
      return particleLess(pb, pa);
    }
    return a.world.x() != b.world.x() ? a.world.x() < b.world.x() : a.world.y() < b.world.y();
  };
  if (params_.useFove) {
    // 6.3.4: "the best gaze point is obtained by choosing the candidate with the highest mean
    // of FOVE"; equal FOVE falls back to the particle order.
    std::sort(out.begin(), out.end(), [&](const GazeCandidate& a, const GazeCandidate& b) {
      if (a.fove != b.fove) {
        return a.fove > b.fove;
      }
      return particleOrder(a, b);
    });
  } else {
    std::sort(out.begin(), out.end(), particleOrder);
  }
}

const GazeDecision& ActiveGazeControl::update(const GazeInput& in) {
  GazeDecision& d = decision_;
  d.error.clear();
  d.newTarget = false;
  d.mapBuilt = false;
  d.requested = requested_;
  if (refuseNonFinite(in)) {
    return d;
  }
  d.time = in.time;
  syncParameters();
  HeadBehavior behavior = chooseBehavior(in);
  const bool active = behavior == HeadBehavior::ActiveGaze;
  // 6.30/6.31 are relative to the current head state: its focus is the image centre's ground
  // point (clipped at the camera's range when the head looks above the horizon).
  const grid::PanTilt headAngles{in.head.pan, in.head.tilt};
  const Eigen::Vector2d focus = camera_.groundPointClipped(headAngles, 0.0, 0.0);
  d.space = SearchSpace(SearchLimits::from(params_), in.robot.pose, focus, &body_);
  // Decided before the map is built, so that the old target's inhibition mark is in the map the
  // new choice is made on.
  const bool due = active && targetDue(in);
  updateInhibition(in.time, due);
  buildEntropyMap(in);
  if (active) {
    if (due) {
      switchTarget(in.time);
    }
    behavior = resolveActiveGaze(in);
  } else {
    d.target = resolveTarget(behaviors_.run(behavior, headContext(in), requestedPoint_), camera_,
                             in.robot.pose);
  }
  d.behavior = behavior;
  lastBehavior_ = behavior;
  return d;
}

bool ActiveGazeControl::refuseNonFinite(const GazeInput& in) {
  const grid::HeadState& head = in.head;
  if (std::isfinite(in.time) && in.robot.pose.isFinite() && std::isfinite(head.pan) &&
      std::isfinite(head.tilt)) {
    return false;
  }
  GazeDecision& d = decision_;
  d.error = "gaze input refused: time, pose or head angles are not finite";
  d.behavior = HeadBehavior::Hold;
  d.candidates.clear();
  const grid::PanTilt hold = std::isfinite(head.pan) && std::isfinite(head.tilt)
                                 ? grid::PanTilt{head.pan, head.tilt}
                                 : grid::PanTilt{};
  d.target = resolveTarget(HeadCommand::headAngles(hold), camera_,
                           in.robot.pose.isFinite() ? in.robot.pose : grid::Pose2{});
  return true;
}

HeadBehavior ActiveGazeControl::chooseBehavior(const GazeInput& in) {
  const FallbackReason reason =
      fallback_.update(in.robot, in.ball, FallbackThresholds::from(params_));
  decision_.fallback = FallbackReason::None;
  if (requested_ == HeadBehavior::ActiveGaze && reason != FallbackReason::None) {
    decision_.fallback = reason;
    return FallbackRule::behaviorFor(reason);
  }
  if (followsBall(requested_) && fallback_.ballLost()) {
    // The fixed ball behaviours of 4.4 switch to a search too when the ball model's validity
    // is gone ("the behavior control will change its state, so another camera head moving is
    // used"): looking at a stale estimate never finds the ball again.
    decision_.fallback = FallbackReason::BallLost;
    return HeadBehavior::LookForBall;
  }
  return requested_;
}

bool ActiveGazeControl::targetDue(const GazeInput& in) {
  if (!hasTarget_ || lastBehavior_ != HeadBehavior::ActiveGaze) {
    return true;
  }
  const grid::PanTilt wanted = camera_.lookAt(decision_.space.robotTworld() * target_);
  if (headReached(in.head, wanted, params_.targetReachedAngle) && !reachedSince_) {
    reachedSince_ = in.time;
  }
  return (reachedSince_ && in.time - *reachedSince_ >= params_.targetDwellTime) ||
         in.time - targetSince_ >= params_.targetTimeout;
}

void ActiveGazeControl::updateInhibition(double time, bool newTargetDue) {
  if (newTargetDue && hasTarget_ && params_.inhibitionOfReturn &&
      lastBehavior_ == HeadBehavior::ActiveGaze) {
    inhibition_.add(target_, time);
  }
  inhibition_.prune(time);
  if (!params_.inhibitionOfReturn) {
    inhibition_.clear();
  }
}

std::string ActiveGazeControl::mapInputProblem(const GazeInput& in) const {
  if (in.obstacles != nullptr && !map_.sameGeometry(*in.obstacles)) {
    return "gaze input refused: the ObstacleGridMap is " + std::to_string(in.obstacles->sizeX()) +
           " x " + std::to_string(in.obstacles->sizeY()) + " cells, expected " +
           std::to_string(map_.sizeX()) + " x " + std::to_string(map_.sizeY()) +
           " at the same resolution and placement";
  }
  if (!in.teamCoverage.empty() && in.teamCoverage.size() != map_.cellCount()) {
    return "gaze input refused: the team coverage has " + std::to_string(in.teamCoverage.size()) +
           " cells, the map " + std::to_string(map_.cellCount());
  }
  return {};
}

void ActiveGazeControl::buildEntropyMap(const GazeInput& in) {
  GazeDecision& d = decision_;
  d.candidates.clear();
  if (!params_.generateEntropyMap) {
    return;
  }
  d.error = mapInputProblem(in);
  if (!d.error.empty()) {
    return;
  }
  EntropySources sources;
  sources.obstacles = in.obstacles;
  sources.staticObjects = in.staticObjects;
  sources.dynamicObjects = in.dynamicObjects;
  sources.ball = &in.ball;
  sources.localizationReliability = in.robot.localizationReliability;
  sources.inhibition = params_.inhibitionOfReturn ? &inhibition_ : nullptr;
  sources.time = in.time;
  sources.teamCoverage = in.teamCoverage;
  map_.build(sources, EntropyMapOptions::from(params_), d.space, ParticleOptions::from(params_));
  d.mapBuilt = true;
  rankCandidates(in.robot.pose);
}

void ActiveGazeControl::switchTarget(double time) {
  GazeDecision& d = decision_;
  if (d.candidates.empty()) {
    return;
  }
  target_ = d.candidates.front().world;
  hasTarget_ = true;
  targetSince_ = time;
  reachedSince_.reset();
  ++d.targetCount;
  d.newTarget = true;
}

HeadBehavior ActiveGazeControl::resolveActiveGaze(const GazeInput& in) {
  GazeDecision& d = decision_;
  if (hasTarget_ && d.mapBuilt) {
    d.targetSince = targetSince_;
    d.target = resolveTarget(HeadCommand::worldPoint(target_), camera_, in.robot.pose);
    return HeadBehavior::ActiveGaze;
  }
  // No map (switched off or refused this frame): explore with the sweep rather than stare at a
  // target nothing can replace.
  d.target = resolveTarget(behaviors_.run(HeadBehavior::LookAround, headContext(in)), camera_,
                           in.robot.pose);
  return HeadBehavior::LookAround;
}

void ActiveGazeControl::restartClock() {
  inhibition_.clear();
  behaviors_.reset();
  fallback_.reset();
  hasTarget_ = false;
  targetSince_ = 0.0;
  reachedSince_.reset();
  lastBehavior_ = HeadBehavior::Hold;
  decision_ = GazeDecision{};
}

}  // namespace gaze
