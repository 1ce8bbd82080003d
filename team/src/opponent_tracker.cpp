#include "team/opponent_tracker.hpp"

#include <Eigen/LU>
#include <bit>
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

// --- Association ----------------------------------------------------------------------------

std::vector<int> solveAssignment(const Eigen::MatrixXd& cost) {
  // The Hungarian method with row and column potentials u, v (Kuhn-Munkres in the shortest
  // augmenting path form, 1-based with a virtual column 0): row i is added by growing a tree of
  // tight edges until a free column is reached, then the path is flipped.
  const int n = static_cast<int>(cost.rows());
  if (n == 0 || cost.cols() != n) {
    return {};
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n) + 1, 0.0);
  std::vector<double> v(static_cast<std::size_t>(n) + 1, 0.0);
  std::vector<int> rowOf(static_cast<std::size_t>(n) + 1, 0);  // column j → row (0: free)
  std::vector<int> way(static_cast<std::size_t>(n) + 1, 0);
  const auto at = [](std::vector<double>& a, int i) -> double& {
    return a[static_cast<std::size_t>(i)];
  };
  const auto idx = [](std::vector<int>& a, int i) -> int& {
    return a[static_cast<std::size_t>(i)];
  };
  for (int i = 1; i <= n; ++i) {
    idx(rowOf, 0) = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(n) + 1, kInf);
    std::vector<bool> used(static_cast<std::size_t>(n) + 1, false);
    do {
      used[static_cast<std::size_t>(j0)] = true;
      const int i0 = idx(rowOf, j0);
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          continue;
        }
        const double reduced = cost(i0 - 1, j - 1) - at(u, i0) - at(v, j);
        if (reduced < at(minv, j)) {
          at(minv, j) = reduced;
          idx(way, j) = j0;
        }
        if (at(minv, j) < delta) {
          delta = at(minv, j);
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          at(u, idx(rowOf, j)) += delta;
          at(v, j) -= delta;
        } else {
          at(minv, j) -= delta;
        }
      }
      j0 = j1;
    } while (idx(rowOf, j0) != 0);
    do {
      const int j1 = idx(way, j0);
      idx(rowOf, j0) = idx(rowOf, j1);
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> columnOf(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= n; ++j) {
    columnOf[static_cast<std::size_t>(idx(rowOf, j) - 1)] = j - 1;
  }
  return columnOf;
}

std::vector<std::pair<int, int>> associate(const Eigen::MatrixXd& squaredDistances, double gate) {
  // The usual augmented matrix of size T + D: track t with detection d costs its d² (forbidden
  // beyond the gate), track t alone and detection d alone cost gate/2 each (so that a pair is
  // taken when d² ≤ gate, the cost of leaving both alone), dummy with dummy costs 0.
  const int tracks = static_cast<int>(squaredDistances.rows());
  const int detections = static_cast<int>(squaredDistances.cols());
  std::vector<std::pair<int, int>> pairs;
  if (tracks == 0 || detections == 0) {
    return pairs;
  }
  const double forbidden = 1e6 * (gate + 1.0) * (tracks + detections);
  const int n = tracks + detections;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, n, forbidden);
  for (int t = 0; t < tracks; ++t) {
    for (int d = 0; d < detections; ++d) {
      const double m2 = squaredDistances(t, d);
      if (std::isfinite(m2) && m2 <= gate) {
        cost(t, d) = m2;
      }
    }
    cost(t, detections + t) = 0.5 * gate;
  }
  for (int d = 0; d < detections; ++d) {
    cost(tracks + d, d) = 0.5 * gate;
  }
  cost.bottomRightCorner(detections, tracks).setZero();
  const std::vector<int> columnOf = solveAssignment(cost);
  for (int t = 0; t < tracks; ++t) {
    const int d = columnOf[static_cast<std::size_t>(t)];
    if (d >= 0 && d < detections && cost(t, d) < forbidden) {
      pairs.emplace_back(t, d);
    }
  }
  return pairs;
}

// --- OpponentTracker ------------------------------------------------------------------------

OpponentTracker::OpponentTracker(const TeamParameters& parameters)
    : params_(parameters),
      drawing_(std::make_shared<grid::MapObjectDrawingGaussian>()),
      estimator_(std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()) {}

grid::Guid OpponentTracker::guid(std::uint32_t trackId) {
  return grid::makeGuid(grid::MapObjectKind::Opponent, trackId);
}

int OpponentTracker::hitsInWindow(const Track& track) const {
  const int m = std::clamp(params_.opponentConfirmFrames, 1, 31);
  return std::popcount(track.history & ((std::uint32_t{1} << m) - 1U));
}

Eigen::Matrix2d OpponentTracker::measurementCovariance(double distance) const {
  const double s = params_.opponentMeasurementStdDev +
                   params_.opponentMeasurementStdDevPerMetre * std::max(0.0, distance);
  return Eigen::Matrix2d::Identity() * s * s;
}

double OpponentTracker::teammateStdDev(double age) const {
  const double t = params_.opponentTeammateStdDev;
  const double grown = params_.opponentTeammateSpeed * std::max(0.0, age);
  return std::sqrt(t * t + grown * grown);
}

std::optional<std::size_t> OpponentTracker::teammateOf(
    const Eigen::Vector2d& position, const Eigen::Matrix2d& r,
    std::span<const TeammatePosition> teammates) const {
  std::optional<std::size_t> best;
  double bestDistance = params_.opponentGateChiSquare;
  for (std::size_t i = 0; i < teammates.size(); ++i) {
    const double sigma = teammateStdDev(teammates[i].age);
    if (!teammates[i].position.allFinite() || !(sigma <= params_.opponentTeammateMaxStdDev)) {
      continue;  // too old to tell where the teammate is now
    }
    const Eigen::Matrix2d s = Eigen::Matrix2d::Identity() * sigma * sigma + r;
    const Eigen::Vector2d nu = position - teammates[i].position;
    const double m2 = nu.dot(s.inverse() * nu);
    if (m2 <= bestDistance) {
      bestDistance = m2;
      best = i;
    }
  }
  return best;
}

void OpponentTracker::updateWithDetections(const std::vector<OpponentDetection>& detections,
                                           const OpponentFrame& frame) {
  const double time = frame.time;
  for (Track& t : tracks_) {
    t.filter.predict(time);
  }
  // The detections that are opponents, with their measurement covariance.
  std::vector<Eigen::Vector2d> positions;
  std::vector<Eigen::Matrix2d> noise;
  for (const OpponentDetection& d : detections) {
    ++counters_.detections;
    if (!d.position.allFinite()) {
      ++counters_.rejectedDetections;
      continue;
    }
    const Eigen::Matrix2d r = measurementCovariance((d.position - frame.observer).norm());
    if (teammateOf(d.position, r, frame.teammates)) {
      ++counters_.teammateDetections;
      continue;
    }
    positions.push_back(d.position);
    noise.push_back(r);
  }
  const int nTracks = static_cast<int>(tracks_.size());
  const int nDetections = static_cast<int>(positions.size());
  Eigen::MatrixXd m2(nTracks, nDetections);
  for (int t = 0; t < nTracks; ++t) {
    const ConstantVelocityKalmanFilter& f = tracks_[static_cast<std::size_t>(t)].filter;
    for (int d = 0; d < nDetections; ++d) {
      const Eigen::Matrix2d s =
          f.covariance().topLeftCorner<2, 2>() + noise[static_cast<std::size_t>(d)];
      const Eigen::Vector2d nu = positions[static_cast<std::size_t>(d)] - f.state().head<2>();
      m2(t, d) = s.determinant() > 0.0 ? nu.dot(s.inverse() * nu)
                                       : std::numeric_limits<double>::infinity();
    }
  }
  std::vector<int> detectionOf(tracks_.size(), -1);
  std::vector<bool> detectionUsed(positions.size(), false);
  for (const auto& [t, d] : associate(m2, params_.opponentGateChiSquare)) {
    detectionOf[static_cast<std::size_t>(t)] = d;
    detectionUsed[static_cast<std::size_t>(d)] = true;
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    t.history <<= 1U;
    t.frames = std::min(t.frames + 1, 32);
    const int d = detectionOf[i];
    if (d >= 0) {
      const auto k = static_cast<std::size_t>(d);
      t.filter.update(time, positions[k], noise[k]);
      t.history |= 1U;
      t.missesInView = 0;
      t.lastDetection = time;
      t.lastMeasurement = noise[k];
    } else if (frame.seenFree && frame.seenFree(t.filter.state().head<2>())) {
      ++t.missesInView;
    }
    if (!t.confirmed && hitsInWindow(t) >= params_.opponentConfirmHits) {
      t.confirmed = true;
      ++counters_.tracksConfirmed;
    }
  }
  for (std::size_t d = 0; d < positions.size(); ++d) {
    if (detectionUsed[d]) {
      continue;
    }
    Track t;
    t.id = nextId_++;
    t.filter = ConstantVelocityKalmanFilter(params_.opponentAccelerationStdDev);
    // A robot walks at most ~0.3 m/s: σv = 0.3 m/s for the unknown start velocity.
    t.filter.reset(time, positions[d], noise[d], 0.3);
    t.history = 1U;
    t.frames = 1;
    t.lastDetection = time;
    t.lastMeasurement = noise[d];
    t.confirmed = params_.opponentConfirmHits <= 1;
    counters_.tracksConfirmed += t.confirmed ? 1 : 0;
    ++counters_.tracksStarted;
    tracks_.push_back(t);
  }
  const int window = std::clamp(params_.opponentConfirmFrames, 1, 31);
  std::erase_if(tracks_, [&](const Track& t) {
    if (!t.confirmed) {
      // Misses so far in the window beyond M − N: N hits in M frames are out of reach.
      const int misses = std::min(t.frames, window) - hitsInWindow(t);
      if (misses > window - params_.opponentConfirmHits) {
        ++counters_.deletedTentative;
        return true;
      }
    }
    if (t.missesInView >= params_.opponentDeleteMisses) {
      ++counters_.deletedInView;
      return true;
    }
    if (time - t.lastDetection > params_.opponentTrackMaxAge) {
      ++counters_.deletedByAge;
      return true;
    }
    return false;
  });
  mergeConverged();
}

// Two tracks whose means come within opponent-merge-distance follow the same robot (two robots
// cannot be that close): the one with more evidence (confirmed, then more hits in the window,
// then the older) stays and takes over the other's detections.
void OpponentTracker::mergeConverged() {
  const auto better = [&](const Track& a, const Track& b) {
    if (a.confirmed != b.confirmed) {
      return a.confirmed;
    }
    if (hitsInWindow(a) != hitsInWindow(b)) {
      return hitsInWindow(a) > hitsInWindow(b);
    }
    return a.id < b.id;
  };
  bool mergedAny = true;
  while (mergedAny) {
    mergedAny = false;
    for (std::size_t i = 0; i < tracks_.size() && !mergedAny; ++i) {
      for (std::size_t j = i + 1; j < tracks_.size() && !mergedAny; ++j) {
        const Eigen::Vector2d a = tracks_[i].filter.state().head<2>();
        const Eigen::Vector2d b = tracks_[j].filter.state().head<2>();
        if ((a - b).norm() >= params_.opponentMergeDistance) {
          continue;
        }
        const std::size_t keep = better(tracks_[i], tracks_[j]) ? i : j;
        const std::size_t drop = keep == i ? j : i;
        Track& k = tracks_[keep];
        const Track& d = tracks_[drop];
        k.history |= d.history;
        k.frames = std::max(k.frames, d.frames);
        k.missesInView = std::min(k.missesInView, d.missesInView);
        if (d.lastDetection > k.lastDetection) {
          k.lastDetection = d.lastDetection;
          k.lastMeasurement = d.lastMeasurement;
        }
        tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(drop));
        ++counters_.merged;
        mergedAny = true;
      }
    }
  }
}

void OpponentTracker::writeTo(grid::DynamicMapObjectList& list, double now) {
  std::set<grid::Guid> current;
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
    model.confidence = predictionConfidence(p.positionCovariance(), t.lastMeasurement);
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
