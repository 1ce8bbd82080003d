// Camera sensor model (thesis 6.1.6): turns one camera frame's scanline obstacle percepts (5.2)
// into ObstacleGridMap updates — a GridMapDrawingBeam per scanline, a Gaussian at each trusted
// obstacle percept, the outlier filter, UpdateIndex so that each cell is updated once a frame and
// beams stop behind obstacles (shading).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "grid/camera_model.hpp"
#include "grid/frames.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/maps.hpp"
#include "grid/percepts.hpp"

namespace grid {

// The part of MappingParameters the sensor model uses (SI units). A default-constructed one is
// from(MappingParameters{}): the defaults and their reasons are those of mapping_parameters.hpp.
struct CameraSensorModelParameters {
  // 0 switches the outlier filter off (every obstacle percept is drawn).
  double filterMaxObstacleWithinDistance =
      MappingParameters{}.filterMaxObstacleWithinDistance;               // m
  double maxBeamLength = MappingParameters{}.maxBeamLength;              // m
  double maxObstacleDistance = MappingParameters{}.maxObstacleDistance;  // m
  double maxTrustedDistance = MappingParameters{}.maxTrustedDistance;    // m, d_max of 6.9
  float freeCount = static_cast<float>(MappingParameters{}.freeCount);
  float occupiedCount = static_cast<float>(MappingParameters{}.occupiedCount);
  double gaussianQuantile = MappingParameters{}.gaussianQuantile;
  double minStdDev = MappingParameters{}.minStdDev;              // m
  double referenceStdDev = MappingParameters{}.referenceStdDev;  // m
  bool freeBeamLateralScaling = MappingParameters{}.freeBeamLateralScaling;
  float minOccupiedCount = static_cast<float>(MappingParameters{}.minOccupiedCount);

  static CameraSensorModelParameters from(const MappingParameters& parameters);
};

// What became of one scanline percept.
enum class PerceptUse : std::uint8_t {
  Obstacle,   // Gaussian at the percept, free beam up to it
  Free,       // free beam to the upper image edge
  Outlier,    // obstacle percept refused by the outlier filter: nothing drawn
  Partial,    // no base point: nothing drawn (6.1.6, last paragraph)
  TooFar,     // obstacle beyond max-obstacle-distance: only the free beam before it
  Hidden,     // behind a nearer obstacle (this frame's or the map's): only its free beam
  Uncertain,  // evidence (peak × ValueScaling) below min-occupied-count: only its beam
};
const char* toString(PerceptUse use);

// Per scanline, for pictures and tests: the beam as drawn (world frame; start == end when no
// beam was drawn; a shaded beam ends at the centre of the cell that stopped it) and the percept
// point.
struct ScanlineDecision {
  PerceptUse use = PerceptUse::Free;
  bool beamDrawn = false;
  bool shaded = false;  // the beam stopped at an obstacle found this frame
  Eigen::Vector2d beamStart = Eigen::Vector2d::Zero();
  Eigen::Vector2d beamEnd = Eigen::Vector2d::Zero();
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // percept point, world frame
};

struct SensorUpdateStats {
  int obstaclePercepts = 0;  // drawn as Gaussians
  int freePercepts = 0;
  int outliersFiltered = 0;
  int partialPercepts = 0;
  int tooFar = 0;
  int hidden = 0;     // obstacle percepts behind a nearer obstacle (step 2)
  int uncertain = 0;  // obstacle percepts whose peak × ValueScaling < min-occupied-count
  int beamsDrawn = 0;
  int beamsShaded = 0;
  int cellsOccupied = 0;  // cells updated by the Gaussians
  int cellsFree = 0;      // cells updated by the beams

  SensorUpdateStats& operator+=(const SensorUpdateStats& o);
};

class CameraSensorModel {
 public:
  explicit CameraSensorModel(const CameraModel& camera = CameraModel{},
                             const CameraSensorModelParameters& parameters = {});

  void setParameters(const CameraSensorModelParameters& parameters) { params_ = parameters; }
  const CameraSensorModelParameters& parameters() const { return params_; }
  const CameraModel& camera() const { return camera_; }

  // The reason a frame cannot be used (non-finite numbers, an unknown percept class, a negative
  // deviation, too many scanlines), or nullptr when it is fine. update() assumes a valid frame.
  static const char* validate(const CameraFrame& frame);

  // Draws the frame into `map` at the map's current UpdateIndex (the caller starts the frame
  // with map.beginFrame(), so that the aging after it skips exactly the cells updated here).
  // `valueScaling` (the localization reliability, 6.1.4) scales every update.
  //
  // Order, and the thesis sentence each step implements:
  // 1. Outlier filter: "An obstacle percept is only drawn using a Gaussian drawing if the
  //    preceding obstacle percept is closer than a threshold distance away" — the preceding
  //    percept is that of the previous scanline (in image order) and must itself be an obstacle
  //    percept. A refused percept is dropped as a whole: its free beam would run through the
  //    object whose side produced it (5.1a), and "outliers are not updated into the map".
  //    Obstacle percepts beyond max-obstacle-distance keep only their free beam, ending short of
  //    their Gaussian's radial extent; partial percepts are not drawn at all ("such obstacles
  //    are not updated into the grid map").
  // 2. The Gaussians of all trusted obstacle percepts, before any beam, so that this frame's
  //    obstacles are known when the beams are drawn ("a beam drawing will be interrupted, when a
  //    visited cell classifies itself as occupied and was already updated in the same
  //    iteration"). Where Gaussians of neighbouring scanlines overlap, a cell gets the largest of
  //    their weights, once ("enabling unique cell updates"). The Gaussians are drawn nearest
  //    first, and a percept whose line of sight from the robot crosses a Gaussian of a nearer
  //    percept of this frame or a cell the map holds occupied (more than its own radial extent
  //    plus max(filter distance, one cell) before it) is not drawn: "the
  //    robot never can see the space behind an obstacle", so such a point is no base point but the
  //    edge of an object seen in a tilted image column (5.1a) — these come in runs over
  //    neighbouring scanlines that the outlier filter passes, also when the object's own base is
  //    outside the image. An occupied cell that is wrong does not block for long: the refused
  //    percept's free beam runs through it. Like the beams' shading, this treats every obstacle as
  //    taller than the camera. Its free beam is drawn as for TooFar: the ground up to it was seen.
  //    Cells whose evidence (after ValueScaling) stays below min-occupied-count are left out,
  //    and a percept whose peak is below it (a Gaussian smeared by fast head motion, or a robot
  //    that hardly knows where it is) draws no Gaussian at all: "no walls are built up on fast
  //    pan movements, because in this case the angular standard deviation is high which is
  //    considered in the map update". With ValueScaling 0 nothing is drawn at all.
  // 3. A beam per scanline "from the projected start coordinates of its original scanline to
  //    the percept's own coordinate" with GridMapDrawingBeam, all cells free (the obstacle end
  //    is the Gaussian's), clipped at max-beam-length from the robot. Free percepts lie on the
  //    upper image edge, so their beams clear the whole scanline projection.
  SensorUpdateStats update(ObstacleGridMap& map, const CameraFrame& frame, const Pose2& worldTrobot,
                           float valueScaling);

  // The Gaussian of an obstacle percept at `pointRobot` (robot frame), in the world frame:
  // σ_radial, σ_lateral from the head-angle deviations projected to the ground (figure 6.4,
  // CameraModel::groundStdDev), each at least min-std-dev, as Σ₀ (6.23) rotated by the
  // percept's bearing in the world (6.24 as corrected): Σ = T_α Σ₀ T_αᵀ, α = β_r + bearing.
  Eigen::Matrix2d perceptCovariance(const Eigen::Vector2d& pointRobot, const HeadState& head,
                                    double robotHeading) const;
  // σ (radial, lateral) of a percept after the floor.
  Eigen::Vector2d perceptStdDev(const Eigen::Vector2d& pointRobot, const HeadState& head) const;
  // Count at the Gaussian's mean: occupied-count · min(1, σ_ref² / (σ₁σ₂)).
  float perceptPeak(const Eigen::Vector2d& stdDev) const;

  // Which obstacle percepts of a frame pass the outlier filter (step 1); one flag per scanline.
  static void outlierFilter(std::span<const ScanlinePercept> scanlines, double maxDistance,
                            std::vector<bool>& accepted);

  // The decisions of the last update, one per scanline.
  std::span<const ScanlineDecision> lastDecisions() const { return decisions_; }

 private:
  // Max-weight evidence of this frame's Gaussians (step 2), reused across frames.
  using EvidenceMap = GridMap<WrapperCell<float>>;
  void prepareScratch(const GridMapBase& geometry);

  // The steps of update(), in its order.
  // 1. A decision per scanline: the outlier filter and the percept's class.
  void classifyPercepts(std::span<const ScanlinePercept> scanlines, const Pose2& worldTrobot,
                        SensorUpdateStats& stats);
  // 2. The Gaussians of the trusted obstacle percepts, nearest first, into the evidence scratch,
  //    then once per cell into the map.
  void drawObstacleGaussians(ObstacleGridMap& map, const CameraFrame& frame,
                             const Pose2& worldTrobot, float valueScaling,
                             SensorUpdateStats& stats);
  void sortObstaclesNearestFirst(std::span<const ScanlinePercept> scanlines);
  // Whether a cell on the line from the robot to the percept, nearer to the robot than
  // `clearUpTo` cells, holds this frame's evidence or is occupied in the map.
  bool lineOfSightBlocked(const ObstacleGridMap& map, const Pose2& worldTrobot,
                          const Eigen::Vector2d& pointWorld, double clearUpTo) const;
  void applyEvidence(ObstacleGridMap& map, SensorUpdateStats& stats);
  // 3. A free beam per scanline.
  void drawBeams(ObstacleGridMap& map, const CameraFrame& frame, const Pose2& worldTrobot,
                 float valueScaling, SensorUpdateStats& stats);
  // Where a scanline's free beam ends (robot frame, before max-beam-length), or nothing when it
  // has none.
  std::optional<Eigen::Vector2d> freeBeamEnd(const ScanlinePercept& percept, PerceptUse use,
                                             const HeadState& head) const;
  // sqrt(χ²₂(gaussian-quantile)): a Gaussian's extent in σ.
  double quantileBound() const;

  CameraModel camera_;
  CameraSensorModelParameters params_;
  std::vector<ScanlineDecision> decisions_;
  std::vector<bool> accepted_;
  std::vector<std::uint32_t> order_;   // obstacle percepts, nearest first
  std::vector<EvidenceMap> evidence_;  // zero or one map (GridMap has no default constructor)
  std::vector<std::uint32_t> touched_;
};

// The beam from `start` to `end` (robot frame) cut where it leaves the disc of radius `range`
// about the robot: false when the beam starts outside it.
bool clipBeamToRange(const Eigen::Vector2d& start, Eigen::Vector2d& end, double range);

}  // namespace grid
