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
  // share-max-clock-offset: the largest offset between a teammate's clock and the receiver's
  // that ClockOffsets (clock_offset.hpp) estimates and corrects; a teammate further off is not
  // heard (clock_offset). Synchronised Humanoid League robots are tens to a couple of hundred
  // ms apart (the multi-host test runs them ±0.3 s apart); 0.5 s covers that with room and is
  // still a sixth of max-teammodel-age, so that a share no clock can explain is refused.
  double shareMaxClockOffset = 0.5;  // s
  // share-max-clock-skew: how far a share may be stamped ahead of its sender's clock as
  // estimated (the offset estimate is the window's fastest shares, so a faster one is jitter)
  // before it is refused as from_future; also the spread of a candidate clock base's shares.
  // 100 ms: well above LAN/WiFi jitter of a few ms, three frames at 30 Hz.
  double shareMaxClockSkew = 0.1;  // s
  // share-clock-window: the offset estimate is taken over the shares of this much of the
  // receiver's clock. 10 s: 20 shares at 2 Hz, enough for the fastest to be nearly
  // delay-free, while two quartz clocks drift apart by at most 0.5 ms in it (50 ppm).
  double shareClockWindow = 10.0;  // s
  // share-clock-confirm-shares: consecutive shares that must agree on a teammate's new clock
  // base (it restarted, its time service stepped) before it replaces the old one. 3: 1.5 s at
  // 2 Hz, while one hostile or glitched share, or two, never move the estimate.
  int shareClockConfirmShares = 3;
  // share-min-delay m: the delay a teammate's fastest shares are taken to have had, added to the
  // age d − o (clock_offset.hpp), since the offset estimate o cannot tell the clock offset from
  // the least delay. One frame at 30 Hz: a mapper fuses a share no earlier than its first frame
  // after the share's stamp, in one process exactly one frame later, so the ages there are the
  // same as on one clock; across hosts the least delay is 0 to 1 frame plus the link's ms.
  double shareMinDelay = 1.0 / 30.0;  // s

  // --- Fusion ---------------------------------------------------------------------------------
  // share-min-reliability: a share whose sender's localization reliability is below this is not
  // fused (its pose is still shown): a grid built under a wrong pose puts obstacles in wrong
  // places, which is worse than no grid. 0.3, the gaze's "localization lost" threshold.
  double shareMinReliability = 0.3;
  // share-evidence-fraction f: a teammate's evidence counts as f of an own observation. A fresh
  // share of a fully localized teammate holding log-odds l in a cell adds f·l to the receiver's
  // log-odds there (team_fusion.hpp); age and reliability scale it further. 0.5: a share cell
  // is a 20 cm block (4 × 4 of the receiver's 5 cm cells, of which the teammate may have seen
  // only some), quantised to 11 levels, up to a share period old, and placed under the sender's
  // pose error as well as the receiver's; so it is worth about half the robot's own view of the
  // same cell. 0 turns team fusion off (the map and the gaze are then each robot's own).
  double shareEvidenceFraction = 0.5;  // [0;1]
  // share-cell-max-probability: a teammate's cell value is bounded to [1 − this, this] before its
  // log-odds are taken. 0.95: the 11 quantisation levels say 0 for anything below 0.05, so a
  // shared 0 means "below 0.05", not certainty (|l| ≤ 2.94).
  double shareCellMaxProbability = 0.95;  // (0.5;1)
  // team-evidence-max-probability: the teammates' summed evidence is clamped, once, to the
  // log-odds of [1 − this, this]. 0.99 (|L| ≤ 4.6): three agreeing fresh teammates may make a
  // cell the robot has not seen well known, and none can outweigh a cell the robot itself has
  // seen many times (the own ObstacleGridMap reaches 0.999).
  double teamEvidenceMaxProbability = 0.99;  // (0.5;1)

  // --- Team-aware gaze (beyond the thesis; team_coverage.hpp) ---------------------------------
  // team-gaze-weight w: the gaze's entropy of cell i is H(σ(logit(p_own) + w·g_i·L_i)), the
  // fused cell's entropy (L_i the team evidence above; g_i the own-priority ramp below). 1: the
  // gaze sees the cell as the fused OccupancyGridMap holds it; 0 turns team-aware gaze off (each
  // robot's gaze works from its own map).
  double teamGazeWeight = 1.0;  // [0;4]
  // team-gaze-own-radius r0 and team-gaze-own-ramp Δr: near the robot its own evidence keeps
  // priority in the gaze: g_i = clamp((d_i − r0)/Δr, 0, 1) with d_i the cell's distance from the
  // robot. 1 m: the front the report measures (1 m, ±60°), and 3 s of walking at 0.3 m/s, i.e.
  // every cell the robot may walk into before a share it could rely on instead ages out
  // (max-teammodel-age 3 s); 0.5 m: a smooth hand-over, no entropy step the particles would
  // cluster on.
  double teamGazeOwnRadius = 1.0;  // m
  double teamGazeOwnRamp = 0.5;    // m

  // --- Opponents (8.1: "opponent modeling") ---------------------------------------------------
  // opponent-min-occupancy: cells above this count as obstacle evidence for opponents.
  double opponentMinOccupancy = 0.7;  // [0;1]
  // opponent-min-area / -max-area: a cluster of unexplained cells is an opponent when its area
  // lies between these. 0.0075 m² = three 5 cm cells (a robot's visible arc is 6-12 cells);
  // 0.5 m² is twice a blurred 0.4 m footprint, larger blobs are walls, not robots.
  double opponentMinArea = 0.0075;  // m²
  double opponentMaxArea = 0.5;     // m²
  // opponent-explained-margin: occupied cells within this of the robot itself or a static
  // object are explained by them (teammates are told apart by their poses, below). 150 mm: pose
  // error plus percept blur.
  double opponentExplainedMargin = 0.15;  // m
  // opponent-measurement-std-dev σ0 and opponent-measurement-std-dev-per-metre k: a cluster
  // centroid at distance d from the robot has R = (σ0 + k·d)²·I. σ0 = 100 mm: the centroid of
  // the visible arc lies 2r/π ≈ 0.13 m before the centre of an r = 0.2 m robot; k = 50 mm/m:
  // percept and pose errors grow with distance (6.1.6's head-angle errors project further).
  double opponentMeasurementStdDev = 0.1;           // m
  double opponentMeasurementStdDevPerMetre = 0.05;  // m/m
  // opponent-gate-chi-square: a detection is associated with a track only if its squared
  // Mahalanobis distance νᵀ·S⁻¹·ν (S = P + R) is at most this. 9.21: χ² with 2 degrees of
  // freedom at 99 %.
  double opponentGateChiSquare = 9.21;
  // opponent-confirm-hits N of opponent-confirm-frames M: a track becomes a map object once it
  // was detected in N of its last M tracking frames (filters blips; a tentative track that can
  // no longer reach N hits is deleted). 3 of 5 at the 10 Hz tracking rate: 0.3-0.5 s.
  int opponentConfirmHits = 3;
  int opponentConfirmFrames = 5;
  // opponent-delete-misses: a track whose predicted position the robot has just seen free
  // (cells of its own ObstacleGridMap updated since the last tracking frame, all free) this many
  // tracking frames in a row is deleted: in view, it should have been seen and was not.
  int opponentDeleteMisses = 2;
  // opponent-track-max-age: a track out of view is dropped this long after its last detection.
  // 2 s, below the 3 s max-teammodel-age, because an opponent keeps walking.
  double opponentTrackMaxAge = 2.0;  // s
  // opponent-merge-distance: two tracks whose means come this close are one robot (two robots'
  // centres are at least 0.4 m apart); the one with more evidence is kept.
  double opponentMergeDistance = 0.25;  // m
  // opponent-teammate-std-dev σt, opponent-teammate-speed v and opponent-teammate-max-std-dev:
  // a detection is a teammate when its Mahalanobis distance to a teammate's shared pose is
  // within the gate, with the pose's covariance σ²·I, σ² = σt² + (v·age)², grown with the
  // pose's age. σt = 150 mm: the arc centroid's offset from the centre plus pose error; v =
  // 0.25 m/s, a KidSize robot's walking speed. A pose with σ above the maximum (300 mm: a pose
  // 1.04 s old, two share periods of 0.5 s) no longer tells where the teammate is and explains
  // nothing.
  double opponentTeammateStdDev = 0.15;    // m
  double opponentTeammateSpeed = 0.25;     // m/s
  double opponentTeammateMaxStdDev = 0.3;  // m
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
