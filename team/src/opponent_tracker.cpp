#include "team/opponent_tracker.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "grid/drawing_ellipse.hpp"
#include "grid/drawing_gaussian.hpp"

namespace team {

// --- Explanations ---------------------------------------------------------------------------

Explanations::Explanations(const grid::GridMapBase& map) : mask_(map) {}

void Explanations::clear() {
  mask_.reset();
}

void Explanations::addDisc(const Eigen::Vector2d& centre, double radius) {
  if (!centre.allFinite() || !(radius > 0.0)) {
    return;
  }
  grid::drawCircle(mask_, centre, radius, 1.0F, grid::MergeOverwrite{});
}

void Explanations::addObjects(const grid::MapObjectList& list, double margin,
                              std::span<const grid::MapObjectKind> kinds) {
  for (const auto& [guid, object] : list.objects()) {
    if (!object.drawing ||
        (!kinds.empty() && std::find(kinds.begin(), kinds.end(), object.kind) == kinds.end())) {
      continue;
    }
    grid::MapObjectModel grown = object.model;
    grown.size += Eigen::Vector2d::Constant(2.0 * margin);
    grown.confidence = 1.0;
    object.drawing->draw(mask_, grown, grid::ListMerge::Overwrite, {});
  }
}

// --- Clustering -----------------------------------------------------------------------------

std::vector<std::vector<std::size_t>> connectedComponents(const std::vector<std::uint8_t>& mask,
                                                          int sizeX, int sizeY) {
  std::vector<std::vector<std::size_t>> components;
  std::vector<std::uint8_t> seen(mask.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < mask.size(); ++start) {
    if (mask[start] == 0 || seen[start] != 0) {
      continue;
    }
    std::vector<std::size_t> component;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      component.push_back(i);
      const int x = static_cast<int>(i % static_cast<std::size_t>(sizeX));
      const int y = static_cast<int>(i / static_cast<std::size_t>(sizeX));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= sizeX || ny >= sizeY) {
            continue;
          }
          const std::size_t n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(sizeX) +
                                static_cast<std::size_t>(nx);
          if (mask[n] != 0 && seen[n] == 0) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
      }
    }
    std::sort(component.begin(), component.end());
    components.push_back(std::move(component));
  }
  return components;
}

// --- OpponentTracker ------------------------------------------------------------------------

OpponentTracker::OpponentTracker(const TeamParameters& parameters)
    : params_(parameters),
      drawing_(std::make_shared<grid::MapObjectDrawingGaussian>()),
      estimator_(std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()) {}

grid::Guid OpponentTracker::guid(std::uint32_t trackId) {
  return grid::makeGuid(grid::MapObjectKind::Opponent, trackId);
}

Eigen::Matrix2d OpponentTracker::measurementCovariance() const {
  const double s = params_.opponentMeasurementStdDev;
  return Eigen::Matrix2d::Identity() * s * s;
}

void OpponentTracker::updateWithDetections(const std::vector<OpponentDetection>& detections,
                                           double time) {
  for (Track& t : tracks_) {
    t.filter.predict(time);
  }
  // Greedy association: all pairs within the gate, closest first. For the handful of robots on
  // a KidSize field this is as good as the Hungarian method and easy to check by hand.
  struct Pair {
    double distance;
    std::size_t track;
    std::size_t detection;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const double distance = (tracks_[t].filter.state().head<2>() - detections[d].position).norm();
      if (distance <= params_.opponentGateDistance) {
        pairs.push_back({distance, t, d});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance != b.distance
               ? a.distance < b.distance
               : (a.track != b.track ? a.track < b.track : a.detection < b.detection);
  });
  std::vector<bool> trackUsed(tracks_.size(), false);
  std::vector<bool> detectionUsed(detections.size(), false);
  const Eigen::Matrix2d r = measurementCovariance();
  for (const Pair& p : pairs) {
    if (trackUsed[p.track] || detectionUsed[p.detection]) {
      continue;
    }
    trackUsed[p.track] = true;
    detectionUsed[p.detection] = true;
    Track& t = tracks_[p.track];
    t.filter.update(time, detections[p.detection].position, r);
    ++t.hits;
    t.lastDetection = time;
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (detectionUsed[d] || !detections[d].position.allFinite()) {
      continue;
    }
    Track t;
    t.id = nextId_++;
    t.filter = ConstantVelocityKalmanFilter(params_.opponentAccelerationStdDev);
    // A robot walks at most ~0.3 m/s: σv = 0.3 m/s for the unknown start velocity.
    t.filter.reset(time, detections[d].position, r, 0.3);
    t.hits = 1;
    t.lastDetection = time;
    tracks_.push_back(t);
  }
  std::erase_if(tracks_, [&](const Track& t) {
    return time - t.lastDetection > params_.opponentTrackMaxAge;
  });
}

void OpponentTracker::writeTo(grid::DynamicMapObjectList& list, double now) {
  std::set<grid::Guid> current;
  const Eigen::Matrix2d r = measurementCovariance();
  const double d = params_.opponentDiameter;
  // The footprint's covariance by 6.22-6.23 with (a, b) = (1/4, 1/4): σ = d/4, so the drawn
  // 95 % ellipse (2.45 σ) is about the body, not twice its size.
  const Eigen::Matrix2d shape = grid::covarianceFromShape(d, 0.25, 0.25, 0.0);
  for (const Track& t : tracks_) {
    if (!confirmed(t)) {
      continue;
    }
    const ConstantVelocityKalmanFilter::Prediction p = t.filter.predicted(now);
    grid::MapObjectModel model;
    model.position = p.position();
    model.size = Eigen::Vector2d::Constant(d);
    model.covariance = shape + p.positionCovariance();
    model.confidence = predictionConfidence(p.positionCovariance(), r);
    model.time = t.lastDetection;
    const grid::Guid g = guid(t.id);
    list.upsert(g, {grid::MapObjectKind::Opponent, "opponent-" + std::to_string(t.id), model,
                    drawing_, estimator_});
    current.insert(g);
  }
  for (const grid::Guid g : written_) {
    if (current.count(g) == 0) {
      list.remove(g);
    }
  }
  written_ = std::move(current);
}

}  // namespace team
