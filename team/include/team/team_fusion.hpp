// Fusion of teammates' shares into the DynamicMapObjectList (thesis 8.1 with 6.1.3, 6.1.5, 6.2):
// each teammate's grid becomes a MapObject whose drawing Bayes-merges it into the
// OccupancyGridMap, and its pose a robot-sized object (figure 6.7c); both age out.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "grid/map_object.hpp"
#include "grid/mapping_parameters.hpp"
#include "team/share_codec.hpp"
#include "team/team_parameters.hpp"

namespace team {

// MapObjectDrawingGrid: draws a teammate's grid, already up-sampled to the receiver's map, with
// the Bayes merge of the dynamic list (2.10). Unknown share cells are skipped (IgnoreValue 0.5,
// 6.1.3: a Bayes update with 0.5 changes nothing, 2.15-2.18). The weight of a cell is
// ValueScaling · confidence (the share's age and its sender's reliability, set by TeamFusion)
// · (1 − c)^k with c = |2p − 1| the confidence of the receiver's own value p in that cell, so
// that the robot's own fine observation wins where it has one (share-own-evidence-exponent).
// A map of another geometry is not drawn into (0 cells).
class MapObjectDrawingGrid final : public grid::MapObjectDrawing {
 public:
  // From a dense grid of the map's geometry (row-major values, unknown = 0.5).
  MapObjectDrawingGrid(const grid::GridMapBase& geometry, std::vector<float> values,
                       int ownEvidenceExponent);
  // From the known cells only (upsampleKnown): ascending linear indices and their values.
  MapObjectDrawingGrid(const grid::GridMapBase& geometry, std::vector<std::uint32_t> indices,
                       std::vector<float> values, int ownEvidenceExponent);
  int draw(grid::OccupancyGridMap& map, const grid::MapObjectModel& model, grid::ListMerge merge,
           const grid::DrawOptions& options) const override;
  const char* name() const override { return "Grid"; }

  const grid::GridMapBase& geometry() const { return geometry_; }
  // The known (not unknown) cells only, as linear indices and values: unknown cells are skipped
  // once here rather than compared with IgnoreValue every frame.
  std::span<const std::uint32_t> knownIndices() const { return indices_; }
  std::span<const float> knownValues() const { return values_; }
  std::size_t knownCells() const { return indices_.size(); }

 private:
  grid::GridMapBase geometry_;
  std::vector<std::uint32_t> indices_;
  std::vector<float> values_;
  int exponent_;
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
  double minReliability = TeamParameters{}.shareMinReliability;
  int ownEvidenceExponent = TeamParameters{}.shareOwnEvidenceExponent;
  bool writeTeammatePoses = true;

  static FusionSettings from(const TeamParameters& team, const grid::MappingParameters& mapping,
                             std::uint16_t teamId, std::uint16_t robotId);
  bool operator==(const FusionSettings&) const = default;
};

// The outcome of one received share. `reason` None: the pose and the grid were fused;
// UnreliableSender: the pose was, the grid not; anything else: nothing changed.
struct FusionResult {
  RejectReason reason = RejectReason::None;
  std::string detail;
  bool ok() const { return reason == RejectReason::None; }
};

// Keeps one entry per teammate and writes its objects into a DynamicMapObjectList:
// - the share: MapObjectKind::TeamShare, GUID shareGuid(robot), MapObjectDrawingGrid, no
//   entropy (team-aware gaze uses TeamCoverage instead);
// - the pose: MapObjectKind::Teammate, GUID teammateGuid(robot), a circle of teammate-diameter,
//   the Gaussian entropy estimator (priority-teammodel applies by kind). The GUID is the one
//   grid::ObstacleMapModeling::updateTeammate(robot, ...) uses, so both name the same object;
//   a mapper that feeds teammate poses from elsewhere sets writeTeammatePoses = false.
// Only the own team's shares are fused, so the robot id alone names a teammate.
// Both carry confidence = weight(age, reliability) = reliability · max(0, 1 − age/max-teammodel-
// age): the linear decay of 6.2's aging, so a share fades out instead of vanishing at once.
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

  // Draws only the teammates' grids (weights at `now`) into `map`, e.g. into a copy of the
  // ObstacleGridMap for the OpponentTracker, which must not see teammate or opponent objects.
  int drawSharesInto(grid::OccupancyGridMap& map, double now) const;

  struct TeammateView {
    std::uint16_t robot = 0;
    bool alive = true;
    bool hasPose = false;
    bool hasGrid = false;
    double poseTime = 0.0;
    double gridTime = 0.0;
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
  static grid::Guid shareGuid(std::uint16_t robot);
  static grid::Guid teammateGuid(std::uint16_t robot);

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
  void write(const Teammate& mate, double now, grid::DynamicMapObjectList& list) const;

  FusionSettings settings_;
  grid::GridMapBase map_;
  ShareDecoder decoder_;
  std::map<std::uint16_t, Teammate> mates_;
  RejectCounters counters_;
  std::shared_ptr<const grid::MapObjectDrawing> circle_;
  std::shared_ptr<const grid::EntropyEstimator> gaussian_;
  std::shared_ptr<const grid::EntropyEstimator> none_;
};

}  // namespace team
