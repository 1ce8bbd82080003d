#include "pipeline/gaze_stage.hpp"

#include <cmath>
#include <string>

namespace pipeline {

GazeStage::GazeStage(const GazeStageParameters& parameters, RobotIdentity identity)
    : params_(parameters),
      id_(identity),
      gaze_(parameters.gaze),
      static_(grid::FieldGeometry(parameters.field)),
      noDrawing_(std::make_shared<grid::MapObjectDrawingNone>()),
      gaussian_(std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()) {
  gaze::addGazeParameters(table_, gaze_);
}

void GazeStage::request(gaze::HeadBehavior behavior, const std::optional<Eigen::Vector2d>& point) {
  requested_ = behavior;
  requestedPoint_ = point;
  if (control_) {
    control_->request(behavior, point);
  }
}

void GazeStage::ensureMap(const grid::GridMapBase& geometry) {
  if (obstacles_ && obstacles_->sameGeometry(geometry)) {
    return;
  }
  obstacles_.emplace(geometry);
  // The robot's number seeds the particles, so that teammates do not scatter alike.
  control_ = std::make_unique<gaze::ActiveGazeControl>(geometry, grid::CameraModel(params_.camera),
                                                       gaze_, params_.behaviours, id_.robot);
  control_->request(requested_, requestedPoint_);
}

// The dynamic objects the gaze weighs (6.3.1): the feed's teammates and opponents, each with the
// Gaussian entropy estimator; the gaze draws nothing, so they get no drawing.
void GazeStage::takeObjects(const GazeFeed& feed) {
  dynamic_.clear();
  for (const MapObjectState& object : feed.objects) {
    const grid::MapObjectKind kind = grid::guidKind(object.guid);
    if (carriedToGaze(kind)) {
      dynamic_.upsert(object.guid,
                      {kind, grid::toString(kind), object.model, noDrawing_, gaussian_});
    }
  }
}

GazeOutputs GazeStage::step(const GazeInputs& in) {
  rejections_.clear();
  GazeOutputs out;
  if (in.feed == nullptr || in.obstacles.size() != in.geometry.cellCount()) {
    rejections_.add("gaze_input_missing", "no feed, or obstacle values that do not fit the map");
    out.rejections = rejections_.list();
    return out;
  }
  const GazeFeed& feed = *in.feed;
  const TimeBase::Judgement time = timeBase_.judge(feed.time, in.arrival);
  if (time.verdict == TimeBase::Verdict::Refuse) {
    rejections_.add(std::string(time.reason), "gaze feed at " + std::to_string(feed.time) +
                                                  " s, the robot's time base at " +
                                                  std::to_string(lastTime_) + " s");
    out.rejections = rejections_.list();
    return out;
  }
  if (!feed.teamCoverage.empty() && feed.teamCoverage.size() != in.geometry.cellCount()) {
    rejections_.add("bad_team_coverage",
                    "team coverage of " + std::to_string(feed.teamCoverage.size()) +
                        " cells for an obstacle map of " + std::to_string(in.geometry.cellCount()));
    out.rejections = rejections_.list();
    return out;
  }
  ensureMap(in.geometry);
  auto cells = obstacles_->cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cells[i].setValue(in.obstacles[i]);
  }
  if (time.verdict == TimeBase::Verdict::Restart) {
    // A new time base (the perception process restarted): targets, inhibition marks and the
    // fallback rule's timers belong to the old clock.
    control_->restartClock();
    out.clockRestarted = true;
    ++clockRestarts_;
  }
  control_->parameters() = gaze_;
  takeObjects(feed);
  gaze::GazeInput input;
  input.time = feed.time;
  input.obstacles = &*obstacles_;
  input.staticObjects = &static_;
  input.dynamicObjects = &dynamic_;
  input.robot = feed.robot;
  input.ball = feed.ball;
  input.head = feed.head;
  input.teamCoverage = feed.teamCoverage;
  const gaze::GazeDecision& decision = control_->update(input);
  if (!decision.error.empty()) {
    rejections_.add("gaze_input_refused", decision.error);
  }
  lastTime_ = feed.time;
  timeBase_.accepted(feed.time, in.arrival);
  out.decision = &decision;
  out.head = decision.target.angles;
  out.rejections = rejections_.list();
  return out;
}

std::vector<Statistic> GazeStage::statistics() const {
  return {{"targets_chosen", control_ ? control_->decision().targetCount : 0},
          {"clock_restarts", clockRestarts_}};
}

}  // namespace pipeline
