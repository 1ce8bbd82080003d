// MappingStage: steps 1-4 and 6 of one robot's frame (DESIGN.md; thesis 6.1, 6.2, 6.2.1 and
// 8.1) without DDS. Percepts, pose estimate, ball and the teammates' shares go in; the
// ObstacleGridMap, the OccupancyGridMap (composed only when due), the share to send, the opponent
// tracks, the robot's DynamicMapObjectList and the GazeFeed come out. One team fusion per robot
// lives here; the GazeStage works from what this stage outputs.
//
// Evidence flows one way: opponents are found in the ObstacleGridMap with the teammates' shares
// drawn into a scratch copy, and their tracks are kept beside the DynamicMapObjectList, never in
// it, so that no opponent is ever drawn back into the evidence it was found in (the
// OccupancyGridMap is composed from the ObstacleGridMap and the DynamicMapObjectList only).
// Teammates are told apart by their shared poses, and tracks are missed in view on the own
// map's free cells (team::OpponentTracker).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "grid/parameter_table.hpp"
#include "grid/percepts.hpp"
#include "pipeline/gaze_feed.hpp"
#include "pipeline/pipeline_parameters.hpp"
#include "pipeline/stage_report.hpp"
#include "pipeline/time_base.hpp"
#include "team/bandwidth.hpp"
#include "team/kalman_filter.hpp"
#include "team/opponent_tracker.hpp"
#include "team/share_codec.hpp"
#include "team/team_ball.hpp"
#include "team/team_coverage.hpp"
#include "team/team_fusion.hpp"

namespace pipeline {

struct MappingInputs {
  // The frame's pose estimate; its time is the frame's.
  grid::RobotState robot;
  // The percepts of the same image, or null when there are none (fallen: no camera matrix, or a
  // best-effort sample lost): the frame then ages and composes only (6.2.1).
  const grid::CameraFrame* camera = nullptr;
  // The newest ball model, of this frame or older (it is then predicted to the frame, 8.1).
  std::optional<grid::BallModel> ball;
  // Teammates' shares that arrived since the last step, in arrival order. The transport has
  // checked who sent them (services/common/team_link.hpp); the stage decodes and fuses each at
  // the first frame later than its source time, so that when a share arrives within a frame
  // period does not change the maps (in one process and over DDS alike).
  std::span<const team::TeamShare> shares;
  // Teammates whose share writer is gone (their process died or stopped): what they sent ages
  // out, and their next share is fused again.
  std::span<const std::uint16_t> teammatesLost;
  // When the frame's pose estimate arrived, s of the receiver's steady clock (TimeBase); NaN in
  // one process, where the frame's own time stands in.
  double arrival = std::numeric_limits<double>::quiet_NaN();
};

struct MappingOutputs {
  grid::FrameResult frame;      // what became of the frame (Rejected: nothing below is new)
  bool clockRestarted = false;  // the time base went back: every map started afresh
  const grid::ObstacleGridMap* obstacleMap = nullptr;
  // Its cell values (row-major, x fastest): what the gaze is given and gridgaze/obstacle_map
  // carries.
  std::span<const float> obstacleValues;
  // Composed in this step because it was due (occupancy rate), else null.
  const grid::OccupancyGridMap* occupancyMap = nullptr;
  // The own ObstacleGridMap, down-sampled and compressed, to send to the teammates now; null
  // when none is due (bandwidth plan) or sharing is off.
  const team::TeamShare* share = nullptr;
  const GazeFeed* gaze = nullptr;
  // Refused inputs of this step.
  std::span<const Rejection> rejections;
};

class MappingStage {
 public:
  MappingStage(const MappingStageParameters& parameters, RobotIdentity identity);
  MappingStage(const MappingStage&) = delete;
  MappingStage& operator=(const MappingStage&) = delete;

  MappingOutputs step(const MappingInputs& inputs);

  // Live parameters: table 6.1 and, with sharing, team.yaml's keys; names do not overlap. A
  // change takes effect at the next step.
  std::vector<grid::ParameterTable*> parameterTables();

  // The OccupancyGridMap composed now from the current ObstacleGridMap and objects (6.2), for a
  // consumer that samples it at other times than the stage publishes it (evaluation, tests).
  const grid::OccupancyGridMap& composeOccupancyMap();

  const grid::ObstacleGridMap& obstacleMap() const { return modeling_.obstacleMap(); }
  const grid::OccupancyGridMap& occupancyMap() const { return modeling_.occupancyMap(); }
  // Ball, teammates and their shared grids: what the OccupancyGridMap is composed from.
  const grid::DynamicMapObjectList& dynamicObjects() const { return modeling_.dynamicObjects(); }
  const grid::StaticMapObjectList& staticObjects() const { return modeling_.staticObjects(); }
  // Confirmed opponent tracks as map objects (kept apart from the DynamicMapObjectList).
  const grid::DynamicMapObjectList& opponents() const { return opponentObjects_; }
  const team::OpponentTracker* opponentTracker() const {
    return opponents_ ? &*opponents_ : nullptr;
  }
  const team::TeamFusion* fusion() const { return fusion_ ? fusion_.get() : nullptr; }
  // The teammates' balls and the team ball of the last step (team_ball.hpp); null without
  // sharing.
  const team::TeamBall* teamBall() const { return teamBall_ ? &*teamBall_ : nullptr; }
  const team::TeamBall::Result& teamBallResult() const { return teamBallResult_; }
  const grid::ObstacleMapModeling& modeling() const { return modeling_; }
  const MappingStageParameters& parameters() const { return params_; }
  const RobotIdentity& identity() const { return id_; }

  // Counters for the service's status; `occupied_cells` is counted when asked.
  std::vector<Statistic> statistics() const;
  int teammatesAlive() const;
  std::uint64_t sharesSent() const { return sharesSent_; }
  std::uint64_t sharesFused() const;
  double shareBytesPerSecond(double now) const;

 private:
  void restartClock(double now);
  void takeTeamEvents(const MappingInputs& inputs, double now);
  void fuse(const team::TeamShare& share, double now);
  void takeBall(const std::optional<grid::BallModel>& ball);
  void applyTeamParameters();
  void shareOwnMap(const grid::RobotState& robot);
  void trackOpponents(const grid::RobotState& robot);
  void refreshCoverage(double now);
  void fillGazeFeed(const MappingInputs& inputs, double now);
  void useTeamBall(double now);
  team::FusionSettings fusionSettings() const;

  MappingStageParameters params_;
  RobotIdentity id_;
  grid::ObstacleMapModeling modeling_;
  grid::ParameterTable teamTable_;
  Rejections rejections_;

  // Team (8.1): present only when sharing with the team.
  team::TeamParameters appliedTeam_;  // what the team parts below were built with
  team::FusionSettings appliedFusion_;
  std::unique_ptr<team::TeamFusion> fusion_;
  std::unique_ptr<team::ShareEncoder> encoder_;
  std::optional<team::BandwidthController> bandwidth_;
  std::optional<team::OpponentTracker> opponents_;
  std::optional<team::TeamCoverage> coverage_;
  std::optional<double> coverageTime_;     // when the coverage was last computed
  std::map<std::uint16_t, bool> present_;  // teammate → its share writer is there
  std::vector<team::TeamShare> held_;      // arrived, stamped at or after the current frame
  std::optional<team::TeamShare> share_;   // of this step
  std::uint64_t sharesSent_ = 0;
  std::size_t lastShareBytes_ = 0;
  int lastShareFactor_ = 0;
  std::uint64_t teammateLosses_ = 0;
  team::Explanations explanations_;
  grid::OccupancyGridMap opponentScratch_;  // ObstacleGridMap with the shares drawn in
  grid::DynamicMapObjectList opponentObjects_;
  int framesSinceTracking_ = 0;
  int opponentSeenSince_ = 0;  // UpdateIndex of the last tracking frame: cells seen since

  team::BallPredictor ballPredictor_;
  double lastBallTime_ = -1e300;
  bool haveBall_ = false;
  grid::BallModel lastBall_;
  std::uint64_t ballPredictions_ = 0;
  std::optional<team::TeamBall> teamBall_;  // with sharing
  team::TeamBall::Result teamBallResult_;
  std::uint64_t teamBallFrames_ = 0;  // frames whose feed carried the team ball

  grid::HeadState head_;
  GazeFeed feed_;
  std::vector<float> obstacleValues_;
  double lastTime_ = 0.0;
  TimeBase timeBase_{params_.clock};
  double lastOccupancy_ = -1e300;
  std::uint64_t clockRestarts_ = 0;
};

}  // namespace pipeline
