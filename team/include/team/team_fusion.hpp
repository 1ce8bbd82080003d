// Fusion of teammates' shares into the DynamicMapObjectList (thesis 8.1 with 6.1.3, 6.1.5, 6.2):
// the teammates' grids are summed, tempered, in log-odds into one MapObject (the team evidence)
// that the OccupancyGridMap composition adds to the own evidence; each teammate's pose becomes a
// robot-sized object (figure 6.7c); both age out.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "grid/map_object.hpp"
#include "grid/mapping_parameters.hpp"
#include "team/clock_offset.hpp"
#include "team/share_codec.hpp"
#include "team/team_parameters.hpp"

namespace team {

// Log-odds of a share cell, bounded: |l| ≤ logit(maxProbability), so that a teammate's 0 or 1
// (11 levels cannot tell 0 from "below 0.05") is strong evidence, never an absorbing certainty.
float boundedLogOdds(float p, float maxProbability);

// MapObjectDrawingGrid: one teammate's grid, already up-sampled to the receiver's map, kept as
// the log-odds l_t,i = logit(p_t,i) of its known cells (bounded by share-cell-max-probability).
// Unknown share cells are skipped (6.1.3: 0.5 carries no evidence, 2.15-2.18). TeamFusion sums
// these over teammates (MapObjectDrawingTeamEvidence); drawn on its own, a grid adds
// confidence · l_t,i to the cell's log-odds (2.13), i.e. the same fusion for a team of one.
// A map of another geometry is not drawn into (0 cells).
class MapObjectDrawingGrid final : public grid::MapObjectDrawing {
 public:
  // From a dense grid of the map's geometry (row-major values, unknown = 0.5).
  MapObjectDrawingGrid(const grid::GridMapBase& geometry, std::vector<float> values,
                       double maxProbability = TeamParameters{}.shareCellMaxProbability);
  // From the known cells only (upsampleKnown): ascending linear indices and their values.
  MapObjectDrawingGrid(const grid::GridMapBase& geometry, std::vector<std::uint32_t> indices,
                       std::vector<float> values,
                       double maxProbability = TeamParameters{}.shareCellMaxProbability);
  int draw(grid::OccupancyGridMap& map, const grid::MapObjectModel& model, grid::ListMerge merge,
           const grid::DrawOptions& options) const override;
  const char* name() const override { return "Grid"; }

  const grid::GridMapBase& geometry() const { return geometry_; }
  // The known (not unknown) cells only, as linear indices, values and bounded log-odds: unknown
  // cells are skipped once here rather than compared with IgnoreValue every frame.
  std::span<const std::uint32_t> knownIndices() const { return indices_; }
  std::span<const float> knownValues() const { return values_; }
  std::span<const float> knownLogOdds() const { return logOdds_; }
  std::size_t knownCells() const { return indices_.size(); }

 private:
  void computeLogOdds(double maxProbability);

  grid::GridMapBase geometry_;
  std::vector<std::uint32_t> indices_;
  std::vector<float> values_;
  std::vector<float> logOdds_;
};

// MapObjectDrawingTeamEvidence: the team's evidence L_i = clamp(Σ_t τ_t · l_t,i, ±L_max) per
// cell (TeamFusion::teamEvidence), drawn once per composition. Bayes (the dynamic list): the
// cell's log-odds become logit(p_own) + L_i (2.13), the own value bounded by the map's
// clampProbability so that no own 0 or 1 absorbs the team's evidence; overwrite (a static list):
// the cell becomes σ(L_i).
class MapObjectDrawingTeamEvidence final : public grid::MapObjectDrawing {
 public:
  MapObjectDrawingTeamEvidence(const grid::GridMapBase& geometry,
                               std::vector<std::uint32_t> indices, std::vector<float> logOdds);
  int draw(grid::OccupancyGridMap& map, const grid::MapObjectModel& model, grid::ListMerge merge,
           const grid::DrawOptions& options) const override;
  const char* name() const override { return "TeamEvidence"; }
  std::span<const std::uint32_t> indices() const { return indices_; }
  std::span<const float> logOdds() const { return logOdds_; }

 private:
  grid::GridMapBase geometry_;
  std::vector<std::uint32_t> indices_;
  std::vector<float> logOdds_;
};

// What the fusion needs to know: the robot's identity and the parameters of team.yaml and of
// table 6.1 (max-teammodel-age, teammate-diameter live in grid::MappingParameters).
// The defaults are those of the parameter structs, stated there once.
struct FusionSettings {
  std::uint16_t team = 0;
  std::uint16_t robot = 0;
  double maxTeammodelAge = grid::MappingParameters{}.maxTeammodelAge;    // s
  double teammateDiameter = grid::MappingParameters{}.teammateDiameter;  // m
  double maxClockSkew = TeamParameters{}.shareMaxClockSkew;              // s
  double maxClockOffset = TeamParameters{}.shareMaxClockOffset;          // s
  double clockWindow = TeamParameters{}.shareClockWindow;                // s
  int clockConfirmShares = TeamParameters{}.shareClockConfirmShares;
  double clockMinDelay = TeamParameters{}.shareMinDelay;  // s
  double minReliability = TeamParameters{}.shareMinReliability;
  double evidenceFraction = TeamParameters{}.shareEvidenceFraction;
  double cellMaxProbability = TeamParameters{}.shareCellMaxProbability;
  double teamMaxProbability = TeamParameters{}.teamEvidenceMaxProbability;
  bool writeTeammatePoses = true;

  static FusionSettings from(const TeamParameters& team, const grid::MappingParameters& mapping,
                             std::uint16_t teamId, std::uint16_t robotId);
  ClockOffsetSettings clock() const;
  bool operator==(const FusionSettings&) const = default;
};

// The outcome of one received share. `reason` None: the pose and the grid were fused;
// UnreliableSender: the pose was, the grid not; anything else: nothing changed.
struct FusionResult {
  RejectReason reason = RejectReason::None;
  std::string detail;
  // Of a share whose pose was fused: its time and age in the receiver's clock (ClockOffsets).
  double time = 0.0;  // s
  double age = 0.0;   // s
  bool ok() const { return reason == RejectReason::None; }
};

// Keeps one entry per teammate and writes into a DynamicMapObjectList:
// - the team evidence: MapObjectKind::TeamShare, GUID teamEvidenceGuid(), one
//   MapObjectDrawingTeamEvidence for all teammates, no entropy (team-aware gaze reads the same
//   sum through TeamCoverage). It is rebuilt by receive/fuse, forget and refresh.
// - each pose: MapObjectKind::Teammate, GUID teammateGuid(robot), a circle of teammate-diameter,
//   the Gaussian entropy estimator (priority-teammodel applies by kind), confidence
//   weight(age, reliability). The GUID is the one grid::ObstacleMapModeling::updateTeammate(robot,
//   ...) uses, so both name the same object; a mapper that feeds teammate poses from elsewhere
//   sets writeTeammatePoses = false.
// Only the own team's shares are fused, so the robot id alone names a teammate.
//
// The fusion (issue 16), per cell i of the receiver's map:
//   s_t = weight(age, reliability) = reliability · max(0, 1 − age/max-teammodel-age)
//   τ_t = f · s_t                        (f = share-evidence-fraction)
//   L_i = clamp(Σ_t τ_t · l_t,i, ±logit(team-evidence-max-probability))
//   fused cell: σ(logit(p_own,i) + L_i)
// τ_t says how much a teammate's evidence counts: a fresh share of a well-localized teammate
// holding log-odds l counts as f times the same log-odds held by the robot itself, fading
// linearly with the share's age (6.2's aging). The sum is over teammates before anything is
// clamped, so the cells do not depend on the order shares arrived or are visited in, and no
// value is absorbing: every l_t,i and L_i is bounded away from ±∞.
// Clocks: every share's age is judged in the receiver's clock (ClockOffsets, clock_offset.hpp:
// the sender's offset estimated from its shares' arrival); the teammate's pose and grid times
// are kept in the receiver's clock, and age, weights, refresh and the decoder's staleness follow.
// Replays: each sender's highest fused sequence number and source time (its own clock) are kept,
// also across forget(); a share with neither above them is refused (OutOfOrder). A share already
// fused has both at or below them, so it is never fused again; a sender that rebuilt its encoder
// (which counts from 0 again) is still heard with its newer shares. A sender whose liveliness was
// lost (a new writer, perhaps on a new clock), or whose shares confirmed a new clock base, starts
// afresh.
class TeamFusion {
 public:
  TeamFusion(const FusionSettings& settings, const grid::GridMapBase& map);

  // Decodes a received share and fuses it. A refused share changes nothing (not the list, not
  // the teammate's entry). `now` is the receiver's clock.
  FusionResult receive(const TeamShare& share, double now, grid::DynamicMapObjectList& list);
  // Fuses a share decoded elsewhere (same checks on order, liveliness and reliability).
  FusionResult fuse(const DecodedShare& share, double now, grid::DynamicMapObjectList& list);

  // DDS liveliness of a teammate's writer. Lost: its shares are refused from now on and what it
  // contributed ages out with max-teammodel-age (refresh removes it). Regained: its next share
  // is fused again.
  void livelinessLost(std::uint16_t robot);
  void livelinessRegained(std::uint16_t robot);
  // Removes a teammate's objects at once (e.g. when it leaves the game).
  bool forget(std::uint16_t robot, grid::DynamicMapObjectList& list);

  // Call once a frame before DynamicMapObjectList::drawInto: sets every object's confidence to
  // its weight at `now` and removes what is older than max-teammodel-age. Returns the number of
  // objects removed.
  int refresh(double now, grid::DynamicMapObjectList& list);

  // Draws only the team evidence (weights at `now`) into `map`, e.g. into a copy of the
  // ObstacleGridMap for the OpponentTracker, which must not see teammate or opponent objects.
  int drawSharesInto(grid::OccupancyGridMap& map, double now) const;
  // The team evidence L_i at `now` for every cell of the map (0 where no teammate knows), into
  // `out` (resized to the map's cells). Returns the number of cells some teammate knows.
  std::size_t teamEvidence(double now, std::vector<float>& out) const;

  struct TeammateView {
    std::uint16_t robot = 0;
    bool alive = true;
    bool hasPose = false;
    bool hasGrid = false;
    double poseTime = 0.0;        // s, receiver's clock
    double gridTime = 0.0;        // s, receiver's clock
    double poseSourceTime = 0.0;  // s, the sender's clock: what the order is judged on
    grid::Pose2 pose;
    double reliability = 0.0;      // of the newest share
    double gridReliability = 0.0;  // of the share the grid came from
  };
  std::vector<TeammateView> teammates() const;
  // Visits every teammate's up-sampled grid (receiver geometry) with its weight at `now`
  // (TeamCoverage, measurements).
  void forEachGrid(double now,
                   const std::function<void(const TeammateView&, float weight,
                                            const MapObjectDrawingGrid& grid)>& visit) const;

  double weight(double age, double reliability) const;
  // τ = share-evidence-fraction · weight(age, reliability): a teammate's log-odds' factor.
  double tempering(double age, double reliability) const;
  static grid::Guid teamEvidenceGuid();
  static grid::Guid teammateGuid(std::uint16_t robot);

  // The teammates' clock offsets as estimated (receiver minus sender).
  const ClockOffsets& clocks() const { return clocks_; }

  // Final outcome of every share passed to receive/fuse, once each, by reason.
  const RejectCounters& counters() const { return counters_; }
  const FusionSettings& settings() const { return settings_; }
  const grid::GridMapBase& mapGeometry() const { return map_; }

 private:
  struct Teammate {
    TeammateView view;
    std::shared_ptr<const MapObjectDrawingGrid> grid;
  };
  FusionResult done(RejectReason reason, std::string detail);
  FusionResult fuseJudged(const DecodedShare& share, double now, grid::DynamicMapObjectList& list,
                          const ClockOffsets::Judgement& clock);
  void write(const Teammate& mate, double now, grid::DynamicMapObjectList& list) const;
  void writeEvidence(double now, grid::DynamicMapObjectList& list);

  FusionSettings settings_;
  grid::GridMapBase map_;
  ShareDecoder decoder_;
  ClockOffsets clocks_;
  std::map<std::uint16_t, Teammate> mates_;
  // Per sender, the highest sequence number and source time fused; survives forget().
  struct Fused {
    std::uint32_t sequence = 0;
    double time = -std::numeric_limits<double>::infinity();
  };
  std::map<std::uint16_t, Fused> lastFused_;
  mutable std::vector<float> evidence_;  // scratch of teamEvidence, per cell
  double now_ = 0.0;  // of the last fuse or refresh: the time forget() rebuilds the sum at
  RejectCounters counters_;
  std::shared_ptr<const grid::MapObjectDrawing> circle_;
  std::shared_ptr<const grid::EntropyEstimator> gaussian_;
  std::shared_ptr<const grid::EntropyEstimator> none_;
};

}  // namespace team
