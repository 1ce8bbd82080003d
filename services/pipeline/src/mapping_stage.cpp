#include "pipeline/mapping_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pipeline {
namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
// Shares waiting for the frame after their source time: a frame's worth from a dozen teammates.
constexpr std::size_t kMaxHeldShares = 16;

team::ShareEncoding shareEncoding(const team::TeamParameters& p) {
  return p.shareFineQuantisation ? team::ShareEncoding::Uint8Zstd
                                 : team::ShareEncoding::Levels11Zstd;
}

}  // namespace

MappingStage::MappingStage(const MappingStageParameters& parameters, RobotIdentity identity)
    : params_(parameters),
      id_(identity),
      modeling_(grid::FieldGeometry(parameters.field), grid::CameraModel(parameters.camera),
                parameters.mapping),
      teamTable_(team::teamParameterTable(params_.team)),
      explanations_(modeling_.obstacleMap()),
      opponentScratch_(modeling_.obstacleMap()),
      ballPredictor_(parameters.team.ballAccelerationStdDev) {
  // The OccupancyGridMap is composed when it is due (occupancy rate) or asked for, not in every
  // frame: nothing downstream of the stage reads it at 30 Hz.
  modeling_.setComposeEachFrame(false);
  applyTeamParameters();
}

std::vector<grid::ParameterTable*> MappingStage::parameterTables() {
  std::vector<grid::ParameterTable*> tables{&modeling_.parameterTable()};
  if (params_.shareWithTeam) {
    tables.push_back(&teamTable_);
  }
  return tables;
}

MappingOutputs MappingStage::step(const MappingInputs& in) {
  rejections_.clear();
  share_.reset();
  MappingOutputs out;
  const double now = in.robot.time;
  const TimeBase::Judgement time = timeBase_.judge(now, in.arrival);
  if (time.verdict == TimeBase::Verdict::Refuse) {
    rejections_.add(std::string(time.reason), "frame at " + std::to_string(now) +
                                                  " s, the robot's time base at " +
                                                  std::to_string(lastTime_) + " s");
    out.frame.status = grid::FrameStatus::Rejected;
    out.frame.rejection = "its time does not belong to the robot's time base";
    out.obstacleMap = &modeling_.obstacleMap();
    out.rejections = rejections_.list();
    return out;
  }
  if (time.verdict == TimeBase::Verdict::Restart) {
    restartClock(now);
    timeBase_.accepted(now, in.arrival);
    out.clockRestarted = true;
  }
  applyTeamParameters();
  takeBall(in.ball);
  // Shares are fused at the frame's time, before the frame, so that this frame's composition,
  // opponent search and coverage already see them.
  const double fuseTime = std::isfinite(now) ? now : lastTime_;
  if (fusion_) {
    takeTeamEvents(in, fuseTime);
    fusion_->refresh(fuseTime, modeling_.dynamicObjects());
  }
  out.frame =
      in.camera != nullptr ? modeling_.update(*in.camera, in.robot) : modeling_.update(in.robot);
  out.obstacleMap = &modeling_.obstacleMap();
  if (out.frame.status == grid::FrameStatus::Rejected) {
    rejections_.add("frame_rejected", out.frame.rejection != nullptr ? out.frame.rejection : "");
    out.rejections = rejections_.list();
    return out;
  }
  lastTime_ = now;
  timeBase_.accepted(now, in.arrival);
  if (in.camera != nullptr) {
    head_ = in.camera->head;
  }
  if (fusion_) {
    shareOwnMap(in.robot);
    if (++framesSinceTracking_ >= params_.opponentTrackingInterval) {
      framesSinceTracking_ = 0;
      trackOpponents(in.robot);
    }
    refreshCoverage(now);
  }
  if (now - lastOccupancy_ >= 1.0 / params_.occupancyRate - 1e-9) {
    lastOccupancy_ = now;
    out.occupancyMap = &composeOccupancyMap();
  }
  fillGazeFeed(in, now);
  const auto cells = modeling_.obstacleMap().cells();
  obstacleValues_.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    obstacleValues_[i] = cells[i].getValue();
  }
  out.obstacleValues = obstacleValues_;
  out.share = share_ ? &*share_ : nullptr;
  out.gaze = &feed_;
  out.rejections = rejections_.list();
  return out;
}

const grid::OccupancyGridMap& MappingStage::composeOccupancyMap() {
  // generate-occupancy-map off: the OccupancyGridMap keeps its last content (table 6.1).
  if (modeling_.parameters().generateOccupancyMap) {
    modeling_.composeOccupancyMap();
  }
  return modeling_.occupancyMap();
}

// The robot's time base restarted (its perception process, here gridgaze-world, came back with a
// new clock): every cell's age, every object's and share's time, the ball filter and the
// bandwidth plan belong to the old clock. Start afresh; the teammates' next shares fill the map
// again within a share period.
void MappingStage::restartClock(double now) {
  modeling_.reset();
  fusion_.reset();  // applyTeamParameters rebuilds every team part
  held_.clear();
  ballPredictor_ = team::BallPredictor(params_.team.ballAccelerationStdDev);
  haveBall_ = false;
  lastBallTime_ = kNever;
  teamBall_.reset();
  teamBallResult_ = {};
  lastOccupancy_ = kNever;
  lastTime_ = now;
  ++clockRestarts_;
}

team::FusionSettings MappingStage::fusionSettings() const {
  return team::FusionSettings::from(params_.team, modeling_.parameters(), id_.team, id_.robot);
}

// Builds the team parts from the current team parameters, again when a live change (team.yaml's
// keys, or max-teammodel-age, teammate-diameter, map-resolution of table 6.1) altered what they
// were built with. Teammates then return with their next share; a teammate whose writer is gone
// stays marked so.
void MappingStage::applyTeamParameters() {
  if (!params_.shareWithTeam) {
    return;
  }
  const grid::ObstacleGridMap& map = modeling_.obstacleMap();
  const team::FusionSettings settings = fusionSettings();
  if (fusion_ && params_.team == appliedTeam_ && settings == appliedFusion_ &&
      fusion_->mapGeometry().sameGeometry(map)) {
    return;
  }
  if (fusion_) {
    for (const team::TeamFusion::TeammateView& mate : fusion_->teammates()) {
      fusion_->forget(mate.robot, modeling_.dynamicObjects());
    }
  }
  fusion_ = std::make_unique<team::TeamFusion>(settings, map);
  for (const auto& [robot, present] : present_) {
    if (!present) {
      fusion_->livelinessLost(robot);
    }
  }
  if (!encoder_ || shareEncoding(params_.team) != shareEncoding(appliedTeam_) ||
      params_.team.shareZstdLevel != appliedTeam_.shareZstdLevel) {
    encoder_ = std::make_unique<team::ShareEncoder>(shareEncoding(params_.team),
                                                    params_.team.shareZstdLevel);
  }
  bandwidth_.emplace(team::BandwidthSettings::from(params_.team), map);
  teamBall_.emplace(team::TeamBallSettings::from(params_.team, modeling_.parameters()));
  opponents_.emplace(params_.team);
  opponentObjects_.clear();
  framesSinceTracking_ = 0;
  opponentSeenSince_ = map.currentUpdateIndex();
  coverage_.emplace(map, team::TeamCoverage::Settings::from(params_.team));
  coverageTime_.reset();
  if (!explanations_.mask().sameGeometry(map)) {
    explanations_ = team::Explanations(map);
    opponentScratch_ = grid::OccupancyGridMap(map);
  }
  appliedTeam_ = params_.team;
  appliedFusion_ = settings;
}

void MappingStage::takeBall(const std::optional<grid::BallModel>& ball) {
  if (!ball || (haveBall_ && !(ball->time > lastBallTime_))) {
    return;  // nothing newer than what the stage has
  }
  if (!modeling_.updateBall(*ball)) {
    rejections_.add("bad_ball_model", "the ball model has non-finite numbers");
    return;
  }
  lastBall_ = *ball;
  lastBallTime_ = ball->time;
  haveBall_ = true;
  if (ball->validity > 0.0) {
    ballPredictor_.observe(ball->time, ball->position, ball->covariance);
  }
}

void MappingStage::takeTeamEvents(const MappingInputs& in, double now) {
  for (const std::uint16_t robot : in.teammatesLost) {
    if (robot == id_.robot) {
      continue;
    }
    bool& present = present_[robot];
    if (present) {
      ++teammateLosses_;
      fusion_->livelinessLost(robot);
      teamBall_->forget(robot);
    }
    present = false;
  }
  std::size_t waited = held_.size();  // held since an earlier frame: they wait no longer
  for (const team::TeamShare& share : in.shares) {
    if (share.robot == id_.robot && share.team == id_.team) {
      continue;  // the own share, seen because the robot reads its whole team
    }
    if (held_.size() >= kMaxHeldShares) {
      fuse(held_.front(), now);  // more than a frame's worth waiting: no reason to wait longer
      held_.erase(held_.begin());
      waited -= waited > 0 ? 1 : 0;
    }
    held_.push_back(share);
  }
  // A share stamped at or after this frame waits for the next frame, once: in one process, where
  // all clocks agree, a teammate that stepped before this robot in a tick would otherwise be
  // fused a frame earlier than one that stepped after it. The stamp is the sender's: a teammate
  // whose clock runs ahead (up to share-max-clock-offset) waits a frame each time, the same
  // for every share, so its ages in this robot's clock (the fusion's ClockOffsets) stay as they
  // are. One stamped further ahead than any clock may be goes to the fusion now, which refuses it.
  const double ahead = params_.team.shareMaxClockOffset + params_.team.shareMaxClockSkew;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < held_.size(); ++i) {
    const double t = held_[i].sourceTime;
    if (i >= waited && t >= now && t <= now + ahead) {
      if (kept != i) {
        held_[kept] = std::move(held_[i]);
      }
      ++kept;
    } else {
      fuse(held_[i], now);
    }
  }
  held_.resize(kept);
}

void MappingStage::fuse(const team::TeamShare& share, double now) {
  bool& present = present_[share.robot];
  if (!present) {
    fusion_->livelinessRegained(share.robot);  // a no-op for a teammate seen the first time
    present = true;
  }
  const team::FusionResult result = fusion_->receive(share, now, modeling_.dynamicObjects());
  if (result.ok() || result.reason == team::RejectReason::UnreliableSender) {
    coverageTime_.reset();  // a new grid or pose: the coverage is recomputed this frame
  }
  if (!result.ok()) {
    rejections_.add(std::string("team_share_") + team::toString(result.reason), result.detail);
    return;
  }
  // The share passed the decoder's checks (its ball among them) and the fusion's: its ball is
  // the teammate's newest.
  // In this robot's clock: the ball's age is judged as the share's is.
  teamBall_->receive(share.robot, share.ball, result.time, share.localizationReliability);
}

// The own ObstacleGridMap (never the OccupancyGridMap, which holds the teammates' shares and
// would echo them back) at the factor and rate the bandwidth plan allows (8.1).
void MappingStage::shareOwnMap(const grid::RobotState& robot) {
  const double now = robot.time;
  if (!bandwidth_->due(now)) {
    return;
  }
  const team::SharePlan plan = bandwidth_->plan();
  team::ShareSender sender;
  sender.team = id_.team;
  sender.robot = id_.robot;
  sender.sourceTime = now;
  sender.pose = robot.pose;
  sender.localizationReliability = robot.localizationReliability;
  // The own ball model as perceived, never the team ball: a teammate's ball must not come back.
  if (haveBall_) {
    sender.ball = lastBall_;
  }
  share_ = encoder_->encode(modeling_.obstacleMap(), plan.factor, sender);
  bandwidth_->recordSent(now, plan.factor, share_->wireSize());
  ++sharesSent_;
  lastShareBytes_ = share_->wireSize();
  lastShareFactor_ = plan.factor;
}

// Opponents (8.1) are clusters of occupied cells that neither the robot itself nor the static
// objects explain, in the ObstacleGridMap with the teammates' shares drawn into a scratch copy
// (never the OccupancyGridMap, and the tracks never go back into either), that the tracker does
// not tell to be a teammate by its shared pose. A track is missed in view where the robot's own
// map has seen free cells since the last tracking frame.
void MappingStage::trackOpponents(const grid::RobotState& robot) {
  const double now = robot.time;
  const grid::ObstacleGridMap& own = modeling_.obstacleMap();
  opponentScratch_.copyValuesFrom(own);
  fusion_->drawSharesInto(opponentScratch_, now);
  const double radius =
      0.5 * modeling_.parameters().teammateDiameter + params_.team.opponentExplainedMargin;
  explanations_.clear();
  explanations_.addDisc(robot.pose.position(), radius);
  explanations_.addObjects(modeling_.staticObjects(), params_.team.opponentExplainedMargin);
  team::OpponentFrame frame;
  frame.time = now;
  frame.observer = robot.pose.position();
  for (const team::TeamFusion::TeammateView& mate : fusion_->teammates()) {
    if (mate.hasPose) {
      frame.teammates.push_back({mate.pose.position(), now - mate.poseTime});
    }
  }
  const int since = opponentSeenSince_;
  const double freeRadius = 0.25 * params_.team.opponentDiameter;
  frame.seenFree = [&own, since, freeRadius](const Eigen::Vector2d& p) {
    return team::seenFreeAround(own, p, freeRadius, since);
  };
  opponents_->update(opponentScratch_, explanations_, frame);
  opponentSeenSince_ = own.currentUpdateIndex();
  opponents_->writeTo(opponentObjects_, now);
}

// The team's evidence as the gaze counts it (team::TeamCoverage: p_team per cell, 0.5 where no
// teammate knows or the own evidence has priority) follows the shares' age and the robot's
// position: recomputed with each new share and every coverage-refresh-interval (0.1 s, in which
// the robot walks 3 cm of its 1 m own-priority disc).
void MappingStage::refreshCoverage(double now) {
  if (!(params_.team.teamGazeWeight > 0.0) || !(params_.team.shareEvidenceFraction > 0.0) ||
      fusion_->teammates().empty()) {
    feed_.teamCoverage.clear();
    coverageTime_.reset();
    return;
  }
  if (!coverageTime_ || now - *coverageTime_ >= params_.coverageRefreshInterval ||
      now < *coverageTime_) {
    const grid::RobotState* robot = modeling_.lastRobotState();
    const Eigen::Vector2d position =
        robot != nullptr ? robot->pose.position()
                         : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    coverage_->update(*fusion_, now, position);
    coverageTime_ = now;
    const std::span<const float> values = coverage_->values();
    feed_.teamCoverage.assign(values.begin(), values.end());
  }
}

void MappingStage::fillGazeFeed(const MappingInputs& in, double now) {
  feed_.time = now;
  feed_.robot = in.robot;
  feed_.head = head_;
  feed_.ball = haveBall_ ? lastBall_ : grid::BallModel{};
  // A ball model older than the frame (a lost best-effort sample) is predicted to the frame by
  // the constant-velocity Kalman filter (8.1), its covariance grown.
  if (haveBall_ && lastBall_.time + 1e-6 < now && ballPredictor_.filter().initialised()) {
    const grid::BallModel predicted = ballPredictor_.ballModel(now);
    feed_.ball.position = predicted.position;
    feed_.ball.velocity = predicted.velocity;
    feed_.ball.covariance = predicted.covariance;
    ++ballPredictions_;
  }
  feed_.ballSource = BallSource::Own;
  if (teamBall_) {
    useTeamBall(now);
  }
  feed_.objects.clear();
  for (const grid::DynamicMapObjectList* list : {&modeling_.dynamicObjects(), &opponentObjects_}) {
    for (const auto& [guid, object] : list->objects()) {
      if (carriedToGaze(object.kind)) {
        feed_.objects.push_back({guid, object.model});
      }
    }
  }
  std::sort(feed_.objects.begin(), feed_.objects.end(),
            [](const MapObjectState& a, const MapObjectState& b) { return a.guid < b.guid; });
}

// The team ball (team_ball.hpp) replaces the own ball in the feed where the own one is invalid
// (validity below team-ball-own-min-validity) and the team ball is more valid; a valid own ball
// keeps priority, so that the robot's gaze keeps tracking the ball it sees itself.
void MappingStage::useTeamBall(double now) {
  const grid::BallModel own = feed_.ball;
  teamBallResult_ = teamBall_->fuse(now, haveBall_ ? &own : nullptr);
  const bool ownInvalid = !haveBall_ || !(own.validity >= teamBall_->settings().ownMinValidity);
  if (ownInvalid && teamBallResult_.valid && teamBallResult_.ball.validity > own.validity) {
    feed_.ball = teamBallResult_.ball;
    feed_.ballSource = BallSource::Team;
    ++teamBallFrames_;
  }
}

int MappingStage::teammatesAlive() const {
  return static_cast<int>(std::count_if(present_.begin(), present_.end(),
                                        [](const auto& entry) { return entry.second; }));
}

std::uint64_t MappingStage::sharesFused() const {
  return fusion_ ? fusion_->counters().accepted() : 0;
}

double MappingStage::shareBytesPerSecond(double now) const {
  return bandwidth_ ? bandwidth_->bytesPerSecond(now) : 0.0;
}

std::vector<Statistic> MappingStage::statistics() const {
  const grid::MappingCounters& c = modeling_.counters();
  std::uint64_t occupied = 0;
  for (const auto& cell : modeling_.obstacleMap().cells()) {
    occupied += cell.isOccupied() ? 1 : 0;
  }
  std::vector<Statistic> stats{
      {"occupied_cells", occupied},
      {"frames_updated", c.updated},
      {"frames_suspended", c.suspendedFallen + c.suspendedPose + c.suspendedNoCamera},
      {"clock_restarts", clockRestarts_},
      {"ball_predictions", ballPredictions_},
  };
  if (fusion_) {
    std::uint64_t confirmed = 0;
    for (const team::OpponentTracker::Track& track : opponents_->tracks()) {
      confirmed += opponents_->confirmed(track) ? 1 : 0;
    }
    stats.push_back({"share_bytes_per_second",
                     static_cast<std::uint64_t>(std::lround(shareBytesPerSecond(lastTime_)))});
    stats.push_back({"share_bytes_last", lastShareBytes_});
    stats.push_back({"share_factor", static_cast<std::uint64_t>(lastShareFactor_)});
    stats.push_back({"shares_sent", sharesSent_});
    stats.push_back({"shares_fused", sharesFused()});
    stats.push_back({"teammates_alive", static_cast<std::uint64_t>(teammatesAlive())});
    stats.push_back({"teammate_losses", teammateLosses_});
    stats.push_back({"opponent_tracks", confirmed});
    const team::OpponentCounters& o = opponents_->counters();
    stats.push_back({"opponent_teammate_detections", o.teammateDetections});
    stats.push_back({"opponent_deleted_in_view", o.deletedInView});
    stats.push_back({"opponent_deleted_by_age", o.deletedByAge});
    stats.push_back({"opponent_merged", o.merged});
    stats.push_back({"team_ball_frames", teamBallFrames_});
    stats.push_back({"team_balls_received", teamBall_->receivedBalls()});
    stats.push_back({"team_balls_fused", teamBall_->fusedBalls()});
    stats.push_back({"team_balls_outliers", teamBall_->rejectedBalls()});
  }
  return stats;
}

}  // namespace pipeline
