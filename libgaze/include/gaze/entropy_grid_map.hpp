// EntropyGridMap: the ObstacleGridMap's entropy plus the map objects' and inhibition marks',
// with the best cells tracked by particles while it is written (thesis 6.1.1, 6.3.1, 6.3.3).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "gaze/gaze_parameters.hpp"
#include "gaze/inhibition_of_return.hpp"
#include "gaze/particles.hpp"
#include "gaze/search_space.hpp"
#include "grid/drawing_gaussian.hpp"
#include "grid/map_object.hpp"
#include "grid/maps.hpp"
#include "grid/percepts.hpp"

namespace gaze {

// What the map is built from; every pointer may be null (that source is left out).
struct EntropySources {
  const grid::ObstacleGridMap* obstacles = nullptr;
  const grid::StaticMapObjectList* staticObjects = nullptr;
  const grid::DynamicMapObjectList* dynamicObjects = nullptr;
  const grid::BallModel* ball = nullptr;
  double localizationReliability = 1.0;  // [0, 1]
  const InhibitionOfReturn* inhibition = nullptr;
  double time = 0.0;  // s, for the inhibition marks' age
  // Team-aware gaze (beyond the thesis, team/team_coverage.hpp): per cell of the obstacle map the
  // teammates' evidence as a probability p_team in [0, 1]; the cell's map entropy is then that of
  // the fused cell, H(σ(logit p + logit p_team)), before the objects are added: agreement lowers
  // it, disagreement raises it, 0.5 leaves H(p). Empty: no teammates.
  std::span<const float> teamCoverage;
};

// 6.3.1's switches and priorities; a default-constructed one is from(GazeParameters{}), whose
// table 6.2 names and reasons they carry.
struct EntropyMapOptions {
  bool addObstaclesMap = GazeParameters{}.addObstaclesMap;
  bool addStaticModel = GazeParameters{}.addStaticModel;
  bool addDynamicModel = GazeParameters{}.addDynamicModel;
  bool useLookupTable = GazeParameters{}.entropyLookupTable;
  bool simulatorMode = GazeParameters{}.simulatorMode;
  double priorityBall = GazeParameters{}.priorityBall;
  double priorityLandmarks = GazeParameters{}.priorityLandmarks;
  double priorityTeammodel = GazeParameters{}.priorityTeammodel;
  double priorityOpponents = GazeParameters{}.priorityOpponents;

  static EntropyMapOptions from(const GazeParameters& parameters);
};

// 6.3.3's particle settings (SI); a default-constructed one is from(GazeParameters{}).
struct ParticleOptions {
  int count = GazeParameters{}.numberOfParticles;
  double minDistance = GazeParameters{}.minParticleDist;            // m
  double startMaxDistance = GazeParameters{}.particleStartMaxDist;  // m
  double weightThreshold = GazeParameters{}.particleWeightThreshold;
  // The ball is "reliable" (6.3.3) from this validity on.
  double ballMinValidity = GazeParameters{}.ballParticleMinValidity;
  double frontDistance = GazeParameters{}.frontParticleDistance;  // m, 0: no front particle
  // particle-block-size: the map is offered to the particles block by block — each block's cell
  // of highest entropy, with its weight — so that the bearing (6.27, 6.31) is computed once per
  // block. At the default (4 × 4 cells at 5 cm) the weight changes by a few per cent across a
  // block; a size up to one cell offers every cell (the thesis' "every single update").
  double blockSize = GazeParameters{}.particleBlockSize;  // m

  static ParticleOptions from(const GazeParameters& parameters);
};

// Where an object's entropy came from (pictures, tests).
enum class EntropySource : std::uint8_t { Ball, Landmark, Teammate, Opponent, Inhibition };

// One Gaussian added to the map: `peak` bits at the mean (negative for inhibition marks).
struct ObjectEntropy {
  EntropySource source = EntropySource::Ball;
  grid::GaussianParameters gaussian;
  float peak = 0.0F;
};

// 6.3.1's coupling: a landmark is as "known" as the robot's localization is reliable, the ball
// as its model is valid; simulator-mode inverts both (table 6.2). The estimator then puts
// 1 − confidence bits at the object (4.1: importance = need · (1 − confidence)).
// A value that is not a number reads as 0 (nothing known), so that it cannot reach the map.
inline double landmarkConfidence(double localizationReliability, bool simulatorMode) {
  const double r =
      std::isfinite(localizationReliability) ? std::clamp(localizationReliability, 0.0, 1.0) : 0.0;
  return simulatorMode ? 1.0 - r : r;
}
inline double ballConfidence(double validity, bool simulatorMode) {
  const double v = std::isfinite(validity) ? std::clamp(validity, 0.0, 1.0) : 0.0;
  return simulatorMode ? 1.0 - v : v;
}
// A ball model that is certain still has the ball's extent on the map: its covariance is widened
// by (0.1 m)² (the ball's radius, half of grid::kBallDiameter, plus a 5 cm cell and the percept's
// noise), so that its entropy covers a few cells instead of falling between cell centres.
inline constexpr double kBallMinStdDev = 0.1;

// Every cell holds max(0, H(p) + Σ objects): the entropy 2.20 of the ObstacleGridMap cell's
// probability (through the look-up table of 7.1, or exactly; fused with the team's evidence
// where EntropySources::teamCoverage gives one), plus the Gaussians of the
// StaticMapObjectList's landmarks (coupled to the localization reliability), the
// DynamicMapObjectList's teammates and opponents, the ball model (coupled to its validity), each
// times its class priority, and the negative inhibition marks (6.3.1). The objects are drawn
// first; the one pass that writes the cells then adds them and offers the cells to the particles
// (6.3.3), so the map is read once. Inherits GridMapBase through GridMap as 6.1.1 describes.
class EntropyGridMap : public grid::EntropyCellMap {
 public:
  // Seeds the scatter of the particles around the ball (deterministic runs).
  static constexpr std::uint32_t kDefaultSeed = 1;

  explicit EntropyGridMap(const grid::GridMapBase& geometry, std::uint32_t seed = kDefaultSeed);

  // 6.3.1 and 6.3.3: rebuilds every cell and tracks the particles within `space`.
  void build(const EntropySources& sources, const EntropyMapOptions& options,
             const SearchSpace& space, const ParticleOptions& particles);
  // 6.3.1 alone: every cell, no particles (pictures, the team).
  void build(const EntropySources& sources, const EntropyMapOptions& options);

  const ParticleList& particles() const { return particles_; }
  // The Gaussians added in the last build, in the order added.
  std::span<const ObjectEntropy> objectEntropies() const { return objects_; }
  // The entropy of the cell containing a world point (0 outside the map).
  float entropyAt(const Eigen::Vector2d& world) const;
  // Largest cell value of the last build (for grey scales).
  float maxEntropy() const { return maxEntropy_; }

 private:
  // Takes the team coverage of this build (checked against the map's size); used by the pass and
  // by finalEntropy while build runs, never after.
  void setCoverage(std::span<const float> coverage);
  void collectObjects(const EntropySources& sources, const EntropyMapOptions& options);
  void drawObjects();
  struct MergeAddThisFrame;
  void drawIsotropic(const ObjectEntropy& object, const MergeAddThisFrame& merge);
  // What both builds do; without `particles` (and `space`) no particles are tracked.
  void rebuild(const EntropySources& sources, const EntropyMapOptions& options,
               const SearchSpace* space, const ParticleOptions* particles);
  // The value of a cell, for the pass and for the particles placed before it (in the .cpp).
  template <bool kLookup, bool kObstacles>
  struct CellValue;
  template <bool kLookup, bool kObstacles>
  CellValue<kLookup, kObstacles> cellValue(const grid::ObstacleGridMap* obstacles) const;
  // The value the pass writes into cell i: max(0, H(obstacle p) + object entropy this frame).
  float finalEntropy(std::size_t index, const grid::ObstacleGridMap* obstacles,
                     bool useLookupTable) const;
  void placeForcedAndSeeds(const EntropySources& sources, const grid::ObstacleGridMap* obstacles,
                           const EntropyMapOptions& options, const SearchSpace& space,
                           const ParticleOptions& particles);
  // The pass for the given sources: every cell written, and with kTrack offered to the particles.
  template <bool kTrack>
  void writeCells(const grid::ObstacleGridMap* obstacles, bool useLookupTable,
                  const SearchSpace* space, float threshold, int block);
  template <bool kLookup, bool kObstacles, bool kTrack>
  void pass(const grid::ObstacleGridMap* obstacles, const SearchSpace* space, float threshold,
            int block);
  bool particleAt(const Eigen::Vector2d& world, const grid::ObstacleGridMap* obstacles,
                  bool useLookupTable, const SearchSpace& space, ParticleOrigin origin,
                  Particle* out) const;

  ParticleList particles_;
  std::vector<ObjectEntropy> objects_;
  std::vector<float> blockEntropy_;  // per block of the current block row: highest entropy
  std::vector<int> blockCell_;       // ... and the linear index of its cell
  std::vector<float> expX_;          // per column: the inhibition marks' exp factor
  const float* coverage_ = nullptr;  // EntropySources::teamCoverage of the running build
  std::mt19937 rng_;
  float maxEntropy_ = 0.0F;
  grid::MapObjectEntropyEstimatorGaussian ballEstimator_;
};

}  // namespace gaze
