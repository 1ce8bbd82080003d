// gridgaze-mapper: one robot's mapping pipeline (thesis 6.1, 6.2) as a service.
//   subscribes  gridgaze/percepts, gridgaze/robot_state, gridgaze/ball   (own robot partition)
//               gridgaze/param_request                                  (live parameters)
//   publishes   gridgaze/obstacle_map   every frame, for the robot's gaze service (UINT8 cells)
//               gridgaze/occupancy_map  at occupancy-rate (default 2 Hz)
//               rt/team<T>/robot<R>/map the same map as nav_msgs/OccupancyGrid for ROS 2 tools
//               gridgaze/status         once a second (service "mapper")
//               gridgaze/team_share     its own ObstacleGridMap, down-sampled and compressed, at
//                                       the rate and factor the bandwidth budget allows (8.1)
//   and reads   gridgaze/team_share     of its teammates (their partitions), fused by the Bayes
//                                       MapMerger into its DynamicMapObjectList (team/)
// A frame is processed when its robot_state arrives (the world publishes percepts first); a
// robot_state without percepts of the same time (fallen, or percepts lost on a best-effort
// link) runs the pipeline without an image: aging and composition only (6.2.1).
// Opponents (8.1): every third frame the ObstacleGridMap with the teammates' shares drawn in is
// searched for occupied clusters that neither the robot, its teammates nor the static objects
// explain; the OpponentTracker's confirmed tracks become map objects (10 Hz is plenty for
// robots walking at 0.3 m/s and keeps the copy of the map off most frames).
// Flags: --occupancy-rate HZ, --team-config PATH (default config/team.yaml), --no-team (no
// sharing: a robot on its own, e.g. for comparisons).
#include <chrono>
#include <cmath>
#include <deque>
#include <iostream>
#include <optional>
#include <vector>

#include "dds/convert.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "grid/yaml_parameters.hpp"
#include "service/intake.hpp"
#include "service/options.hpp"
#include "service/parameter_service.hpp"
#include "service/status.hpp"
#include "service/team_link.hpp"
#include "team/opponent_tracker.hpp"

namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;
// A frame this much older than the last one means a new time base, not a late sample (s).
constexpr double kClockRestart = 1.0;

enum Tag : dds_attach_t { kStop, kPercepts, kState, kBall, kParams, kShares };

void copyValues(const grid::GridMapBase& geometry, const auto& cells, std::vector<float>& out) {
  out.resize(geometry.cellCount());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = cells[i].getValue();
  }
}

class MapperService {
 public:
  MapperService(const gridgaze::service::ServiceOptions& options)
      : id_{options.team, options.robot},
        participant_({.domain = options.domain, .id = id_, .service = "mapper"}),
        percepts_(gdds::makeReader<gdds::TopicId::Percepts>(participant_)),
        states_(gdds::makeReader<gdds::TopicId::RobotState>(participant_)),
        balls_(gdds::makeReader<gdds::TopicId::Ball>(participant_)),
        obstacleMapWriter_(gdds::makeWriter<gdds::TopicId::ObstacleMap>(participant_)),
        occupancyMapWriter_(gdds::makeWriter<gdds::TopicId::OccupancyMap>(participant_)),
        rosMapWriter_(gdds::makeWriter<gdds::TopicId::RosMap>(participant_)),
        status_(participant_, "mapper"),
        teamTable_(team::teamParameterTable(teamParameters_)),
        parameters_(participant_, "mapper", {&modeling_.parameterTable(), &teamTable_}, status_),
        stop_(participant_),
        waitset_(participant_),
        explanations_(modeling_.obstacleMap()),
        opponentMap_(modeling_.obstacleMap()) {
    if (!options.config.empty()) {
      grid::loadParameterFile(modeling_.parameterTable(),
                              gridgaze::service::configPath(options.config), "mapping");
    }
    if (!options.has("no-team")) {
      grid::loadParameterFile(teamTable_, gridgaze::service::configPath(
                                              options.value("team-config").value_or("team.yaml")));
      sender_.emplace(participant_, teamParameters_, modeling_.obstacleMap());
      receiver_.emplace(participant_, fusionSettings(), modeling_.obstacleMap());
      opponents_.emplace(teamParameters_);
      waitset_.attach(receiver_->condition(), kShares);
      // Live team parameters: sharing and fusion restart with the new values.
      teamTable_.onChange([this](const std::string&) { reconfigureTeam(); });
    }
    const double rate = options.number("occupancy-rate", 2.0);
    if (!(rate > 0.0) || rate > 30.0) {
      throw gridgaze::service::UsageError("--occupancy-rate must be in (0, 30] Hz");
    }
    occupancyPeriod_ = 1.0 / rate;
    waitset_.attach(stop_.handle(), kStop);
    waitset_.attach(percepts_.dataCondition(), kPercepts);
    waitset_.attach(states_.dataCondition(), kState);
    waitset_.attach(balls_.dataCondition(), kBall);
    waitset_.attach(parameters_.condition(), kParams);
  }

  gdds::GuardCondition& stop() { return stop_; }

  void run() {
    while (!stop_.triggered()) {
      for (const dds_attach_t tag : waitset_.wait(std::chrono::milliseconds(200))) {
        switch (tag) {
          case kPercepts:
            takePercepts();
            break;
          case kState:
            takeStates();
            break;
          case kBall:
            takeBalls();
            break;
          case kParams:
            parameters_.handle(lastTime_);
            break;
          case kShares:
            receiver_->take(lastTime_, modeling_.dynamicObjects(), status_);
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
  void takePercepts() {
    gridgaze::service::takeValidated(percepts_, status_, [this](const auto& sample) {
      pending_.push_back(gdds::fromDds(*sample));
      while (pending_.size() > 4) {
        pending_.pop_front();
        status_.rejected("percepts_unmatched", "no robot_state of the same time arrived");
      }
    });
  }

  void takeBalls() {
    gridgaze::service::takeValidated(balls_, status_, [this](const auto& sample) {
      if (!modeling_.updateBall(gdds::fromDds(*sample))) {
        status_.rejected("bad_ball_model");
      }
    });
  }

  void takeStates() {
    takePercepts();  // the frame's percepts were published before its state
    gridgaze::service::takeValidated(
        states_, status_, [this](const auto& sample) { process(gdds::fromDds(*sample)); });
  }

  void process(const grid::RobotState& state) {
    const auto started = Clock::now();
    if (state.time + kClockRestart < lastTime_) {
      restartClock(state.time);
    }
    std::optional<grid::CameraFrame> frame;
    while (!pending_.empty() && pending_.front().time <= state.time + 1e-9) {
      if (std::abs(pending_.front().time - state.time) < 1e-9) {
        frame = std::move(pending_.front());
      }
      pending_.pop_front();
    }
    if (receiver_ && std::isfinite(state.time)) {
      receiver_->refresh(state.time, modeling_.dynamicObjects());
    }
    const grid::FrameResult result =
        frame ? modeling_.update(*frame, state) : modeling_.update(state);
    if (result.status == grid::FrameStatus::Rejected) {
      status_.rejected("frame_rejected", result.rejection != nullptr ? result.rejection : "");
      return;
    }
    lastTime_ = state.time;
    status_.setSourceTime(state.time);
    publishObstacleMap(state.time);
    if (sender_) {
      shareAndTrack(state);
    }
    if (state.time - lastOccupancy_ >= occupancyPeriod_ - 1e-9) {
      lastOccupancy_ = state.time;
      publishOccupancyMap(state.time);
    }
    status_.cycle(std::chrono::duration<double>(Clock::now() - started).count());
  }

  // The robot's time base restarted (its perception process, here gridgaze-world, came back
  // with a new clock): every cell's age and every object's time belong to the old clock, and the
  // pipeline would refuse the new frames as going backwards. Start afresh; teammates' shares
  // fill the map again within a share period.
  void restartClock(double now) {
    std::cerr << "gridgaze-mapper robot " << id_.robot << ": clock went back from " << lastTime_
              << " s to " << now << " s, maps restarted\n";
    modeling_.reset();
    pending_.clear();
    lastOccupancy_ = -1e9;
    lastTime_ = now;
    framesSinceTracking_ = 0;
    if (sender_) {
      sender_->reconfigure(teamParameters_);  // the bandwidth plan's last share is in the past
      opponents_.emplace(teamParameters_);
    }
    status_.setExtra("clock_restarts", ++clockRestarts_);
  }

  team::FusionSettings fusionSettings() const {
    return team::FusionSettings::from(teamParameters_, modeling_.parameters(), id_.team, id_.robot);
  }

  void reconfigureTeam() {
    sender_->reconfigure(teamParameters_);
    receiver_->reconfigure(fusionSettings(), modeling_.dynamicObjects());
    opponents_.emplace(teamParameters_);
  }

  void shareAndTrack(const grid::RobotState& state) {
    team::ShareSender sender;
    sender.team = id_.team;
    sender.robot = id_.robot;
    sender.sourceTime = state.time;
    sender.pose = state.pose;
    sender.localizationReliability = state.localizationReliability;
    sender_->maybeSend(modeling_.obstacleMap(), sender);
    if (++framesSinceTracking_ >= 3) {
      framesSinceTracking_ = 0;
      trackOpponents(state);
    }
  }

  // Opponents are searched in the obstacle map with the teammates' shares, never in the
  // OccupancyGridMap, which holds the opponents' own drawings (a track would feed on itself).
  void trackOpponents(const grid::RobotState& state) {
    const double now = state.time;
    opponentMap_.copyValuesFrom(modeling_.obstacleMap());
    receiver_->fusion().drawSharesInto(opponentMap_, now);
    const double radius =
        0.5 * modeling_.parameters().teammateDiameter + teamParameters_.opponentExplainedMargin;
    explanations_.clear();
    explanations_.addDisc({state.pose.x, state.pose.y}, radius);
    for (const team::TeamFusion::TeammateView& mate : receiver_->fusion().teammates()) {
      if (mate.hasPose) {
        explanations_.addDisc({mate.pose.x, mate.pose.y}, radius);
      }
    }
    explanations_.addObjects(modeling_.staticObjects(), teamParameters_.opponentExplainedMargin);
    opponents_->update(opponentMap_, explanations_, now);
    opponents_->writeTo(modeling_.dynamicObjects(), now);
  }

  void publishObstacleMap(double time) {
    const grid::ObstacleGridMap& map = modeling_.obstacleMap();
    copyValues(map, map.cells(), values_);
    // UINT8: 16 kB instead of 64 kB a frame; the gaze's entropy changes by less than 1e-4 bit.
    obstacleMapWriter_.write(*gdds::toDds(gridgaze_GRID_OBSTACLE, map, values_, time, id_,
                                          gridgaze_GRID_ENCODING_UINT8));
  }

  void publishOccupancyMap(double time) {
    const grid::OccupancyGridMap& map = modeling_.occupancyMap();
    copyValues(map, map.cells(), values_);
    occupancyMapWriter_.write(*gdds::toDds(gridgaze_GRID_OCCUPANCY, map, values_, time, id_));
    rosMapWriter_.write(*gdds::toRosMap(map, values_, time));
    std::uint64_t occupied = 0;
    for (const auto& c : modeling_.obstacleMap().cells()) {
      occupied += c.isOccupied() ? 1 : 0;
    }
    status_.setExtra("occupied_cells", occupied);
    status_.setExtra("frames_updated", modeling_.counters().updated);
    status_.setExtra("frames_suspended", modeling_.counters().suspendedFallen +
                                             modeling_.counters().suspendedPose +
                                             modeling_.counters().suspendedNoCamera);
    if (sender_) {
      status_.setExtra("share_bytes_per_second",
                       static_cast<std::uint64_t>(std::lround(sender_->bytesPerSecond(time))));
      status_.setExtra("share_bytes_last", sender_->lastShareBytes());
      status_.setExtra("share_factor", static_cast<std::uint64_t>(sender_->lastFactor()));
      status_.setExtra("shares_sent", sender_->sharesSent());
      status_.setExtra("shares_fused", receiver_->fusion().counters().accepted());
      status_.setExtra("teammates_alive", static_cast<std::uint64_t>(receiver_->teammatesAlive()));
      status_.setExtra("teammate_losses", receiver_->livelinessLosses());
      std::uint64_t confirmed = 0;
      for (const auto& track : opponents_->tracks()) {
        confirmed += opponents_->confirmed(track) ? 1 : 0;
      }
      status_.setExtra("opponent_tracks", confirmed);
    }
  }

  gdds::RobotId id_;
  grid::ObstacleMapModeling modeling_;
  gdds::Participant participant_;
  gdds::Reader<gridgaze_Percepts> percepts_;
  gdds::Reader<gridgaze_RobotState> states_;
  gdds::Reader<gridgaze_BallModel> balls_;
  gdds::Writer<gridgaze_Grid> obstacleMapWriter_;
  gdds::Writer<gridgaze_Grid> occupancyMapWriter_;
  gdds::Writer<nav_msgs_msg_dds__OccupancyGrid_> rosMapWriter_;
  gridgaze::service::StatusReporter status_;
  team::TeamParameters teamParameters_;
  grid::ParameterTable teamTable_;
  gridgaze::service::ParameterService parameters_;
  gdds::GuardCondition stop_;
  gdds::WaitSet waitset_;
  std::optional<gridgaze::service::TeamShareSender> sender_;
  std::optional<gridgaze::service::TeamShareReceiver> receiver_;
  std::optional<team::OpponentTracker> opponents_;
  team::Explanations explanations_;
  grid::OccupancyGridMap opponentMap_;
  int framesSinceTracking_ = 0;
  std::uint64_t clockRestarts_ = 0;
  std::deque<grid::CameraFrame> pending_;
  std::vector<float> values_;
  double occupancyPeriod_ = 0.5;
  double lastOccupancy_ = -1e9;
  double lastTime_ = 0.0;
};

int run(int argc, char** argv) {
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-mapper",
      {{"occupancy-rate", true, "OccupancyGridMap publication rate in Hz (default 2)"},
       {"team-config", true, "team sharing parameters (default config/team.yaml)"},
       {"no-team", false, "do not share maps with teammates nor fuse theirs"}});
  gdds::blockStopSignals();
  MapperService service(options);
  gdds::StopOnSignal stopOnSignal(service.stop());
  std::cerr << "gridgaze-mapper: robot " << options.robot << " of team " << options.team
            << " running\n";
  service.run();
  std::cerr << "gridgaze-mapper: robot " << options.robot << " stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-mapper", argc, argv, run);
}
