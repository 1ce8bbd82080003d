// Opponent modelling (thesis 8.1: "A system for opponent modeling ... can be added"; 6.3.1:
// "Adding the world state of opponent team members is planned"): obstacles that neither
// teammates, the robot itself nor static objects explain become opponents, tracked by a
// constant-velocity Kalman filter and written into the DynamicMapObjectList.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <memory>
#include <set>
#include <span>
#include <vector>

#include "grid/grid_map.hpp"
#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "team/kalman_filter.hpp"
#include "team/team_parameters.hpp"

namespace team {

// What explains occupied cells: discs (teammates, the robot itself) and the static objects.
// Rasterised into a mask of the map's geometry, so a frame's test is one look-up per cell.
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

// Tracks of opponents. Each update: predict every track to the frame's time, associate the
// detections greedily by distance (closest pair first, within opponent-gate-distance), correct
// the matched tracks, start tracks from unmatched detections, drop tracks not detected for
// opponent-track-max-age. Tracks detected opponent-confirm-hits times become map objects
// (MapObjectKind::Opponent, GUID from the track id) drawn as a Gaussian at the predicted
// position with covariance Σ_shape + P (so the drawing spreads as the prediction grows
// uncertain) and the Gaussian EntropyEstimator with confidence predictionConfidence(P, R).
class OpponentTracker {
 public:
  explicit OpponentTracker(const TeamParameters& parameters);

  struct Track {
    std::uint32_t id = 0;
    ConstantVelocityKalmanFilter filter;
    int hits = 0;
    double lastDetection = 0.0;
  };
  bool confirmed(const Track& track) const { return track.hits >= params_.opponentConfirmHits; }

  // Detects in `map` and updates the tracks. Pass the map the opponents are to be found in: the
  // ObstacleGridMap fused with the teammates' shares, but not with the opponents' own drawings
  // (that would keep a track alive on its own picture).
  template <grid::GridCell Cell>
  void update(const grid::GridMap<Cell>& map, const Explanations& explanations, double time) {
    updateWithDetections(findUnexplainedObstacles(map, explanations, params_.opponentMinOccupancy,
                                                  params_.opponentMinArea, params_.opponentMaxArea),
                         time);
  }
  void updateWithDetections(const std::vector<OpponentDetection>& detections, double time);

  // Upserts confirmed tracks predicted to `now` and removes objects of dropped tracks.
  void writeTo(grid::DynamicMapObjectList& list, double now);
  const std::vector<Track>& tracks() const { return tracks_; }
  static grid::Guid guid(std::uint32_t trackId);

 private:
  Eigen::Matrix2d measurementCovariance() const;

  TeamParameters params_;
  std::vector<Track> tracks_;
  std::uint32_t nextId_ = 1;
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

}  // namespace team
