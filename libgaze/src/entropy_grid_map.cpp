#include "gaze/entropy_grid_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "grid/entropy.hpp"

namespace gaze {
namespace {

// The quantile of an inhibition mark's Gaussian: Δ ≤ 2 (χ²₂ = 4 ⇒ p = 1 − e⁻²). Beyond two σ
// a mark removes less than 14 % of its peak; cutting there halves the cells it touches.
constexpr double kInhibitionQuantile = 0.8646647167633873;

// Team-aware gaze's fusion of a cell, H(σ(logit p_own + logit p_team)), exactly or by tables:
// logit over p (4096 intervals, interpolated; p bounded to [1/8192, 1 − 1/8192], |l| ≤ 9.01, in
// both ways, where the cell alone holds less than 0.002 bit anyway) and H(σ(l)) over l ∈
// [−kMaxLogOdds, kMaxLogOdds] (4096 intervals of 1/128, interpolated; H(σ(l)) changes by at most
// 0.0028 bit per interval, and the interpolation error is below 1e-5 bit). So the pass costs three
// table reads per cell a teammate knows instead of two logs, an exp and two log2s.
constexpr float kFusedMinProbability = 1.0F / 8192.0F;

float fusedCellEntropy(float own, float team) {
  constexpr float kEps = kFusedMinProbability;
  const float a = std::clamp(own, kEps, 1.0F - kEps);
  const float b = std::clamp(team, kEps, 1.0F - kEps);
  const float l = std::log(a / (1.0F - a)) + std::log(b / (1.0F - b));
  return grid::cellEntropy(1.0F / (1.0F + std::exp(-l)));
}

class FusedEntropyLookupTable {
 public:
  static constexpr std::size_t kIntervals = 4096;
  static constexpr float kMaxLogOdds = 16.0F;

  FusedEntropyLookupTable() {
    for (std::size_t i = 0; i <= kIntervals; ++i) {
      const double p =
          std::clamp(static_cast<double>(i) / kIntervals, 0.5 / kIntervals, 1.0 - 0.5 / kIntervals);
      logit_[i] = static_cast<float>(std::log(p / (1.0 - p)));
      const double l = kMaxLogOdds * (2.0 * static_cast<double>(i) / kIntervals - 1.0);
      entropy_[i] = grid::cellEntropy(static_cast<float>(1.0 / (1.0 + std::exp(-l))));
    }
    logit_[kIntervals + 1] = logit_[kIntervals];  // p = 1 interpolates without a branch
    entropy_[kIntervals + 1] = entropy_[kIntervals];
  }

  float operator()(float own, float team) const {
    const float l = logit(own) + logit(team);
    const float x = (std::clamp(l, -kMaxLogOdds, kMaxLogOdds) + kMaxLogOdds) *
                    (static_cast<float>(kIntervals) / (2.0F * kMaxLogOdds));
    const auto i = static_cast<std::size_t>(x);
    const float t = x - static_cast<float>(i);
    return entropy_[i] + t * (entropy_[i + 1] - entropy_[i]);
  }

  static const FusedEntropyLookupTable& instance() {
    static const FusedEntropyLookupTable table;
    return table;
  }

 private:
  float logit(float p) const {
    const float x = std::clamp(p, 0.0F, 1.0F) * static_cast<float>(kIntervals);
    const auto i = static_cast<std::size_t>(x);
    const float t = x - static_cast<float>(i);
    return logit_[i] + t * (logit_[i + 1] - logit_[i]);
  }

  std::array<float, kIntervals + 2> logit_{};
  std::array<float, kIntervals + 2> entropy_{};
};

}  // namespace

// Objects are drawn before the cells are written. A cell that an object touches this frame is
// stamped with the frame's UpdateIndex and holds the object entropy summed so far; the pass
// then adds the cell's own entropy to it, and a cell without the stamp holds last frame's value,
// which the pass overwrites. So objects are "added by addition" (6.3.1) without clearing the
// map or visiting it twice.
struct EntropyGridMap::MergeAddThisFrame {
  int frame = 0;
  static float scale(float value, float scaling) { return grid::scaleTowardsZero(value, scaling); }
  template <grid::GridCell Cell>
  void operator()(Cell& to, float value) const {
    if (to.getUpdateIndex() == frame) {
      to.setValue(to.getValue() + value);
    } else {
      to.setValue(value);
      to.setUpdateIndex(frame);
    }
  }
};

namespace {

bool isLandmark(grid::MapObjectKind kind) {
  return kind == grid::MapObjectKind::Goal || kind == grid::MapObjectKind::Pole ||
         kind == grid::MapObjectKind::LineCrossing;
}

}  // namespace

EntropyMapOptions EntropyMapOptions::from(const GazeParameters& p) {
  return {.addObstaclesMap = p.addObstaclesMap,
          .addStaticModel = p.addStaticModel,
          .addDynamicModel = p.addDynamicModel,
          .useLookupTable = p.entropyLookupTable,
          .simulatorMode = p.simulatorMode,
          .priorityBall = p.priorityBall,
          .priorityLandmarks = p.priorityLandmarks,
          .priorityTeammodel = p.priorityTeammodel,
          .priorityOpponents = p.priorityOpponents};
}

ParticleOptions ParticleOptions::from(const GazeParameters& p) {
  return {.count = p.numberOfParticles,
          .minDistance = p.minParticleDist,
          .startMaxDistance = p.particleStartMaxDist,
          .weightThreshold = p.particleWeightThreshold,
          .ballMinValidity = p.ballParticleMinValidity,
          .frontDistance = p.frontParticleDistance,
          .blockSize = p.particleBlockSize};
}

EntropyGridMap::EntropyGridMap(const grid::GridMapBase& geometry, std::uint32_t seed)
    : grid::EntropyCellMap(geometry),
      expX_(static_cast<std::size_t>(geometry.sizeX())),
      rng_(seed) {
  objects_.reserve(64);
}

float EntropyGridMap::entropyAt(const Eigen::Vector2d& world) const {
  const grid::CellIndex c = worldToCell(world);
  return contains(c) ? cell(c).getValue() : 0.0F;
}

void EntropyGridMap::collectObjects(const EntropySources& sources,
                                    const EntropyMapOptions& options) {
  objects_.clear();
  auto push = [&](EntropySource source, const grid::EntropyContribution& c, double priority) {
    const float peak = c.peakEntropy * static_cast<float>(priority);
    if (peak != 0.0F) {
      objects_.push_back({source, c.gaussian, peak});
    }
  };
  if (options.addStaticModel && sources.staticObjects != nullptr &&
      options.priorityLandmarks > 0.0) {
    // Landmarks are known as well as the robot knows where it is (6.3.1).
    const double confidence =
        landmarkConfidence(sources.localizationReliability, options.simulatorMode);
    for (const auto& [guid, object] : sources.staticObjects->objects()) {
      if (!object.estimator || !isLandmark(object.kind)) {
        continue;
      }
      grid::MapObjectModel coupled = object.model;
      coupled.confidence = confidence;
      if (const auto c = object.estimator->estimate(coupled)) {
        push(EntropySource::Landmark, *c, options.priorityLandmarks);
      }
    }
  }
  if (options.addDynamicModel) {
    if (sources.dynamicObjects != nullptr) {
      for (const auto& [guid, object] : sources.dynamicObjects->objects()) {
        if (!object.estimator) {
          continue;
        }
        double priority = 0.0;
        EntropySource source = EntropySource::Teammate;
        switch (object.kind) {
          case grid::MapObjectKind::Teammate:
            priority = options.priorityTeammodel;
            break;
          case grid::MapObjectKind::Opponent:
            priority = options.priorityOpponents;
            source = EntropySource::Opponent;
            break;
          case grid::MapObjectKind::Ball:
            // The ball model given to the gaze is the authority on the ball; the list's ball
            // object (a copy the mapping keeps for drawing) is used only without it.
            if (sources.ball == nullptr) {
              priority = options.priorityBall;
              source = EntropySource::Ball;
            }
            break;
          default:
            break;  // shared grids and plain obstacles carry no entropy of their own
        }
        if (priority <= 0.0) {
          continue;
        }
        if (const auto c = object.estimator->estimate(object.model)) {
          push(source, *c, priority);
        }
      }
    }
    if (sources.ball != nullptr && options.priorityBall > 0.0 &&
        sources.ball->position.allFinite() && sources.ball->covariance.allFinite()) {
      grid::MapObjectModel ball;
      ball.position = sources.ball->position;
      ball.covariance = sources.ball->covariance +
                        Eigen::Matrix2d::Identity() * (kBallMinStdDev * kBallMinStdDev);
      ball.confidence = ballConfidence(sources.ball->validity, options.simulatorMode);
      if (const auto c = ballEstimator_.estimate(ball)) {
        push(EntropySource::Ball, *c, options.priorityBall);
      }
    }
  }
  if (sources.inhibition != nullptr) {
    const InhibitionOfReturn& ior = *sources.inhibition;
    const double sigma = ior.parameters().radius;
    for (const InhibitionOfReturn::Mark& mark : ior.marks()) {
      const double strength = ior.strength(mark, sources.time);
      if (strength > 0.0) {
        objects_.push_back(
            {EntropySource::Inhibition,
             {mark.position, Eigen::Matrix2d::Identity() * (sigma * sigma), kInhibitionQuantile},
             static_cast<float>(-strength)});
      }
    }
  }
}

void EntropyGridMap::drawObjects() {
  const MergeAddThisFrame merge{currentUpdateIndex()};
  for (const ObjectEntropy& o : objects_) {
    const Eigen::Matrix2d& c = o.gaussian.covariance;
    const bool isotropic = std::abs(c(0, 1)) <= 1e-9 * c(0, 0) &&
                           std::abs(c(1, 0)) <= 1e-9 * c(0, 0) &&
                           std::abs(c(0, 0) - c(1, 1)) <= 1e-9 * c(0, 0);
    if (isotropic) {
      drawIsotropic(o, merge);
    } else {
      grid::drawGaussian(*this, o.gaussian, o.peak, merge);
    }
  }
}

// The same Gaussian profile as grid::drawGaussian (peak·exp(−Δ²/2) within the quantile) for an
// isotropic covariance — the inhibition marks, and the landmarks and teammates, whose generated
// covariances (6.22-6.24 with a = b) are round: exp(−(dx² + dy²)/2σ²) = exp(−dx²/2σ²)·
// exp(−dy²/2σ²) is computed once per column and row instead of once per cell. A dozen marks of a
// metre across are live at a time, and a per-cell exp would cost more than the rest of the map.
void EntropyGridMap::drawIsotropic(const ObjectEntropy& o, const MergeAddThisFrame& merge) {
  const double sigma = std::sqrt(o.gaussian.covariance(0, 0)) / resolution();
  if (!(sigma > 0.0) || !o.gaussian.mean.allFinite()) {
    return;
  }
  const double reach2 = grid::chiSquare2Quantile(o.gaussian.quantile);  // Δ² bound
  const double reach = std::sqrt(reach2) * sigma;                       // in cells
  const Eigen::Vector2d m = worldToMapCells(o.gaussian.mean);
  const int x0 = std::max(0, static_cast<int>(std::ceil(m.x() - 0.5 - reach)));
  const int x1 = std::min(sizeX() - 1, static_cast<int>(std::floor(m.x() - 0.5 + reach)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(m.y() - 0.5 - reach)));
  const int y1 = std::min(sizeY() - 1, static_cast<int>(std::floor(m.y() - 0.5 + reach)));
  if (x0 > x1 || y0 > y1) {
    return;
  }
  const double scale = -0.5 / (sigma * sigma);
  for (int x = x0; x <= x1; ++x) {
    const double d = x + 0.5 - m.x();
    expX_[static_cast<std::size_t>(x)] = static_cast<float>(std::exp(scale * d * d));
  }
  const double reachCells2 = reach2 * sigma * sigma;
  for (int y = y0; y <= y1; ++y) {
    const double dy = y + 0.5 - m.y();
    // The row's chord of the circle Δ ≤ reach, so that the loop below has no test per cell.
    const double half = std::sqrt(std::max(0.0, reachCells2 - dy * dy));
    const int xa = std::max(x0, static_cast<int>(std::ceil(m.x() - 0.5 - half)));
    const int xb = std::min(x1, static_cast<int>(std::floor(m.x() - 0.5 + half)));
    const auto ey = static_cast<float>(std::exp(scale * dy * dy)) * o.peak;
    for (int x = xa; x <= xb; ++x) {
      merge(cell(x, y), ey * expX_[static_cast<std::size_t>(x)]);
    }
  }
}

// The value of an EntropyGridMap cell (6.3.1): max(0, H + the object entropy drawn into it this
// frame), H the entropy of the ObstacleGridMap cell's p (2.20, through the LUT of 7.1 or exactly)
// or, where a teammate's evidence p_team ≠ 0.5 is given, of the fused cell
// σ(logit p + logit p_team) (team-aware gaze, team/team_coverage.hpp). The one formula for the pass
// and for the particles placed before it; the switches are template parameters so that the pass's
// loop has no test for them.
template <bool kLookup, bool kObstacles>
struct EntropyGridMap::CellValue {
  const grid::CountGridCell* obstacles = nullptr;  // the ObstacleGridMap's cells (kObstacles)
  const float* coverage = nullptr;                 // EntropySources::teamCoverage, or null
  const grid::EntropyCell* objects = nullptr;      // this map's cells: the objects' entropy
  int frame = 0;                                   // cells stamped with it hold this frame's
  const grid::EntropyLookupTable* lut = &grid::EntropyLookupTable::instance();
  const FusedEntropyLookupTable* fusedLut = &FusedEntropyLookupTable::instance();

  float operator()(std::size_t i) const {
    float h = 0.0F;
    if constexpr (kObstacles) {
      const float p = obstacles[i].getValue();
      if (coverage != nullptr && coverage[i] != grid::kUnknown) {
        if constexpr (kLookup) {
          h = (*fusedLut)(p, coverage[i]);
        } else {
          h = fusedCellEntropy(p, coverage[i]);
        }
      } else if constexpr (kLookup) {
        h = (*lut)(p);
      } else {
        h = grid::cellEntropy(p);
      }
    }
    // A select, not a branch: whether an object touched a cell changes from cell to cell at the
    // objects' edges. h is never −0 (the tables and 2.20 give +0 at the ends), so h + 0 is h.
    const float object = objects[i].getUpdateIndex() == frame ? objects[i].getValue() : 0.0F;
    h += object;
    return std::max(h, 0.0F);
  }
};

template <bool kLookup, bool kObstacles>
EntropyGridMap::CellValue<kLookup, kObstacles> EntropyGridMap::cellValue(
    const grid::ObstacleGridMap* obstacles) const {
  CellValue<kLookup, kObstacles> value;
  if constexpr (kObstacles) {
    value.obstacles = obstacles->cells().data();
  }
  value.coverage = coverage_;
  value.objects = cells().data();
  value.frame = currentUpdateIndex();
  return value;
}

float EntropyGridMap::finalEntropy(std::size_t index, const grid::ObstacleGridMap* obstacles,
                                   bool useLookupTable) const {
  if (obstacles == nullptr) {
    return cellValue<false, false>(nullptr)(index);
  }
  return useLookupTable ? cellValue<true, true>(obstacles)(index)
                        : cellValue<false, true>(obstacles)(index);
}

bool EntropyGridMap::particleAt(const Eigen::Vector2d& world,
                                const grid::ObstacleGridMap* obstacles, bool useLookupTable,
                                const SearchSpace& space, ParticleOrigin origin,
                                Particle* out) const {
  if (!world.allFinite()) {
    return false;
  }
  const grid::CellIndex c = worldToCell(world);
  if (!contains(c)) {
    return false;
  }
  const Eigen::Vector2d r = space.robotTworld() * cellCentreToWorld(c);
  const auto rx = static_cast<float>(r.x());
  const auto ry = static_cast<float>(r.y());
  // No particle, not even a forced one, may send the camera into the robot's body (8.1).
  if (space.bodyExcluded(rx, ry)) {
    return false;
  }
  out->cell = c;
  out->entropy = finalEntropy(linearIndex(c.x(), c.y()), obstacles, useLookupTable);
  out->weight = space.weightNoBody(rx, ry);
  out->origin = origin;
  return true;
}

void EntropyGridMap::placeForcedAndSeeds(const EntropySources& sources,
                                         const grid::ObstacleGridMap* obstacles,
                                         const EntropyMapOptions& options, const SearchSpace& space,
                                         const ParticleOptions& particles) {
  const bool lut = options.useLookupTable;
  Particle p;
  const bool ballKnown = sources.ball != nullptr && sources.ball->position.allFinite();
  // 6.3.3: the ball is always a candidate while its model is reliable ...
  if (ballKnown && sources.ball->validity >= particles.ballMinValidity &&
      particleAt(sources.ball->position, obstacles, lut, space, ParticleOrigin::Ball, &p)) {
    particles_.addForced(p);
  }
  // ... and so is the region right in front of the robot.
  const Eigen::Vector2d front =
      space.robotPose().transform() * Eigen::Vector2d(particles.frontDistance, 0.0);
  if (particles.frontDistance > 0.0 &&
      particleAt(front, obstacles, lut, space, ParticleOrigin::Front, &p)) {
    particles_.addForced(p);
  }
  // Seeds scattered uniformly over the disc of radius particle-start-max-dist around the ball
  // ("the ball is usually the best indicator in which direction the robot is moving"); without
  // a ball position, around the front point. A few tries per seed find room at min-particle-dist
  // from the others; a seed that finds none leaves its slot empty for the pass to fill.
  const Eigen::Vector2d centre = ballKnown ? sources.ball->position : front;
  constexpr int kTries = 4;
  constexpr double kToUnit = 1.0 / 4294967296.0;
  for (int i = 0; i < particles.count; ++i) {
    for (int t = 0; t < kTries; ++t) {
      const double u = static_cast<double>(rng_()) * kToUnit;
      const double v = static_cast<double>(rng_()) * kToUnit;
      const double radius = particles.startMaxDistance * std::sqrt(u);
      const double angle = 2.0 * std::numbers::pi * v;
      const Eigen::Vector2d at =
          centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (particleAt(at, obstacles, lut, space, ParticleOrigin::Seed, &p) && particles_.seed(p)) {
        break;
      }
    }
  }
}

template <bool kLookup, bool kObstacles, bool kTrack>
void EntropyGridMap::pass(const grid::ObstacleGridMap* obstacles, const SearchSpace* space,
                          float threshold, int block) {
  const std::span<grid::EntropyCell> out = cells();
  const CellValue<kLookup, kObstacles> value = cellValue<kLookup, kObstacles>(obstacles);
  const int nx = sizeX();
  const int ny = sizeY();
  float maxH = 0.0F;

  auto write = [&](std::size_t i) {
    const float h = value(i);
    out[i].setValue(h);
    return h;
  };

  if constexpr (!kTrack) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      maxH = std::max(maxH, write(i));
    }
  } else {
    // Robot-frame centre of cell (x, y): origin + x·ux + y·uy (an affine map of the indices).
    const Eigen::Isometry2d robotTmap = space->robotTworld() * worldTmap();
    const double res = resolution();
    const Eigen::Vector2d origin = robotTmap * Eigen::Vector2d(0.5 * res, 0.5 * res);
    const Eigen::Vector2d ux = robotTmap.linear() * Eigen::Vector2d(res, 0.0);
    const Eigen::Vector2d uy = robotTmap.linear() * Eigen::Vector2d(0.0, res);
    const float outer2 = static_cast<float>(space->outerRadius() * space->outerRadius());
    const int blocksX = (nx + block - 1) / block;
    float* blockH = blockEntropy_.data();
    int* blockCell = blockCell_.data();
    for (int by = 0; by < ny; by += block) {
      const int yEnd = std::min(by + block, ny);
      std::fill(blockH, blockH + blocksX, -1.0F);
      // Write the block row's cells, keeping each block's cell of highest entropy. The row is
      // written first and then read back from L1 for the blocks' maxima: the cells' values are
      // independent of each other, the maxima a chain per block, and apart the writes overlap.
      for (int y = by; y < yEnd; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx);
        for (int x = 0; x < nx; ++x) {
          write(row + static_cast<std::size_t>(x));
        }
        for (int bx = 0, x0 = 0; bx < blocksX; ++bx, x0 += block) {
          const int x1 = std::min(x0 + block, nx);
          float best = blockH[bx];
          int arg = blockCell[bx];
          for (int x = x0; x < x1; ++x) {
            const float h = out[row + static_cast<std::size_t>(x)].getValue();
            // Selects, not a branch: which cell of a block wins is unpredictable.
            const bool better = h > best;
            arg = better ? static_cast<int>(row) + x : arg;
            best = better ? h : best;
          }
          blockH[bx] = best;
          blockCell[bx] = arg;
        }
      }
      // Offer each block's best cell with its weight (6.3.3): the bearing is computed once per
      // block, not per cell.
      for (int bx = 0; bx < blocksX; ++bx) {
        const float h = blockH[bx];
        maxH = std::max(maxH, h);
        if (!(h > 0.0F)) {
          continue;
        }
        const int x = blockCell[bx] % nx;
        const int y = blockCell[bx] / nx;
        const Eigen::Vector2d r =
            origin + static_cast<double>(x) * ux + static_cast<double>(y) * uy;
        const auto rx = static_cast<float>(r.x());
        const auto ry = static_cast<float>(r.y());
        if (rx * rx + ry * ry >= outer2) {
          continue;
        }
        const float w = space->weightNoBody(rx, ry);
        if (w > 0.0F && w >= threshold && particles_.beatsWorst(grid::CellIndex(x, y), h, w) &&
            !space->bodyExcluded(rx, ry)) {
          particles_.insert(grid::CellIndex(x, y), h, w);
        }
      }
    }
  }
  maxEntropy_ = maxH;
}

void EntropyGridMap::setCoverage(std::span<const float> coverage) {
  if (!coverage.empty() && coverage.size() != cellCount()) {
    throw std::invalid_argument("EntropyGridMap: the team coverage has " +
                                std::to_string(coverage.size()) + " cells, the map " +
                                std::to_string(cellCount()));
  }
  coverage_ = coverage.empty() ? nullptr : coverage.data();
}

void EntropyGridMap::build(const EntropySources& sources, const EntropyMapOptions& options,
                           const SearchSpace& space, const ParticleOptions& particles) {
  rebuild(sources, options, &space, &particles);
}

void EntropyGridMap::build(const EntropySources& sources, const EntropyMapOptions& options) {
  rebuild(sources, options, nullptr, nullptr);
}

void EntropyGridMap::rebuild(const EntropySources& sources, const EntropyMapOptions& options,
                             const SearchSpace* space, const ParticleOptions* particles) {
  const grid::ObstacleGridMap* obstacles = options.addObstaclesMap ? sources.obstacles : nullptr;
  if (obstacles != nullptr && !sameGeometry(*obstacles)) {
    throw std::invalid_argument("EntropyGridMap: the ObstacleGridMap differs in size or placement");
  }
  setCoverage(sources.teamCoverage);
  beginFrame();
  collectObjects(sources, options);
  drawObjects();
  if (particles == nullptr) {
    particles_.reset(0, 0.0);
    writeCells<false>(obstacles, options.useLookupTable, nullptr, 0.0F, 1);
    return;
  }
  particles_.reset(particles->count, particles->minDistance / resolution());
  placeForcedAndSeeds(sources, obstacles, options, *space, *particles);
  const auto threshold = static_cast<float>(particles->weightThreshold);
  const int block =
      std::clamp(static_cast<int>(std::lround(particles->blockSize / resolution())), 1, 64);
  blockEntropy_.resize(static_cast<std::size_t>((sizeX() + block - 1) / block));
  blockCell_.resize(blockEntropy_.size());
  writeCells<true>(obstacles, options.useLookupTable, space, threshold, block);
}

template <bool kTrack>
void EntropyGridMap::writeCells(const grid::ObstacleGridMap* obstacles, bool useLookupTable,
                                const SearchSpace* space, float threshold, int block) {
  if (obstacles == nullptr) {
    pass<false, false, kTrack>(nullptr, space, threshold, block);
  } else if (useLookupTable) {
    pass<true, true, kTrack>(obstacles, space, threshold, block);
  } else {
    pass<false, true, kTrack>(obstacles, space, threshold, block);
  }
}

}  // namespace gaze
