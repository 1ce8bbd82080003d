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
  t.addNumber("share-max-clock-skew", &p.shareMaxClockSkew, "ms", kMs, 0.0, 10000.0,
              "how far in the future a share may be stamped");
  // Fusion.
  t.addNumber("share-min-reliability", &p.shareMinReliability, "[0;1]", 1.0, 0.0, 1.0,
              "localization reliability a sender needs for its grid to be fused");
  t.addInteger("share-own-evidence-exponent", &p.shareOwnEvidenceExponent, 0, 8,
               "k of the (1 - c)^k weight that lets the own map win where it is confident");
  // Team-aware gaze.
  t.addNumber("team-coverage-weight", &p.teamCoverageWeight, "[0;1]", 1.0, 0.0, 1.0,
              "entropy reduction of cells teammates observe");
  // Opponents.
  t.addNumber("opponent-min-occupancy", &p.opponentMinOccupancy, "[0;1]", 1.0, 0.5, 1.0,
              "occupancy a cell needs to count as opponent evidence");
  t.addNumber("opponent-min-area", &p.opponentMinArea, "mm2", kMm2, 0.0, 1e7,
              "smallest unexplained cluster that is an opponent");
  t.addNumber("opponent-max-area", &p.opponentMaxArea, "mm2", kMm2, 1.0, 1e8,
              "largest unexplained cluster that is an opponent");
  t.addNumber("opponent-explained-margin", &p.opponentExplainedMargin, "mm", kMm, 0.0, 2000.0,
              "margin around teammates and static objects that explains obstacles");
  t.addNumber("opponent-gate-distance", &p.opponentGateDistance, "mm", kMm, 10.0, 5000.0,
              "largest distance between a track's prediction and its detection");
  t.addInteger("opponent-confirm-hits", &p.opponentConfirmHits, 1, 100,
               "detections before a track becomes a map object");
  t.addNumber("opponent-track-max-age", &p.opponentTrackMaxAge, "ms", kMs, 1.0, 600000.0,
              "a track not detected for this long is dropped");
  t.addNumber("opponent-measurement-std-dev", &p.opponentMeasurementStdDev, "mm", kMm, 1.0, 2000.0,
              "standard deviation of a cluster's centroid");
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
