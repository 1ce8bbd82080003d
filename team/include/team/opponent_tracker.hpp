// Opponent modelling (thesis 8.1: "A system for opponent modeling ... can be added"; 6.3.1:
// "Adding the world state of opponent team members is planned"; map objects of 6.1.5):
// obstacle clusters that neither the robot itself nor static objects explain, and that are not
// a teammate by Mahalanobis distance to its shared pose, are tracked by constant-velocity Kalman
// filters (global nearest-neighbour association in a χ² gate, M-of-N confirmation, deletion by
// misses in view and by age, merging) and become Opponent map objects for the gaze.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "grid/grid_map.hpp"
#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "team/kalman_filter.hpp"
#include "team/team_parameters.hpp"

namespace team {

// What explains occupied cells: discs (the robot itself) and the static objects. Rasterised
// into a mask of the map's geometry, so a frame's test is one look-up per cell. Teammates are
// told apart per detection (OpponentTracker::teammateOf), by their poses' uncertainty.
class Explanations {
 public:
  explicit Explanations(const grid::GridMapBase& map);

  void clear();
  // A robot at `centre`: cells within radius + margin are explained.
  void addDisc(const Eigen::Vector2d& centre, double radius);
  // Every object of the list that has a drawing, enlarged by `margin` on each side (goals,
  // poles of the StaticMapObjectList; line crossings draw nothing and explain nothing). With
  // `kinds`, only objects of those kinds: from the DynamicMapObjectList take Teammate only,
  // since a TeamShare's drawing would "explain" every obstacle a teammate saw.
  void addObjects(const grid::MapObjectList& list, double margin,
                  std::span<const grid::MapObjectKind> kinds = {});
  bool explained(std::size_t index) const { return mask_.cells()[index].getValue() > 0.75F; }
  const grid::OccupancyGridMap& mask() const { return mask_; }

 private:
  grid::OccupancyGridMap mask_;
};

// A cluster of unexplained occupied cells.
struct OpponentDetection {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // centroid (world)
  double area = 0.0;                                   // m²
  int cells = 0;
};

// Clusters of 8-connected cells above `minOccupancy` that `explanations` does not explain,
// with an area within [minArea, maxArea], sorted by position (x, then y) so that results are
// deterministic.
template <grid::GridCell Cell>
std::vector<OpponentDetection> findUnexplainedObstacles(const grid::GridMap<Cell>& map,
                                                        const Explanations& explanations,
                                                        double minOccupancy, double minArea,
                                                        double maxArea);

// A teammate's pose as its last share gave it: where a detection may be the teammate.
struct TeammatePosition {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double age = 0.0;  // s since the share's source time
};

// What the tracker needs of the frame besides the detections.
struct OpponentFrame {
  double time = 0.0;
  // The robot's own position: a detection's measurement noise grows with its distance from it.
  Eigen::Vector2d observer = Eigen::Vector2d::Zero();
  std::vector<TeammatePosition> teammates;
  // Whether the robot has just seen the area around a world point free (in view, nothing
  // there): a track predicted there and not detected has been missed in view. Empty: nothing is
  // in view (e.g. fallen).
  std::function<bool(const Eigen::Vector2d&)> seenFree;
};

// Optimal assignment of a square cost matrix (Hungarian method, O(n³)): for each row the column
// it is assigned, minimising the sum of the assigned costs. Costs must be finite.
std::vector<int> solveAssignment(const Eigen::MatrixXd& cost);

// Global nearest-neighbour association: the track-detection pairs (row, column of
// `squaredDistances`) that minimise the sum of the squared Mahalanobis distances of the
// associated pairs plus `gate` for each track and each detection left alone, with no pair
// beyond `gate`. Sorted by track.
std::vector<std::pair<int, int>> associate(const Eigen::MatrixXd& squaredDistances, double gate);

// The cells of `map` within `radius` of `point` were all updated after frame `sinceUpdateIndex`
// and are all free: the robot looked there and saw nothing (false outside the map).
template <grid::GridCell Cell>
bool seenFreeAround(const grid::GridMap<Cell>& map, const Eigen::Vector2d& point, double radius,
                    int sinceUpdateIndex);

// Counters of what the tracker did, since construction.
struct OpponentCounters {
  std::uint64_t detections = 0;          // detections given to the tracker
  std::uint64_t teammateDetections = 0;  // of them, told to be a teammate
  std::uint64_t rejectedDetections = 0;  // non-finite positions
  std::uint64_t tracksStarted = 0;
  std::uint64_t tracksConfirmed = 0;
  std::uint64_t deletedTentative = 0;  // could no longer reach N hits in M frames
  std::uint64_t deletedInView = 0;     // missed in view opponent-delete-misses times in a row
  std::uint64_t deletedByAge = 0;      // not detected for opponent-track-max-age
  std::uint64_t merged = 0;
};

// Tracks of opponents. Each update: predict every track to the frame's time; drop the
// detections that are a teammate; associate the rest by global nearest neighbour on squared
// Mahalanobis distances with S = P + R(d), R(d) = (σ0 + k·d)²·I at distance d from the robot,
// in the χ² gate; correct the associated tracks, count a miss in view for an unassociated track
// the robot has just seen free, start tentative tracks from unassociated detections; delete
// tentative tracks that can no longer be confirmed, confirmed ones missed in view
// opponent-delete-misses times in a row or not detected for opponent-track-max-age; merge
// tracks that converged. Confirmed tracks become map objects (MapObjectKind::Opponent, GUID
// from the track id) drawn as a Gaussian at the predicted position with covariance Σ_shape + P
// and the Gaussian EntropyEstimator with confidence predictionConfidence(P, R), so that their
// entropy grows while they are not seen.
class OpponentTracker {
 public:
  explicit OpponentTracker(const TeamParameters& parameters);

  struct Track {
    std::uint32_t id = 0;
    ConstantVelocityKalmanFilter filter;
    // Bit i set: detected in the i-th last tracking frame (bit 0 the latest).
    std::uint32_t history = 0;
    int frames = 0;  // tracking frames since the track started (counted up to 32)
    bool confirmed = false;
    int missesInView = 0;  // tracking frames in a row seen free and not detected
    double lastDetection = 0.0;
    Eigen::Matrix2d lastMeasurement = Eigen::Matrix2d::Identity();  // R of the last detection
  };
  // Detections within the last opponent-confirm-frames tracking frames.
  int hitsInWindow(const Track& track) const;
  bool confirmed(const Track& track) const { return track.confirmed; }

  // Detects in `map` and updates the tracks. Pass the map the opponents are to be found in: the
  // ObstacleGridMap, or a copy with the teammates' shares drawn in, but never one with the
  // opponents' own drawings (that would keep a track alive on its own picture).
  template <grid::GridCell Cell>
  void update(const grid::GridMap<Cell>& map, const Explanations& explanations,
              const OpponentFrame& frame) {
    updateWithDetections(findUnexplainedObstacles(map, explanations, params_.opponentMinOccupancy,
                                                  params_.opponentMinArea, params_.opponentMaxArea),
                         frame);
  }
  void updateWithDetections(const std::vector<OpponentDetection>& detections,
                            const OpponentFrame& frame);

  // R of a detection at `distance` from the robot: (σ0 + k·distance)²·I.
  Eigen::Matrix2d measurementCovariance(double distance) const;
  // The teammate a detection at `position` (covariance `r`) is, if any: the nearest by
  // Mahalanobis distance among the teammates whose pose is certain enough, within the gate.
  std::optional<std::size_t> teammateOf(const Eigen::Vector2d& position, const Eigen::Matrix2d& r,
                                        std::span<const TeammatePosition> teammates) const;
  // σ of a teammate pose `age` seconds old: sqrt(σt² + (v·age)²).
  double teammateStdDev(double age) const;

  // Upserts confirmed tracks predicted to `now` and removes objects of dropped tracks.
  void writeTo(grid::DynamicMapObjectList& list, double now);
  const std::vector<Track>& tracks() const { return tracks_; }
  const OpponentCounters& counters() const { return counters_; }
  static grid::Guid guid(std::uint32_t trackId);

 private:
  void mergeConverged();

  TeamParameters params_;
  std::vector<Track> tracks_;
  std::uint32_t nextId_ = 1;
  OpponentCounters counters_;
  std::set<grid::Guid> written_;
  std::shared_ptr<const grid::MapObjectDrawing> drawing_;
  std::shared_ptr<const grid::EntropyEstimator> estimator_;
};

// Connected components of a boolean mask (8-connectivity), each a list of linear indices.
std::vector<std::vector<std::size_t>> connectedComponents(const std::vector<std::uint8_t>& mask,
                                                          int sizeX, int sizeY);

template <grid::GridCell Cell>
std::vector<OpponentDetection> findUnexplainedObstacles(const grid::GridMap<Cell>& map,
                                                        const Explanations& explanations,
                                                        double minOccupancy, double minArea,
                                                        double maxArea) {
  std::vector<OpponentDetection> found;
  if (!map.sameGeometry(explanations.mask())) {
    return found;
  }
  const auto cells = map.cells();
  std::vector<std::uint8_t> mask(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    mask[i] = cells[i].getValue() > minOccupancy && !explanations.explained(i) ? 1 : 0;
  }
  const double cellArea = map.resolution() * map.resolution();
  for (const auto& component : connectedComponents(mask, map.sizeX(), map.sizeY())) {
    const double area = static_cast<double>(component.size()) * cellArea;
    if (area < minArea || area > maxArea) {
      continue;
    }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const std::size_t i : component) {
      const int x = static_cast<int>(i % static_cast<std::size_t>(map.sizeX()));
      const int y = static_cast<int>(i / static_cast<std::size_t>(map.sizeX()));
      sum += map.cellCentreToWorld({x, y});
    }
    found.push_back(
        {sum / static_cast<double>(component.size()), area, static_cast<int>(component.size())});
  }
  std::sort(found.begin(), found.end(), [](const OpponentDetection& a, const OpponentDetection& b) {
    return a.position.x() != b.position.x() ? a.position.x() < b.position.x()
                                            : a.position.y() < b.position.y();
  });
  return found;
}

template <grid::GridCell Cell>
bool seenFreeAround(const grid::GridMap<Cell>& map, const Eigen::Vector2d& point, double radius,
                    int sinceUpdateIndex) {
  if (!point.allFinite() || !(radius >= 0.0)) {
    return false;
  }
  const grid::CellIndex c = map.worldToCell(point);
  if (!map.contains(c)) {
    return false;
  }
  const int reach =
      static_cast<int>(std::min(std::ceil(radius / map.resolution()),
                                static_cast<double>(std::max(map.sizeX(), map.sizeY()))));
  for (int y = c.y() - reach; y <= c.y() + reach; ++y) {
    for (int x = c.x() - reach; x <= c.x() + reach; ++x) {
      if ((x != c.x() || y != c.y()) && (map.cellCentreToWorld({x, y}) - point).norm() > radius) {
        continue;
      }
      if (!map.contains(x, y)) {
        return false;
      }
      const Cell& cell = map.cell(x, y);
      if (cell.getUpdateIndex() <= sinceUpdateIndex || !cell.isFree()) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace team
