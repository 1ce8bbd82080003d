// Parameters of team map sharing and fusion (thesis 8.1: exchange of down-sampled maps, opponent
// modelling, prediction) with their documented defaults, and the ParameterTable binding them to
// names and units for config/team.yaml. max-teammodel-age and teammate-diameter are not
// repeated here: they are table 6.1 / mapping keys (grid::MappingParameters).
#pragma once

#include "grid/parameter_table.hpp"

namespace team {

// SI inside (m, s, bytes); the table converts from the file's mm, ms, mm/s².
struct TeamParameters {
  // --- Sharing (8.1: "down- and up-sampling of maps") ----------------------------------------
  // share-rate: shares per second when the budget allows. 2 Hz: a teammate's obstacles move at
  // most 0.15 m between shares (0.3 m/s walking), less than one 20 cm share cell.
  double shareRate = 2.0;  // Hz
  // share-downsampling-factor: fine cells per share cell along each axis. 4 turns the 5 cm map
  // into 20 cm cells (37 × 27 on the carpet, 999 cells): a KidSize robot (≥ 0.3 m wide) still
  // covers at least one share cell, and a whole share compresses to a few hundred bytes.
  int shareDownsamplingFactor = 4;
  // share-max-downsampling-factor: the coarsest factor the bandwidth controller may fall back to
  // (8: 40 cm cells, about a robot's footprint) before it lowers the rate.
  int shareMaxDownsamplingFactor = 8;
  // share-fine-quantisation: 256 levels (value = octet/255, error ≤ 1/255,
  // GRID_ENCODING_UINT8_ZSTD) instead of the 11 levels of quantisation.hpp (error ≤ 0.05). Off: 11
  // levels compress to about half the bytes and keep every cell's free/occupied/unknown class
  // exactly.
  bool shareFineQuantisation = false;
  // share-zstd-level: zstd compression level. 19: a 1 kB grid compresses in well under a
  // millisecond even at high levels, and at 2 Hz the time does not matter; the bytes do.
  int shareZstdLevel = 19;
  // bandwidth-budget: bytes per second a robot may spend on shares (whole DDS samples, header
  // included). 1250 B/s = 10 kbit/s = 1 % of the Humanoid League's 1 Mbit/s per robot.
  double bandwidthBudget = 1250.0;  // B/s
  // share-max-clock-skew: a share stamped this far in the receiver's future is still accepted
  // (robots' clocks are synchronised to a few ms; 100 ms leaves room for a bad NTP step).
  double shareMaxClockSkew = 0.1;  // s

  // --- Fusion ---------------------------------------------------------------------------------
  // share-min-reliability: a share whose sender's localization reliability is below this is not
  // fused (its pose is still shown): a grid built under a wrong pose puts obstacles in wrong
  // places, which is worse than no grid. 0.3, the gaze's "localization lost" threshold.
  double shareMinReliability = 0.3;
  // share-own-evidence-exponent k: a share cell's weight is multiplied by (1 − c)^k where
  // c = |2p − 1| is the confidence of the receiver's own value in that cell. The robot's own
  // 5 cm observation beats a teammate's 20 cm block where it has one; where it has none (c = 0)
  // the teammate counts fully. 0 turns this off (plain Bayes merge).
  int shareOwnEvidenceExponent = 2;

  // --- Team-aware gaze (beyond the thesis) ----------------------------------------------------
  // team-coverage-weight w: a cell a teammate observed with confidence c in a share of weight s
  // has its entropy multiplied by 1 − w·s·c (team_coverage.hpp). 0.5: a cell a teammate sees
  // right now is worth half a cell nobody sees; 0 turns team-aware gaze off.
  double teamCoverageWeight = 0.5;  // [0;1]

  // --- Opponents (8.1: "opponent modeling") ---------------------------------------------------
  // opponent-min-occupancy: cells above this count as obstacle evidence for opponents.
  double opponentMinOccupancy = 0.7;  // [0;1]
  // opponent-min-area / -max-area: a cluster of unexplained cells is an opponent when its area
  // lies between these. 0.0075 m² = three 5 cm cells (a robot's visible arc is 6-12 cells);
  // 0.5 m² is twice a blurred 0.4 m footprint, larger blobs are walls, not robots.
  double opponentMinArea = 0.0075;  // m²
  double opponentMaxArea = 0.5;     // m²
  // opponent-explained-margin: occupied cells within this of a teammate's footprint, the robot
  // itself or a static object are explained by them. 150 mm: pose error plus percept blur.
  double opponentExplainedMargin = 0.15;  // m
  // opponent-gate-distance: a detection farther than this from a track's prediction starts a
  // new track. 0.5 m: more than a robot moves between frames, less than two robots' spacing.
  double opponentGateDistance = 0.5;  // m
  // opponent-confirm-hits: detections before a track becomes a map object (filters blips).
  int opponentConfirmHits = 3;
  // opponent-track-max-age: a track not seen for this long is dropped. 2 s, below the 3 s
  // max-teammodel-age, because an opponent keeps walking.
  double opponentTrackMaxAge = 2.0;  // s
  // opponent-measurement-std-dev: σ of a cluster centroid. 100 mm: the centroid of the visible
  // arc lies up to a radius (0.2 m) before the robot's centre.
  double opponentMeasurementStdDev = 0.1;  // m
  // opponent-acceleration-std-dev: white acceleration of the constant-velocity model (a KidSize
  // robot starts and stops within about a second at 0.3 m/s).
  double opponentAccelerationStdDev = 0.5;  // m/s²
  // opponent-diameter: footprint of an opponent object.
  double opponentDiameter = 0.4;  // m

  // --- Ball prediction (8.1: "predict future states ... based on a system model") ------------
  // ball-acceleration-std-dev: white acceleration of the constant-velocity ball model. 1 m/s²:
  // it has to cover the ball's rolling friction (0.6 m/s² in the simulated world), which the
  // model does not know; with 0.6 the velocity lags a rolling ball more and a 0.3 s prediction
  // is 2 cm worse on average (kalman_filter_test); the world's own ball model uses 1 m/s² too.
  double ballAccelerationStdDev = 1.0;  // m/s²

  // --- Team ball (team_ball.hpp) --------------------------------------------------------------
  // team-ball-velocity-std-dev σv: the error of a teammate's ball velocity, which its share does
  // not carry a covariance for; its prediction over dt grows by σv²·dt². 0.3 m/s: the world's
  // ball filter starts a velocity at 1 m/s and brings it to a few tenths within half a second of
  // 30 Hz percepts, and the rolling friction (0.6 m/s²) the model ignores adds 0.15 m/s over the
  // 0.25 s a share is old on average at 2 Hz.
  double teamBallVelocityStdDev = 0.3;  // m/s
  // team-ball-gate-probability p: a teammate's ball whose squared Mahalanobis distance from the
  // reference exceeds χ²₂(p) = −2·ln(1 − p) is an outlier. 0.99: 9.21, about 3 σ; a teammate that
  // sees another ball (or has a wrong pose) is refused, one within its stated error is not.
  double teamBallGateProbability = 0.99;  // [0;1)
  // team-ball-validity-decay-time T: a teammate's ball loses validity dt/T with its age, as the
  // own ball model does while unseen (the world's validity-decay-time, 3 s).
  double teamBallValidityDecayTime = 3.0;  // s
  // team-ball-own-min-validity: the own ball takes part in the team ball (and is the gate's
  // reference) from this validity on, and below it the gaze and the report use the team ball
  // when that is more valid. 0.5: seen within the last 1.5 s; an older own ball gives way to a
  // fresher teammate's, while a recent own one keeps priority over every teammate's.
  double teamBallOwnMinValidity = 0.5;  // [0;1]

  bool operator==(const TeamParameters&) const = default;
};

// Binds every field of `parameters` to its name, unit and range; the table stores pointers into
// `parameters`, which must outlive it. Load a file with grid::loadParameterFile(table, path).
grid::ParameterTable teamParameterTable(TeamParameters& parameters);

}  // namespace team
