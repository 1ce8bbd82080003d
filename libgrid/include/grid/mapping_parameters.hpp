// Parameters of the occupancy grid map generation (thesis table 6.1, 6.2.2) with their
// documented defaults, plus the constants of the camera sensor model (6.1.6) and of pose
// settling (6.2.1) that the thesis leaves open; and the ParameterTable that binds them to the
// thesis' names and units (mm, ms) for YAML files and live changes.
#pragma once

#include "grid/grid_cell.hpp"
#include "grid/parameter_table.hpp"

namespace grid {

// SI units inside (m, s); the table converts from the thesis' mm and ms. Defaults are chosen for
// a KidSize robot with a 30 Hz webcam whose usable range is 3-4.5 m (camera_model.hpp), on the
// 7.4 m × 5.4 m carpet; the thesis gives the names but no values (figure 6.8 is a GUI).
struct MappingParameters {
  // --- Table 6.1 -------------------------------------------------------------------------
  // add-dynamic-model: merge the DynamicMapObjectList by Bayes into the OccupancyGridMap.
  bool addDynamicModel = true;
  // add-obstacles-map: start the OccupancyGridMap from a copy of the ObstacleGridMap (else from
  // "unknown", 0.5, so that only the object lists show).
  bool addObstaclesMap = true;
  // add-static-model: write the StaticMapObjectList (goals, poles) over the OccupancyGridMap.
  bool addStaticModel = true;
  // generate-obstacles-map: update the ObstacleGridMap from obstacle percepts.
  bool generateObstaclesMap = true;
  // generate-occupancy-map: compose the OccupancyGridMap every frame (else it keeps its last
  // content).
  bool generateOccupancyMap = true;
  // max-teammodel-age: data sent by teammates (their poses, shared grids, opponents they saw)
  // older than this leaves the DynamicMapObjectList. 3 s: team messages come at 2-5 Hz, so a
  // teammate is dropped after about ten lost messages, when it has likely moved a body length.
  double maxTeammodelAge = 3.0;  // s
  // clear-before-update: reset the ObstacleGridMap before each update, so it shows only the
  // current frame (the view of figure 6.5c; for inspecting the camera sensor model).
  bool clearBeforeUpdate = false;
  // do-aging: age every cell not updated in a frame (6.2, equation 6.2).
  bool doAging = true;
  // filter-max-obstacle-within-distance: an obstacle percept is drawn only when the preceding
  // scanline's obstacle percept lies within this distance (6.1.6). 200 mm: two neighbouring
  // scanlines (1° apart with 60 scanlines over 60°) on one object are a few cm apart even on a
  // box face seen at 30°, while a 5.1a outlier projects at least 0.5 m behind its object.
  double filterMaxObstacleWithinDistance = 0.2;  // m
  // keep-last-state: when generate-obstacles-map is off, keep the ObstacleGridMap as it was
  // (neither updated nor aged); off: clear it while updating is disabled.
  bool keepLastState = true;
  // max-age: t_max of 6.2, the age at which a cell not updated since is reset. 5 s: an active
  // gaze sweeps the surroundings in 2-3 s (7.4), so a cell is seen again well before it is
  // forgotten, while a robot that walked away is gone within a few steps of play. Kept on the
  // report's seeds: 8 s adds 1 point of field observed for the standing robot (table 7.6) and
  // 9 for the walking one (7.7), but leaves an opponent's old place 2.4 m behind it.
  double maxAge = 5.0;  // s
  // max-beam-length: cells farther than this from the robot are not updated as free. 3.5 m, the
  // reach of max-obstacle-distance: free space is claimed exactly as far as an obstacle there
  // would still be drawn to contradict it (a longer beam would mark free the noisy base point of
  // an undrawn obstacle), and a webcam pixel covers ~10-15 cm on the ground there, two to three
  // cells. Chosen on the report's seeds (gridgaze-eval-sweep, 5 seeds, max-age 5 s): against
  // 3 m, field observed of active gaze 64 -> 74 % (table 7.6) and 70 -> 78 % (7.7), the team's
  // union 81 -> 88 %; 7.3's occupied and free σ within 1 mm (seed spread 5-12 mm), no phantom
  // (7.2); ball validity of active gaze 2 points lower (more far cells to look at).
  double maxBeamLength = 3.5;  // m
  // max-obstacle-distance: obstacle percepts farther than this are not drawn as occupied (their
  // free beam still is). 3.5 m: a 0.5 m high camera sees a base point at 3.5 m under 8°, where
  // 0.3° of tilt error already moves it by 0.35 m.
  double maxObstacleDistance = 3.5;  // m

  // --- Extra keys the thesis leaves open ------------------------------------------------------
  // map-resolution: cell edge of both grid maps (5 cm, the resolution of 7.1-7.3).
  double resolution = 0.05;  // m
  // max-count: c_max of CountGridCell (6.5), whose default says why.
  double maxCount = CountGridCell::kDefaultMaxCount;
  // thesis-occupancy: the CountGridCell of the thesis exactly, occupancy (6.3) the ratio of the
  // counts and reliability back to 1 on any update, for reproducing its experiments. Off: the
  // Beta-prior cell of prior-count (grid_cell.hpp), where one faint count is not certainty.
  // Default on, for now: with the Beta cell a restarted mapper took 9-12 s instead of 1.6 s to
  // show its pole again (tests/services/faults_test.cpp, on loopback), and 7.6/7.7's field
  // observed fell by 1.3-1.9 points; until that is understood the thesis' cell stays the default.
  bool thesisOccupancy = true;
  // prior-count: a, the pseudo-count a Beta-prior CountGridCell adds to each counter (counts, the
  // unit of c_max and of free-count/occupied-count). 1, the uniform (Laplace) prior: a cell needs
  // about one full-weight observation (free-count, occupied-count) to read free (1/3) or occupied
  // (2/3), a glimpse of count 0.05 leaves it at 0.4994, and c_max bounds it to [1/12, 11/12].
  // 0 would be (6.3) again; thesis-occupancy is that cell. Measured against the thesis' cell
  // (gridgaze-eval, 5 seeds): no phantom (7.2), 7.3's σ within 1.5 mm, ball validity +1.2/+1.6
  // points, field observed −1.3 (table 7.6) and −1.9 (7.7) points: a well-known free cell keeps
  // 0.41 bit, so the gaze weighs known ground more. 0.5 (Jeffreys) was closer on one seed.
  double priorCount = CountGridCell::kDefaultPriorCount;
  // max-trusted-distance: d_max of the beam's linear measurement reliability (6.9). 5 m, beyond
  // the longest beam, so that a free cell at max-beam-length still counts 0.4.
  double maxTrustedDistance = 5.0;  // m
  // free-count: count a beam adds to a free cell at the robot (before 6.9 and ValueScaling).
  double freeCount = 1.0;
  // occupied-count: count at the mean of an obstacle percept's Gaussian (before ValueScaling).
  double occupiedCount = 1.0;
  // gaussian-quantile: χ²₂ probability of the ellipse an obstacle Gaussian is drawn over (6.21).
  // 0.95: cells out to 2.45 σ, where the Gaussian weight has fallen to 0.05.
  double gaussianQuantile = 0.95;
  // min-std-dev: floor of both σ of an obstacle percept's Gaussian. A head at rest has σ ≈ 0
  // and Σ would be singular; half a cell (25 mm) keeps the ellipse at least one cell wide.
  double minStdDev = 0.025;  // m
  // reference-std-dev: a Gaussian no wider than this (geometric mean of its σ) gets the full
  // occupied-count at its mean; a wider one, peak·σ_ref²/(σ₁σ₂), spreads the same evidence over
  // its larger area. This is 6.1.6's "cells are updated with higher uncertainty" on fast head
  // movements: a smeared percept must not build a wall (4.2). 50 mm (one cell): a percept of a
  // head at rest out to 2.4 m keeps the full count.
  double referenceStdDev = 0.05;  // m
  // free-beam-lateral-scaling: a free beam's cell d from the robot counts min(1, σ_ref/σ_lat(d))
  // of its count, σ_lat(d) = d·tan σ_pan the cross-ray deviation there (6.1.6's head-angle σ), as
  // an obstacle percept's Gaussian peak falls with its width. An image and its beams are turned
  // by the same head-angle error as its percepts; on a fast pan (4 rad/s: σ_pan ≈ 0.1 rad, σ_lat
  // 0.13 m at 1.3 m) a thin pole's percepts are refused as uncertain while the full-count beams
  // of the scanlines beside it, turned across it, clear its cells: a robot's own pole 1.3 m ahead
  // was then in its OccupancyGridMap in 15-17 % of compositions (services-test scenario; 40-52 %
  // with the scaling). A head at rest (σ_pan ≈ 0.01 rad) keeps full beams out to 5 m.
  bool freeBeamLateralScaling = true;
  // min-occupied-count: a cell takes occupied evidence from a Gaussian only when it reaches this
  // count (after ValueScaling, so a poorly localized robot marks less or nothing); a percept whose
  // peak is below it draws no Gaussian. 0.2 keeps a sharp Gaussian out to 1.8 σ and drops a
  // percept whose σ₁σ₂ exceeds five times σ_ref² (e.g. 0.25 m laterally by 0.05 m radially, a
  // base point at 2.4 m while the head pans at 2.8 rad/s). With the thesis' cell one faint count
  // made a cell occupied (6.3 is a ratio); the Beta prior stops that, but not the faint tails of
  // a pole seen at 30 Hz adding up over frames into a wider occupied blob: at 0 (no cut), 7.3's
  // occupied σ grows 47 -> 56 mm (experiment 2) and the free-edge σ 71 -> 88 / 87 -> 116 /
  // 60 -> 91 mm (experiments 1-3), whatever the prior (0.25-2 counts), and the sensor model
  // draws 3-6 times the cells (gridgaze-eval --quick). So it stays. Chosen on the figure 7.2
  // scenario: with 0.1 objects stay mapped as well but smeared tails come closer to walls.
  double minOccupiedCount = 0.2;
  // pose-settle-time: after a localization jump (6.2.1) map updates stay suspended until the
  // pose has been consistent (no frame-to-frame step beyond pose-jump-distance/-angle) this
  // long. 1 s: a particle filter settles within a few updates at 30 Hz.
  double poseSettleTime = 1.0;  // s
  // pose-jump-distance / pose-jump-angle: a frame-to-frame change of the pose estimate beyond
  // these counts as a jump even when the localization does not flag it. A KidSize robot walks
  // at most 0.3 m/s, 1 cm per frame; 0.3 m and 0.5 rad are far beyond walking and odometry.
  double poseJumpDistance = 0.3;  // m
  double poseJumpAngle = 0.5;     // rad
  // draw-ball: draw the ball of the DynamicMapObjectList into the OccupancyGridMap. Off as in
  // the thesis, where the dynamic list draws teammates only (6.2, figure 6.7c); the ball is in
  // the list for its entropy (6.3.1) either way.
  bool drawBall = false;
  // teammate-diameter: footprint of a teammate in the DynamicMapObjectList.
  double teammateDiameter = 0.4;  // m
};

// Binds every field of `parameters` to its thesis name and unit with the allowed range; the
// table stores pointers into `parameters`, which must outlive it.
ParameterTable mappingParameterTable(MappingParameters& parameters);

// The prototype cell of an ObstacleGridMap for these parameters (c_max, and the prior unless
// thesis-occupancy).
inline CountGridCell obstacleCell(const MappingParameters& parameters) {
  return CountGridCell(
      static_cast<float>(parameters.maxCount),
      parameters.thesisOccupancy ? 0.0F : static_cast<float>(parameters.priorCount));
}

}  // namespace grid
