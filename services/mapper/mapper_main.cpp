// gridgaze-mapper: one robot's pipeline::MappingStage (thesis 6.1, 6.2, 8.1) as a service: take,
// convert, step, convert, write.
//   subscribes  gridgaze/percepts, gridgaze/ball, gridgaze/robot_state  (own robot partition; a
//               frame starts with its robot_state, sent after its percepts and ball)
//               gridgaze/team_share   of the teammates (gridgaze/team<T>/robot*)
//               gridgaze/param_request (live parameters: mapping.yaml's and team.yaml's keys)
//   publishes   gridgaze/team_share    the own ObstacleGridMap, when the bandwidth plan allows
//               gridgaze/gaze_feed     every frame, all the gaze needs: the obstacle map and the
//                                      stage's GazeFeed
//               gridgaze/obstacle_map  every frame, the same map for tools
//               gridgaze/occupancy_map and rt/team<T>/robot<R>/map (nav_msgs/OccupancyGrid) at
//                                      occupancy-rate
//               gridgaze/path and rt/team<T>/robot<R>/plan (nav_msgs/Path), with --plan-goal:
//                                      the PlanningStage's path on each composed OccupancyGridMap
//               rt/tf (tf2_msgs/TFMessage) every frame: map -> team<T>/robot<R>/base_link, the
//                                      pose estimate, so that RViz2 draws the robot on its map
//               gridgaze/status        once a second (service "mapper")
// Flags: --occupancy-rate HZ, --team-config PATH (default config/team.yaml), --no-team (a robot
// on its own), --map-encoding uint8-zstd|uint8|float32-zstd|float32 (obstacle map and team
// coverage to the gaze: uint8 is a quarter of the octets with an error <= 1/510, float32 the
// stage's values exactly; zstd-compressed, a frame's two samples cross a lossy link in a few
// fragments instead of two dozen), --lockstep (for a world run with --lockstep: reads the sensor
// topics reliably and waits for the teammates' acks of each share before the frame goes on, so
// that the services compute what one process chaining the stages computes, whatever the load),
// --plan-goal ball|x,y (plan to the own ball model or a field position, m; the mapper plans
// because it holds the OccupancyGridMap: no map crosses DDS for it), --planning-config PATH
// (default config/planning.yaml).
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

#include "dds/convert.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/path_convert.hpp"
#include "dds/writer.hpp"
#include "pipeline/mapping_stage.hpp"
#include "pipeline/planning_stage.hpp"
#include "service/frame_assembly.hpp"
#include "service/intake.hpp"
#include "service/service_host.hpp"
#include "service/team_link.hpp"

namespace {

namespace gdds = gridgaze::dds;
namespace service = gridgaze::service;

// How long a lockstep frame waits for the teammates' acknowledgement of its share: it only
// catches a teammate that is gone, as the world's --lockstep-timeout does.
constexpr std::chrono::seconds kLockstepAckTimeout{30};

class MapperEdge {
 public:
  MapperEdge(service::ServiceHost& host, pipeline::MappingStage& stage,
             gridgaze_GridEncoding encoding, bool lockstep, pipeline::PlanningStage* planning)
      : host_(host),
        stage_(stage),
        planning_(planning),
        encoding_(encoding),
        lockstep_(lockstep),
        sensors_(sensorOptions(lockstep)) {
    if (planning_ != nullptr) {
      pathWriter_.emplace(gdds::makeWriter<gdds::TopicId::Path>(host_.participant()));
      rosPlanWriter_.emplace(gdds::makeWriter<gdds::TopicId::RosPlan>(host_.participant()));
      pathOut_.emplace(host_, *pathWriter_);
      rosPlanOut_.emplace(host_, *rosPlanWriter_);
    }
    host.on(percepts_.dataCondition(), [this] { takePercepts(); });
    host.on(balls_.dataCondition(), [this] { takeBalls(); });
    host.on(states_.dataCondition(), [this] { takeStates(); });
    if (shares_) {
      host.on(shares_->condition(), [this] { shares_->take(intake_, host_.status()); });
    }
  }

  // The stage's counters, and how many teammates read the robot's share (their mappers).
  void reportStatus() {
    host_.report(stage_.statistics());
    if (planning_ != nullptr) {
      host_.report(planning_->statistics());
    }
    host_.status().setStat("share_readers_matched", shareWriter_.matchedReaders());
  }

 private:
  static gdds::ReaderOptions sensorOptions(bool lockstep) {
    gdds::ReaderOptions options;
    if (lockstep) {
      options.qos = gdds::QosPreset::LockstepSensorData;
    }
    return options;
  }

  void takePercepts() {
    service::takeValidated(percepts_, host_.status(), [this](const auto& sample) {
      if (!frames_.addPercepts(gdds::fromDds(*sample))) {
        host_.status().rejected("percepts_unmatched", "no robot_state of the same time arrived");
      }
    });
  }
  void takeBalls() {
    service::takeValidated(balls_, host_.status(),
                           [this](const auto& sample) { ball_ = gdds::fromDds(*sample); });
  }
  void takeStates() {
    takePercepts();  // a frame's percepts and ball were sent before its state
    takeBalls();
    if (shares_) {
      shares_->take(intake_, host_.status());
    }
    service::takeValidated(states_, host_.status(),
                           [this](const auto& sample) { step(gdds::fromDds(*sample)); });
  }

  void step(const grid::RobotState& robot) {
    const dds_time_t received = dds_time();  // the frame's state just taken (FrameTimes)
    const auto started = std::chrono::steady_clock::now();
    const std::optional<grid::CameraFrame> camera = frames_.takeFor(robot.time);
    const pipeline::MappingOutputs out =
        stage_.step({robot, camera ? &*camera : nullptr, ball_, intake_.shares, intake_.lost,
                     std::chrono::duration<double>(started.time_since_epoch()).count()});
    intake_.clear();
    host_.report(out.rejections);
    if (out.clockRestarted) {
      std::cerr << "gridgaze-mapper robot " << host_.id().robot << ": clock went back to "
                << robot.time << " s, maps restarted\n";
      frames_.clear();
    }
    if (out.frame.status == grid::FrameStatus::Rejected) {
      return;
    }
    host_.setSourceTime(robot.time);
    // The gaze waits for the feed, nothing else: it goes first, the rest after it. In lockstep the
    // teammates' next frame must find this frame's share (one process fuses it there), so the
    // feed, hence the command and the world's next frame, waits for their acks of the share: a
    // packet lost on a loaded machine is then repaired in time instead of a frame late.
    if (lockstep_) {
      sendShare(out);
    }
    auto map = gdds::toDds(gridgaze_GRID_OBSTACLE, *out.obstacleMap, out.obstacleValues, robot.time,
                           host_.id(), encoding_);
    auto feed = gdds::toDds(*out.gaze, *map, host_.id(), encoding_);
    feed->times.mapper_received = received;
    feed->times.mapper_sent = dds_time();
    feedOut_.send(std::move(feed));
    if (!lockstep_) {
      sendShare(out);
    }
    tfOut_.send(gdds::toRosTf(robot.pose, robot.time, host_.id()));
    obstacleMapOut_.send(std::move(map));
    if (out.occupancyMap != nullptr) {
      const auto cells = out.occupancyMap->cells();
      values_.resize(cells.size());
      for (std::size_t i = 0; i < cells.size(); ++i) {
        values_[i] = cells[i].getValue();
      }
      occupancyMapOut_.send(
          gdds::toDds(gridgaze_GRID_OCCUPANCY, *out.occupancyMap, values_, robot.time, host_.id()));
      rosMapOut_.send(gdds::toRosMap(*out.occupancyMap, values_, robot.time));
      plan(*out.occupancyMap, robot);
    }
    host_.status().cycle(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }

  void sendShare(const pipeline::MappingOutputs& out) {
    if (out.share != nullptr && shareOut_.send(service::toDds(*out.share)) && lockstep_ &&
        !shareWriter_.waitForAcks(kLockstepAckTimeout)) {
      host_.status().rejected("lockstep_share_unacknowledged",
                              "a teammate did not acknowledge the share in time");
    }
  }

  // The path on the map just composed; a failed plan is published too (no waypoints, its
  // status), so that a follower stops rather than walking an old path.
  void plan(const grid::OccupancyGridMap& map, const grid::RobotState& robot) {
    if (planning_ == nullptr) {
      return;
    }
    const pipeline::PlanningOutputs planned = planning_->step({&map, robot, ball_});
    host_.report(planned.rejections);
    if (planned.path == nullptr) {
      return;
    }
    const grid::PlannedPath& path = *planned.path;
    gdds::PathSummary summary;
    summary.status = static_cast<std::uint8_t>(path.status);
    summary.planner = static_cast<std::uint8_t>(planning_->parameters().planning.planner);
    summary.goal = path.waypoints.empty() ? Eigen::Vector2d::Zero() : path.waypoints.back();
    summary.length = path.length;
    summary.cost = std::isfinite(path.cost) ? path.cost : -1.0;
    pathOut_->send(gdds::toDdsPath(path.waypoints, summary, robot.time, host_.id()));
    rosPlanOut_->send(gdds::toRosPath(path.waypoints, robot.time));
  }

  service::ServiceHost& host_;
  pipeline::MappingStage& stage_;
  pipeline::PlanningStage* planning_;
  gridgaze_GridEncoding encoding_;
  bool lockstep_;
  gdds::ReaderOptions sensors_;
  gdds::Reader<gridgaze_Percepts> percepts_ =
      gdds::makeReader<gdds::TopicId::Percepts>(host_.participant(), sensors_);
  gdds::Reader<gridgaze_BallModel> balls_ =
      gdds::makeReader<gdds::TopicId::Ball>(host_.participant(), sensors_);
  gdds::Reader<gridgaze_RobotState> states_ =
      gdds::makeReader<gdds::TopicId::RobotState>(host_.participant(), sensors_);
  std::optional<service::TeamShareReader> shares_ =
      stage_.parameters().shareWithTeam
          ? std::optional<service::TeamShareReader>(std::in_place, host_.participant())
          : std::nullopt;
  gdds::Writer<gridgaze_TeamShare> shareWriter_ =
      gdds::makeWriter<gdds::TopicId::TeamShare>(host_.participant());
  gdds::Writer<gridgaze_GazeFeed> feedWriter_ =
      gdds::makeWriter<gdds::TopicId::GazeFeed>(host_.participant());
  gdds::Writer<gridgaze_Grid> obstacleMapWriter_ =
      gdds::makeWriter<gdds::TopicId::ObstacleMap>(host_.participant());
  gdds::Writer<gridgaze_Grid> occupancyMapWriter_ =
      gdds::makeWriter<gdds::TopicId::OccupancyMap>(host_.participant());
  gdds::Writer<nav_msgs_msg_dds__OccupancyGrid_> rosMapWriter_ =
      gdds::makeWriter<gdds::TopicId::RosMap>(host_.participant());
  // A write that fails is tried again at the next cycle (ServiceHost): no exception from DDS
  // ends the service.
  service::Outbox<gridgaze_TeamShare> shareOut_{host_, shareWriter_};
  service::Outbox<gridgaze_GazeFeed> feedOut_{host_, feedWriter_};
  service::Outbox<gridgaze_Grid> obstacleMapOut_{host_, obstacleMapWriter_};
  service::Outbox<gridgaze_Grid> occupancyMapOut_{host_, occupancyMapWriter_};
  service::Outbox<nav_msgs_msg_dds__OccupancyGrid_> rosMapOut_{host_, rosMapWriter_};
  gdds::Writer<tf2_msgs_msg_dds__TFMessage_> tfWriter_ =
      gdds::makeWriter<gdds::TopicId::RosTf>(host_.participant());
  service::Outbox<tf2_msgs_msg_dds__TFMessage_> tfOut_{host_, tfWriter_};
  // With --plan-goal only.
  std::optional<gdds::Writer<gridgaze_Path>> pathWriter_;
  std::optional<gdds::Writer<nav_msgs_msg_dds__Path_>> rosPlanWriter_;
  std::optional<service::Outbox<gridgaze_Path>> pathOut_;
  std::optional<service::Outbox<nav_msgs_msg_dds__Path_>> rosPlanOut_;
  service::FrameAssembly frames_;
  std::optional<grid::BallModel> ball_;
  service::TeamIntake intake_;
  std::vector<float> values_;
};

int run(int argc, char** argv) {
  const service::ServiceOptions options = service::parseServiceOptions(
      argc, argv, "gridgaze-mapper",
      {{"occupancy-rate", true, "OccupancyGridMap publication rate in Hz (default 2)"},
       {"team-config", true, "team sharing parameters (default config/team.yaml)"},
       {"no-team", false, "do not share maps with teammates nor fuse theirs"},
       {"map-encoding", true,
        "obstacle map and team coverage to the gaze: uint8-zstd (default), uint8, float32-zstd, "
        "float32"},
       {"lockstep", false, "read the sensor topics reliably (for gridgaze-world --lockstep)"},
       {"plan-goal", true,
        "plan a path to 'ball' or 'x,y' (m, world) on each composed OccupancyGridMap"},
       {"planning-config", true, "planning parameters (default config/planning.yaml)"}});
  const bool team = !options.has("no-team");
  pipeline::MappingStageParameters parameters = pipeline::loadMappingStageParameters(
      options.config.empty() ? "" : service::configPath(options.config),
      team ? service::configPath(options.value("team-config").value_or("team.yaml")) : "");
  parameters.shareWithTeam = team;
  // At most the camera's 30 Hz; at least one map a minute.
  parameters.occupancyRate =
      options.number("occupancy-rate", parameters.occupancyRate, 1.0 / 60.0, 30.0);
  const std::map<std::string, gridgaze_GridEncoding> encodings{
      {"uint8-zstd", gridgaze_GRID_ENCODING_UINT8_ZSTD},
      {"uint8", gridgaze_GRID_ENCODING_UINT8},
      {"float32-zstd", gridgaze_GRID_ENCODING_FLOAT32_ZSTD},
      {"float32", gridgaze_GRID_ENCODING_FLOAT32}};
  const auto encoding = encodings.find(options.value("map-encoding").value_or("uint8-zstd"));
  if (encoding == encodings.end()) {
    throw service::UsageError("--map-encoding must be uint8-zstd, uint8, float32-zstd or float32");
  }
  std::optional<pipeline::PlanningStage> planning;
  if (const auto goalText = options.value("plan-goal")) {
    std::string error;
    const auto goal = pipeline::parsePlanGoal(*goalText, &error);
    if (!goal) {
      throw service::UsageError("--plan-goal: " + error);
    }
    pipeline::PlanningStageParameters planningParameters = pipeline::loadPlanningStageParameters(
        service::configPath(options.value("planning-config").value_or("planning.yaml")));
    planningParameters.goal = *goal;
    planning.emplace(planningParameters);
  }
  pipeline::MappingStage stage(parameters, {options.team, options.robot});
  service::ServiceHost host(options, "mapper", {options.team, options.robot});
  std::vector<grid::ParameterTable*> tables = stage.parameterTables();
  if (planning) {
    tables.push_back(&planning->parameterTable());
  }
  host.serveParameters(tables);
  MapperEdge edge(host, stage, encoding->second, options.has("lockstep"),
                  planning ? &*planning : nullptr);
  host.beforeStatus([&] { edge.reportStatus(); });
  std::cerr << "gridgaze-mapper: robot " << options.robot << " of team " << options.team
            << " running\n";
  host.run();
  std::cerr << "gridgaze-mapper: robot " << options.robot << " stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-mapper", argc, argv, run);
}
