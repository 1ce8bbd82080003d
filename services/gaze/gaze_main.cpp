// gridgaze-gaze: one robot's gaze control (thesis 6.3) as a service.
//   subscribes  gridgaze/obstacle_map (the robot's mapper, every frame), gridgaze/robot_state,
//               gridgaze/ball, gridgaze/percepts (for the head angles read with the image),
//               gridgaze/param_request (live parameters)
//   publishes   gridgaze/gaze_command  every frame: the head target and the ranked candidates
//               gridgaze/status        once a second (service "gaze")
//               gridgaze/team_share   (every robot partition of the team) the teammates'
//                                     shares: their poses become teammate objects
//                                     (priority-teammodel), their grids the team coverage
//                                     that lowers the entropy of cells they see
// Each obstacle map triggers one decision: the EntropyGridMap is built from it and from the
// StaticMapObjectList (field) and DynamicMapObjectList (ball, teammates), and
// ActiveGazeControl chooses. A ball model older than the map (a lost best-effort sample) is
// predicted to the map's time by a constant-velocity Kalman filter (8.1), its covariance grown.
// Flags: --team-config PATH (default config/team.yaml), --mapping-config PATH (default
// config/mapping.yaml: the teammates' max-teammodel-age and teammate-diameter, table 6.1, read at
// start as the mapper reads them), --no-team (no teammates, no coverage).
#include <chrono>
#include <iostream>
#include <optional>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "gaze/active_gaze_control.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/yaml_parameters.hpp"
#include "service/intake.hpp"
#include "service/options.hpp"
#include "service/parameter_service.hpp"
#include "service/status.hpp"
#include "service/team_link.hpp"
#include "team/kalman_filter.hpp"
#include "team/team_coverage.hpp"

namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
// A map this much older than the last one means a new time base, not a late sample (s).
constexpr double kClockRestart = 1.0;

enum Tag : dds_attach_t { kStop, kMap, kState, kBall, kPercepts, kParams, kShares };

gridgaze_HeadBehavior toDdsBehavior(gaze::HeadBehavior behavior) {
  switch (behavior) {
    case gaze::HeadBehavior::ActiveGaze:
      return gridgaze_HEAD_ENTROPY_GAZE;
    case gaze::HeadBehavior::LookAtBall:
    case gaze::HeadBehavior::BallTracking:
    case gaze::HeadBehavior::LookInFrontOf:
      return gridgaze_HEAD_LOOK_AT_BALL;
    case gaze::HeadBehavior::LookForBall:
      return gridgaze_HEAD_SEARCH_BALL;
    case gaze::HeadBehavior::LookAround:
      return gridgaze_HEAD_RELOCALIZE;
    default:
      return gridgaze_HEAD_HOLD;
  }
}

class GazeService {
 public:
  GazeService(const gridgaze::service::ServiceOptions& options)
      : id_{options.team, options.robot},
        field_(),
        geometry_(field_.carpetGrid(0.05)),
        control_(geometry_, grid::CameraModel{}, gaze::GazeParameters{},
                 gaze::HeadBehaviorParameters{}, options.robot),
        staticObjects_(field_),
        obstacles_(geometry_),
        participant_({.domain = options.domain, .id = id_, .service = "gaze"}),
        maps_(gdds::makeReader<gdds::TopicId::ObstacleMap>(participant_)),
        states_(gdds::makeReader<gdds::TopicId::RobotState>(participant_)),
        balls_(gdds::makeReader<gdds::TopicId::Ball>(participant_)),
        percepts_(gdds::makeReader<gdds::TopicId::Percepts>(participant_)),
        commands_(gdds::makeWriter<gdds::TopicId::GazeCommand>(participant_)),
        status_(participant_, "gaze"),
        teamTable_(team::teamParameterTable(teamParameters_)),
        parameters_(participant_, "gaze", {&control_.parameterTable(), &teamTable_}, status_),
        stop_(participant_),
        waitset_(participant_) {
    if (!options.config.empty()) {
      grid::loadParameterFile(control_.parameterTable(),
                              gridgaze::service::configPath(options.config));
    }
    if (!options.has("no-team")) {
      grid::loadParameterFile(teamTable_, gridgaze::service::configPath(
                                              options.value("team-config").value_or("team.yaml")));
      gridgaze::service::loadMappingParameters(
          mappingParameters_,
          gridgaze::service::configPath(options.value("mapping-config").value_or("mapping.yaml")));
      receiver_.emplace(participant_, fusionSettings(), geometry_);
      coverage_.emplace(geometry_, teamParameters_.teamCoverageWeight);
      waitset_.attach(receiver_->condition(), kShares);
      teamTable_.onChange([this](const std::string&) {
        receiver_->reconfigure(fusionSettings(), dynamicObjects_);
        coverage_->setWeight(teamParameters_.teamCoverageWeight);
      });
    }
    ballPredictor_ = team::BallPredictor(teamParameters_.ballAccelerationStdDev);
    waitset_.attach(stop_.handle(), kStop);
    waitset_.attach(maps_.dataCondition(), kMap);
    waitset_.attach(states_.dataCondition(), kState);
    waitset_.attach(balls_.dataCondition(), kBall);
    waitset_.attach(percepts_.dataCondition(), kPercepts);
    waitset_.attach(parameters_.condition(), kParams);
  }

  gdds::GuardCondition& stop() { return stop_; }

  void run() {
    while (!stop_.triggered()) {
      for (const dds_attach_t tag : waitset_.wait(std::chrono::milliseconds(200))) {
        switch (tag) {
          case kMap:
            takeMaps();
            break;
          case kState:
            takeLatest(states_, robot_);
            break;
          case kBall:
            takeLatest(balls_, ball_);
            if (ball_ && ball_->validity > 0.0) {
              ballPredictor_.observe(ball_->time, ball_->position, ball_->covariance);
            }
            break;
          case kPercepts:
            takeHead();
            break;
          case kParams:
            parameters_.handle(lastTime_);
            break;
          case kShares:
            if (receiver_->take(lastTime_, dynamicObjects_, status_) > 0) {
              coverageTime_.reset();  // new grids: recompute the coverage at the next decision
            }
            break;
          default:
            break;
        }
      }
      status_.publishIfDue(Clock::now());
    }
    status_.publish();
  }

 private:
  template <class Reader, class Model>
  void takeLatest(Reader& reader, std::optional<Model>& latest) {
    gridgaze::service::takeValidated(
        reader, status_, [&latest](const auto& sample) { latest = gdds::fromDds(*sample); });
  }

  void takeHead() {
    gridgaze::service::takeValidated(
        percepts_, status_, [this](const auto& sample) { head_ = gdds::fromDds(*sample).head; });
  }

  void takeMaps() {
    // Only the newest map matters; older ones of a burst are dropped.
    std::optional<gdds::Sample<gridgaze_Grid>> newest;
    gridgaze::service::takeValidated(maps_, status_, [&](gdds::Sample<gridgaze_Grid>& sample) {
      if (!gdds::gridGeometry(*sample).sameGeometry(geometry_)) {
        status_.rejected("bad_dimensions", "obstacle map geometry differs from the carpet's");
        return;
      }
      newest = std::move(sample);
    });
    if (newest) {
      decide(**newest);
    }
  }

  void decide(const gridgaze_Grid& map) {
    if (!robot_) {
      return;  // no pose yet
    }
    const auto started = Clock::now();
    const std::vector<float> values = gdds::gridValues(map);
    auto cells = obstacles_.cells();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      cells[i].setValue(values[i]);
    }
    const double now = map.source_time;
    if (now + kClockRestart < lastTime_) {
      // A new time base (the perception process restarted): targets, inhibition marks and the
      // ball filter belong to the old clock.
      std::cerr << "gridgaze-gaze robot " << id_.robot << ": clock went back from " << lastTime_
                << " s to " << now << " s, gaze state restarted\n";
      control_.restartClock();
      ballPredictor_ = team::BallPredictor(teamParameters_.ballAccelerationStdDev);
      coverageTime_.reset();
      status_.setExtra("clock_restarts", ++clockRestarts_);
    }
    grid::BallModel ball = ball_.value_or(grid::BallModel{});
    if (ball_ && ball.time + 1e-6 < now && ballPredictor_.filter().initialised()) {
      const grid::BallModel predicted = ballPredictor_.ballModel(now);
      ball.position = predicted.position;
      ball.velocity = predicted.velocity;
      ball.covariance = predicted.covariance;
      status_.setExtra("ball_predictions", ++ballPredictions_);
    }
    if (receiver_) {
      receiver_->refresh(now, dynamicObjects_);
      // Weights fall with the shares' age: recomputed with each new share and every 100 ms.
      if (!coverageTime_ || now - *coverageTime_ >= 0.1 || now < *coverageTime_) {
        coverage_->update(receiver_->fusion(), now);
        coverageTime_ = now;
      }
    }
    dynamicObjects_.upsert(grid::makeGuid(grid::MapObjectKind::Ball, 0), ballObject(ball));
    gaze::GazeInput input;
    input.time = map.source_time;
    input.obstacles = &obstacles_;
    input.staticObjects = &staticObjects_;
    input.dynamicObjects = &dynamicObjects_;
    input.robot = *robot_;
    input.ball = ball;
    input.head = head_.value_or(grid::HeadState{});
    if (coverage_ && !receiver_->fusion().teammates().empty()) {
      input.teamCoverage = coverage_->factors();
    }
    const gaze::GazeDecision& decision = control_.update(input);
    if (!decision.error.empty()) {
      status_.rejected("gaze_input_refused", decision.error);
    }
    publish(decision, map.source_time);
    lastTime_ = map.source_time;
    status_.setSourceTime(map.source_time);
    status_.setExtra("targets_chosen", decision.targetCount);
    if (receiver_) {
      status_.setExtra("teammates_alive", static_cast<std::uint64_t>(receiver_->teammatesAlive()));
      status_.setExtra("shares_fused", receiver_->fusion().counters().accepted());
    }
    status_.cycle(std::chrono::duration<double>(Clock::now() - started).count());
  }

  // The gaze fuses only what it needs of the shares: the poses as teammate objects and the grids
  // for the coverage (the grids are not drawn: the gaze has no OccupancyGridMap).
  team::FusionSettings fusionSettings() const {
    return team::FusionSettings::from(teamParameters_, mappingParameters_, id_.team, id_.robot);
  }

  static grid::MapObject ballObject(const grid::BallModel& ball) {
    grid::MapObjectModel model;
    model.position = ball.position;
    model.size = Eigen::Vector2d(0.1, 0.1);  // KidSize ball, about 10 cm
    model.confidence = ball.validity;
    model.covariance = ball.covariance;
    model.time = ball.time;
    return {grid::MapObjectKind::Ball, "ball", model,
            std::make_shared<grid::MapObjectDrawingNone>(),
            std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()};
  }

  void publish(const gaze::GazeDecision& decision, double time) {
    gdds::Sample<gridgaze_GazeCommand> command;
    command->team = id_.team;
    command->robot = id_.robot;
    command->source_time = time;
    command->sequence_number = sequence_++;
    command->behavior = toDdsBehavior(decision.behavior);
    command->target = {decision.target.world.x(), decision.target.world.y()};
    command->pan = decision.target.angles.pan;
    command->tilt = decision.target.angles.tilt;
    const std::size_t n = std::min<std::size_t>(decision.candidates.size(), 64);
    auto candidates = gdds::resizeSequence(command->candidates, static_cast<std::uint32_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const gaze::GazeCandidate& c = decision.candidates[i];
      candidates[i].target = {c.world.x(), c.world.y()};
      candidates[i].pan = c.angles.pan;
      candidates[i].tilt = c.angles.tilt;
      candidates[i].entropy = c.entropy;
      candidates[i].weight = c.weight;
      candidates[i].fove = c.fove;
    }
    commands_.write(*command);
  }

  gdds::RobotId id_;
  grid::FieldGeometry field_;
  grid::GridMapBase geometry_;
  gaze::ActiveGazeControl control_;
  grid::StaticMapObjectList staticObjects_;
  grid::DynamicMapObjectList dynamicObjects_;
  grid::ObstacleGridMap obstacles_;
  gdds::Participant participant_;
  gdds::Reader<gridgaze_Grid> maps_;
  gdds::Reader<gridgaze_RobotState> states_;
  gdds::Reader<gridgaze_BallModel> balls_;
  gdds::Reader<gridgaze_Percepts> percepts_;
  gdds::Writer<gridgaze_GazeCommand> commands_;
  gridgaze::service::StatusReporter status_;
  team::TeamParameters teamParameters_;
  grid::ParameterTable teamTable_;
  // Only the teammate keys are used (fusionSettings); not live: they are the mapper's table.
  grid::MappingParameters mappingParameters_;
  gridgaze::service::ParameterService parameters_;
  gdds::GuardCondition stop_;
  gdds::WaitSet waitset_;
  std::optional<grid::RobotState> robot_;
  std::optional<grid::BallModel> ball_;
  std::optional<grid::HeadState> head_;
  std::optional<gridgaze::service::TeamShareReceiver> receiver_;
  std::optional<team::TeamCoverage> coverage_;
  std::optional<double> coverageTime_;
  team::BallPredictor ballPredictor_;
  std::uint64_t ballPredictions_ = 0;
  std::uint64_t clockRestarts_ = 0;
  std::uint32_t sequence_ = 0;
  double lastTime_ = 0.0;
};

int run(int argc, char** argv) {
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-gaze",
      {{"team-config", true, "team parameters (default config/team.yaml)"},
       {"mapping-config", true,
        "mapping parameters, for max-teammodel-age and teammate-diameter (default "
        "config/mapping.yaml)"},
       {"no-team", false, "no teammates' poses and no team coverage"}});
  gdds::blockStopSignals();
  GazeService service(options);
  gdds::StopOnSignal stopOnSignal(service.stop());
  std::cerr << "gridgaze-gaze: robot " << options.robot << " of team " << options.team
            << " running\n";
  service.run();
  std::cerr << "gridgaze-gaze: robot " << options.robot << " stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-gaze", argc, argv, run);
}
