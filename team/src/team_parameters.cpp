#include "team/team_parameters.hpp"

namespace team {

grid::ParameterTable teamParameterTable(TeamParameters& p) {
  constexpr double kMm = 0.001;
  constexpr double kMs = 0.001;
  constexpr double kMm2 = 1e-6;
  grid::ParameterTable t;
  // Sharing. The rate divides (the interval is 1/rate), so it must not be 0.
  t.addNumber("share-rate", &p.shareRate, "Hz", 1.0, 0.05, 30.0,
              "shares per second when the bandwidth budget allows");
  t.addInteger("share-downsampling-factor", &p.shareDownsamplingFactor, 1, 16,
               "fine map cells per share cell along each axis");
  t.addInteger("share-max-downsampling-factor", &p.shareMaxDownsamplingFactor, 1, 32,
               "coarsest factor the bandwidth controller may use");
  t.addSwitch("share-fine-quantisation", &p.shareFineQuantisation,
              "256 quantisation levels instead of 11");
  t.addInteger("share-zstd-level", &p.shareZstdLevel, 1, 22, "zstd compression level of shares");
  t.addNumber("bandwidth-budget", &p.bandwidthBudget, "B/s", 1.0, 100.0, 125000.0,
              "bytes per second a robot may spend on shares");
  t.addNumber("share-max-clock-offset", &p.shareMaxClockOffset, "ms", kMs, 0.0, 10000.0,
              "largest teammate clock offset that is estimated and corrected");
  t.addNumber("share-max-clock-skew", &p.shareMaxClockSkew, "ms", kMs, 0.0, 10000.0,
              "how far ahead of its sender's estimated clock a share may be stamped");
  t.addNumber("share-clock-window", &p.shareClockWindow, "ms", kMs, 100.0, 600000.0,
              "receiver time over which a teammate's clock offset is estimated");
  t.addInteger("share-clock-confirm-shares", &p.shareClockConfirmShares, 2, 64,
               "consecutive shares that confirm a teammate's new clock base");
  t.addNumber("share-min-delay", &p.shareMinDelay, "ms", kMs, 0.0, 1000.0,
              "delay a teammate's fastest shares are taken to have had");
  // Fusion.
  t.addNumber("share-min-reliability", &p.shareMinReliability, "[0;1]", 1.0, 0.0, 1.0,
              "localization reliability a sender needs for its grid to be fused");
  t.addNumber("share-evidence-fraction", &p.shareEvidenceFraction, "[0;1]", 1.0, 0.0, 1.0,
              "a teammate's evidence counts as this fraction of an own observation");
  t.addNumber("share-cell-max-probability", &p.shareCellMaxProbability, "(0.5;1)", 1.0, 0.51,
              0.9999, "a teammate's cell value is bounded to [1 - this, this]");
  t.addNumber("team-evidence-max-probability", &p.teamEvidenceMaxProbability, "(0.5;1)", 1.0, 0.51,
              0.9999, "bound of the teammates' summed evidence, as a probability");
  // Team-aware gaze.
  t.addNumber("team-gaze-weight", &p.teamGazeWeight, "[0;4]", 1.0, 0.0, 4.0,
              "factor of the team evidence in the gaze's cell entropy (0: solo gaze)");
  t.addNumber("team-gaze-own-radius", &p.teamGazeOwnRadius, "mm", kMm, 0.0, 20000.0,
              "within this of the robot its own evidence alone sets the gaze's entropy");
  t.addNumber("team-gaze-own-ramp", &p.teamGazeOwnRamp, "mm", kMm, 1.0, 20000.0,
              "distance beyond team-gaze-own-radius over which team evidence fades in");
  // Opponents.
  t.addNumber("opponent-min-occupancy", &p.opponentMinOccupancy, "[0;1]", 1.0, 0.5, 1.0,
              "occupancy a cell needs to count as opponent evidence");
  t.addNumber("opponent-min-area", &p.opponentMinArea, "mm2", kMm2, 0.0, 1e7,
              "smallest unexplained cluster that is an opponent");
  t.addNumber("opponent-max-area", &p.opponentMaxArea, "mm2", kMm2, 1.0, 1e8,
              "largest unexplained cluster that is an opponent");
  t.addNumber("opponent-explained-margin", &p.opponentExplainedMargin, "mm", kMm, 0.0, 2000.0,
              "margin around the robot itself and static objects that explains obstacles");
  t.addNumber("opponent-measurement-std-dev", &p.opponentMeasurementStdDev, "mm", kMm, 1.0, 2000.0,
              "sigma0 of a cluster centroid's measurement noise sigma0 + k d");
  t.addNumber("opponent-measurement-std-dev-per-metre", &p.opponentMeasurementStdDevPerMetre,
              "mm/m", kMm, 0.0, 1000.0, "k of the measurement noise sigma0 + k d");
  t.addNumber("opponent-gate-chi-square", &p.opponentGateChiSquare, "1", 1.0, 0.1, 100.0,
              "largest squared Mahalanobis distance of an associated detection");
  t.addInteger("opponent-confirm-hits", &p.opponentConfirmHits, 1, 31,
               "detections within opponent-confirm-frames that confirm a track");
  t.addInteger("opponent-confirm-frames", &p.opponentConfirmFrames, 1, 31,
               "tracking frames in which opponent-confirm-hits detections confirm a track");
  t.addInteger("opponent-delete-misses", &p.opponentDeleteMisses, 1, 100,
               "tracking frames in a row a track is seen free before it is deleted");
  t.addNumber("opponent-track-max-age", &p.opponentTrackMaxAge, "ms", kMs, 1.0, 600000.0,
              "a track not detected for this long is dropped");
  t.addNumber("opponent-merge-distance", &p.opponentMergeDistance, "mm", kMm, 0.0, 5000.0,
              "tracks whose means come this close are merged");
  t.addNumber("opponent-teammate-std-dev", &p.opponentTeammateStdDev, "mm", kMm, 1.0, 5000.0,
              "sigma of a fresh shared teammate pose as a detection's position");
  t.addNumber("opponent-teammate-speed", &p.opponentTeammateSpeed, "mm/s", kMm, 0.0, 10000.0,
              "growth of a shared teammate pose's sigma with its age");
  t.addNumber("opponent-teammate-max-std-dev", &p.opponentTeammateMaxStdDev, "mm", kMm, 1.0,
              10000.0, "a teammate pose less certain than this explains no detection");
  t.addNumber("opponent-acceleration-std-dev", &p.opponentAccelerationStdDev, "mm/s2", kMm, 1.0,
              100000.0, "white acceleration of the opponents' constant-velocity model");
  t.addNumber("opponent-diameter", &p.opponentDiameter, "mm", kMm, 10.0, 2000.0,
              "footprint of an opponent in the DynamicMapObjectList");
  // Ball.
  t.addNumber("ball-acceleration-std-dev", &p.ballAccelerationStdDev, "mm/s2", kMm, 1.0, 100000.0,
              "white acceleration of the ball's constant-velocity model");
  // Team ball.
  t.addNumber("team-ball-velocity-std-dev", &p.teamBallVelocityStdDev, "mm/s", kMm, 0.0, 20000.0,
              "error of a teammate's ball velocity, grows its prediction");
  t.addNumber("team-ball-gate-probability", &p.teamBallGateProbability, "[0;1]", 1.0, 0.0, 0.999999,
              "chi-square gate probability beyond which a teammate's ball is an outlier");
  t.addNumber("team-ball-validity-decay-time", &p.teamBallValidityDecayTime, "ms", kMs, 1.0,
              600000.0, "time over which a teammate's ball loses its validity");
  t.addNumber("team-ball-own-min-validity", &p.teamBallOwnMinValidity, "[0;1]", 1.0, 0.0, 1.0,
              "own ball validity from which the own ball is used and gates the teammates'");
  return t;
}

}  // namespace team
