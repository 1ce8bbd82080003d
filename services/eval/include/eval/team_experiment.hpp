// One robot against a team sharing maps (thesis 8.1, beyond chapter 7): the perceiving robots of
// team 1 in a played scene each run the mapping pipeline and active gaze, and share their
// ObstacleGridMap at the rate the bandwidth budget allows (down-sampled, quantised, zstd);
// each fuses the others' shares into its DynamicMapObjectList. Sampled every 500 ms: what each
// robot's own map knows (one robot alone) against what its fused OccupancyGridMap knows and what
// the team observed together, the accuracy of both against the truth, and the bytes sent.
#pragma once

#include <cstdint>
#include <vector>

#include "eval/coverage.hpp"
#include "eval/opponent_score.hpp"
#include "gaze/gaze_parameters.hpp"
#include "grid/mapping_parameters.hpp"
#include "team/team_parameters.hpp"
#include "world/scenario.hpp"

namespace eval {

struct TeamOptions {
  double duration = 60.0;       // s
  double sampleInterval = 0.5;  // s
  std::uint64_t seed = 0;       // 0: the scenario's
  bool share = true;            // false: nobody sends (every robot alone)
  // Team-aware gaze as services/gaze runs it: the cell entropy is that of the cell fused with
  // the teammates' evidence (team::TeamCoverage, team-gaze-weight). false: team-gaze-weight 0,
  // each robot's gaze works from its own map and the teammates' poses only.
  bool teamAware = true;
  gaze::GazeParameters gaze;
  grid::MappingParameters mapping;  // of every robot's ObstacleMapModeling (table 6.1)
  team::TeamParameters team;        // of every robot's sharing and fusion (config/team.yaml)
};

// Per robot, means over the samples.
struct TeamRobotResult {
  int team = 1;
  int id = 1;
  Coverage own;                 // own ObstacleGridMap (7.4's measures) and ball validity
  double ownAccuracy = 0.0;     // of the own ObstacleGridMap's known field cells
  double fusedObserved = 0.0;   // field cells the fused OccupancyGridMap knows
  double fusedAccuracy = 0.0;   // of the fused OccupancyGridMap's known field cells
  double bytesPerSecond = 0.0;  // sent, over the whole run
  int sharesSent = 0;
  int sharesFused = 0;  // shares of teammates this robot fused
  // Why a robot's ball validity is what it is: the share of samples in which the true ball lay
  // within its camera's reach (closer than the camera's maximum distance and at a bearing from
  // its true heading within the neck's pan limit plus half the horizontal opening angle), and
  // the mean distance to the ball (m). Occlusion by other robots is not counted.
  double ballInReach = 0.0;
  double ballDistance = 0.0;
  // Confirmed opponent tracks, predicted to the sample, against the other team's robots.
  OpponentScore opponents;
  // The ball both ways (team::TeamBall): own is the robot's ball model (own.ballValidity), own or
  // team the ball its gaze is given (the team ball where the own one is invalid). Known: the
  // share of samples whose validity is at least the gaze's ball-lost-validity (below it the gaze
  // searches for the ball). teamBallShare: samples in which the gaze had the team ball; ballError
  // (m): mean distance of the gaze's ball from the true ball over the samples it was known.
  double ballValidityWithTeam = 0.0;
  double ballKnown = 0.0;
  double ballKnownWithTeam = 0.0;
  double teamBallShare = 0.0;
  double ballError = 0.0;
  int ballErrorSamples = 0;
  // The field known at the resolution it was observed in (issue 15). teammateBlocks: the share
  // of the field's share cells (share-downsampling-factor² map cells, 20 cm) in which the own
  // ObstacleGridMap observed no cell and the fused OccupancyGridMap knows one: the teammates'
  // contribution counted in the cells they sent. fusedUnobserved: the share of the field cells the
  // fused map knows that no robot of the team observed in its own map (5 cm): what counting a
  // received share cell as all its map cells adds to fusedObserved. Means over the samples.
  double teammateBlocks = 0.0;
  double fusedUnobserved = 0.0;
  MissedSummary missed;  // in the fused OccupancyGridMap (map_audit.hpp)
  FilterAudit filters;   // the own sensor model's refusals of true base points
};

struct TeamResult {
  std::vector<TeamRobotResult> robots;
  // Field cells at least one robot's own ObstacleGridMap has observed (mean over samples): the
  // team's field observed, at the 5 cm the robots observed it in.
  double unionObserved = 0.0;
  // The most unionObserved could be: field cells within reach of at least one robot's true
  // position (max-beam-length for free cells, max-obstacle-distance for occupied ones, whichever
  // is larger; mean over samples). Cells beyond it can only be known from an obstacle percept.
  double unionReachable = 0.0;
  int samples = 0;
};

// Accuracy (ownAccuracy, fusedAccuracy): a known field cell (p > 0.55 or p < 0.45) is right when
// an occupied cell lies within 0.1 m of an obstacle footprint of the truth (the Gaussians of
// 6.1.6 spread by about that), and a free cell's area is touched by no footprint; the share of
// known field cells that are right (1 when none is known).
TeamResult runTeam(const world::Scenario& scenario, const TeamOptions& options);

}  // namespace eval
