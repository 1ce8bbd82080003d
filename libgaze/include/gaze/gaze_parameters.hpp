// GazeParameters: table 6.2 (thesis 6.3.5) under its names and units, plus the choices the
// thesis leaves open, each with its default and why.
#pragma once

#include <string>

#include "grid/parameter_table.hpp"

namespace gaze {

// SI inside (m, rad, s); the ParameterTable converts from the thesis' units (mm, rad, ms).
struct GazeParameters {
  // --- Table 6.2 -------------------------------------------------------------------------
  bool addDynamicModel = true;     // add-dynamic-model
  bool addObstaclesMap = true;     // add-obstacles-map
  bool addStaticModel = true;      // add-static-model
  bool generateEntropyMap = true;  // generate-entropy-map
  // simulator-mode: localization reliability and ball validity are inverted before coupling,
  // so that landmark and ball entropy show in a simulator whose models are always perfect.
  // Off: the simulated world of gridgaze models both reliabilities.
  bool simulatorMode = false;
  // number-of-particles: the free particles of 6.3.3 (the ball and front particles come on
  // top). 10 keeps FOVE cheap (it is linear in n) and leaves room for distinct regions at a
  // min-particle-dist of 0.4 m; figure 6.11 shows n = 5.
  int numberOfParticles = 10;
  double particleStartMaxDist = 0.5;  // particle-start-max-dist, m: seed scatter around the ball
  // cost-max-pan-angle β_cost (6.31): a gaze turning the head by this much gets weight 0; the far
  // side is reached in two steps (config/gaze.yaml gives the measured reason).
  double costMaxPanAngle = 1.5;
  // cost-max-tilt-dist d_cost (6.30): a change of focus distance by this much gets weight 0.
  double costMaxTiltDist = 3.5;
  double minParticleDist = 0.4;  // min-particle-dist, m
  // particle-weight-threshold: cells weighted below it are not offered to the particles.
  double particleWeightThreshold = 0.02;
  double priorityBall = 1.0;       // priority-ball
  double priorityLandmarks = 0.5;  // priority-landmarks
  double priorityTeammodel = 0.3;  // priority-teammodel
  // search-max-viewpoint-dist d_space (6.26): below the camera's 4.5 m maximum distance.
  double searchMaxViewpointDist = 4.0;
  // search-opening-angle β_space (6.27): beyond the ±1.9 rad pan limit, so that a gaze at the
  // limit still counts, falling linearly to 0.
  double searchOpeningAngle = 2.6;

  // --- Extras (not in table 6.2) ---------------------------------------------------------
  // entropy-lookup-table: 2.20 through the LUT of 7.1 (off: the exact function).
  bool entropyLookupTable = true;
  // use-fove: rank candidates by field of view entropy (6.3.4); off: by the particle order
  // 6.34 alone (the "without FOVE" run of 7.5).
  bool useFove = true;
  // fove-gaussian-weight: weight exp(−Δ²/2) instead of 6.36's clamped 1 − Δ.
  bool foveGaussianWeight = false;
  double priorityOpponents = 0.0;  // priority-opponents: "planned for the future" (6.3.1)
  // ball-particle-min-validity: the ball is "reliable" (6.3.3) and gets its own particle.
  double ballParticleMinValidity = 0.3;
  // front-particle-distance: the particle "in front of the robot" (6.3.3), 0 switches it off.
  double frontParticleDistance = 0.6;
  // particle-block-size: cells are offered to the particles as each block's best cell; 0 (or a
  // cell) offers every cell. 200 mm: half the min-particle-dist, 4 × 4 cells at 5 cm, a 16th of
  // the bearings to compute (ParticleOptions::blockSize).
  double particleBlockSize = 0.2;
  // Inhibition of return (end of 6.3.4): a negative entropy Gaussian at every used target.
  bool inhibitionOfReturn = true;  // inhibition-of-return
  double iorEntropy = 0.6;         // ior-entropy, bits at the mark when fresh
  double iorMaxAge = 4.0;          // ior-max-age, s: linear decay to 0 (like 6.2's aging)
  double iorRadius = 0.35;         // ior-radius, m: one σ of the mark
  // Body exclusion (8.1): gaze directions showing mostly the robot's shoulders. The two angles
  // put a shoulder 0.1 m beside the neck into the lower half of a 46° image.
  bool excludeBody = true;    // exclude-body
  double bodyMinPan = 1.2;    // body-min-pan, rad: |pan| from which a shoulder is seen
  double bodyMinTilt = 0.75;  // body-min-tilt, rad: tilt from which it fills the image
  // Target switching (6.3.4: "after finishing the last movement").
  double targetReachedAngle = 0.06;  // target-reached-angle, rad, in pan and in tilt
  // target-dwell-time, s at the target before the next. 0: the frame whose head angles show
  // the target reached has its image in the map already, so the next target is chosen at once
  // (config/gaze.yaml gives the measured reason).
  double targetDwellTime = 0.0;
  double targetTimeout = 1.5;  // target-timeout, s: give up a target not reached
  // Fallback rule (6.3.1), with hysteresis so that behaviours do not flicker.
  double localizationLostReliability = 0.3;       // localization-lost-reliability
  double localizationRecoveredReliability = 0.5;  // localization-recovered-reliability
  double ballLostValidity = 0.1;                  // ball-lost-validity
  double ballRecoveredValidity = 0.8;             // ball-recovered-validity
};

// Registers every field of `parameters` in `table` under its name, unit and range.
void addGazeParameters(grid::ParameterTable& table, GazeParameters& parameters);
// Reads a YAML file of gaze parameters (all or nothing; throws grid::ParameterError naming
// every bad key and its allowed range). `section` empty: the whole file is the table.
GazeParameters loadGazeParameters(const std::string& path, const std::string& section = "",
                                  const GazeParameters& defaults = {});

}  // namespace gaze
