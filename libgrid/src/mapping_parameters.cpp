#include "grid/mapping_parameters.hpp"

namespace grid {

ParameterTable mappingParameterTable(MappingParameters& p) {
  constexpr double kMm = 0.001;  // thesis unit mm → m
  constexpr double kMs = 0.001;  // thesis unit ms → s
  ParameterTable t;
  // Table 6.1, in its order.
  t.addSwitch("add-dynamic-model", &p.addDynamicModel,
              "enables adding DynamicMapObjectList into OccupancyGridMap");
  t.addSwitch("add-obstacles-map", &p.addObstaclesMap,
              "enables adding ObstacleGridMap into OccupancyGridMap");
  t.addSwitch("add-static-model", &p.addStaticModel,
              "enables adding StaticMapObjectList into OccupancyGridMap");
  t.addSwitch("generate-obstacles-map", &p.generateObstaclesMap,
              "enables updating ObstacleGridMap");
  t.addSwitch("generate-occupancy-map", &p.generateOccupancyMap,
              "enables generating OccupancyGridMap");
  t.addNumber("max-teammodel-age", &p.maxTeammodelAge, "ms", kMs, 0.0, 600000.0,
              "defines max age of pose data from team mates");
  t.addSwitch("clear-before-update", &p.clearBeforeUpdate,
              "enables clearing ObstacleGridMap before updating");
  t.addSwitch("do-aging", &p.doAging, "enables aging");
  t.addNumber("filter-max-obstacle-within-distance", &p.filterMaxObstacleWithinDistance, "mm", kMm,
              0.0, 10000.0, "max distance within two following obstacle percepts");
  t.addSwitch("keep-last-state", &p.keepLastState,
              "enables saving last state of ObstacleGridMap when updating is disabled");
  // t_max divides in 6.2, so it must not be 0.
  t.addNumber("max-age", &p.maxAge, "ms", kMs, 1.0, 600000.0, "max age of non-updated cells");
  t.addNumber("max-beam-length", &p.maxBeamLength, "mm", kMm, 0.0, 20000.0,
              "maximal distance where a cell will updated as free");
  t.addNumber("max-obstacle-distance", &p.maxObstacleDistance, "mm", kMm, 0.0, 20000.0,
              "maximal distance where a cell will updated as occupied");
  // Extra keys (see mapping_parameters.hpp for the reasons behind each default).
  t.addNumber("map-resolution", &p.resolution, "mm", kMm, 10.0, 500.0,
              "cell edge of ObstacleGridMap and OccupancyGridMap");
  t.addNumber("max-count", &p.maxCount, "-", 1.0, 0.1, 1000.0, "c_max of CountGridCell (6.5)");
  t.addSwitch("thesis-occupancy", &p.thesisOccupancy,
              "CountGridCell occupancy as the thesis' (6.3), without the prior count");
  // a > 0: a = 0 would leave p = 0 after one faint count, what the prior is there to avoid
  // (thesis-occupancy is that cell, with its reliability rule too).
  t.addNumber("prior-count", &p.priorCount, "-", 1.0, 0.01, 1000.0,
              "pseudo-count of the Beta prior on each CountGridCell counter");
  t.addNumber("max-trusted-distance", &p.maxTrustedDistance, "mm", kMm, 1.0, 50000.0,
              "d_max of the beam's measurement reliability (6.9)");
  t.addNumber("free-count", &p.freeCount, "-", 1.0, 0.0, 100.0,
              "count a beam adds to a free cell at the robot");
  t.addNumber("occupied-count", &p.occupiedCount, "-", 1.0, 0.0, 100.0,
              "count at the mean of an obstacle percept's Gaussian");
  t.addNumber("gaussian-quantile", &p.gaussianQuantile, "[0;1]", 1.0, 0.01, 0.9999,
              "chi-square quantile of the drawn obstacle Gaussian (6.21)");
  t.addNumber("min-std-dev", &p.minStdDev, "mm", kMm, 1.0, 1000.0,
              "floor of the obstacle Gaussian's standard deviations");
  t.addNumber("reference-std-dev", &p.referenceStdDev, "mm", kMm, 1.0, 1000.0,
              "Gaussians wider than this spread their evidence (lower peak)");
  t.addSwitch("free-beam-lateral-scaling", &p.freeBeamLateralScaling,
              "scale a free beam's count by reference-std-dev over its cross-ray deviation");
  t.addNumber("min-occupied-count", &p.minOccupiedCount, "-", 1.0, 0.0, 100.0,
              "least Gaussian evidence a cell takes as occupied");
  t.addNumber("pose-settle-time", &p.poseSettleTime, "ms", kMs, 0.0, 60000.0,
              "consistent pose needed after a localization jump before mapping resumes");
  t.addNumber("pose-jump-distance", &p.poseJumpDistance, "mm", kMm, 1.0, 100000.0,
              "frame-to-frame pose change treated as a localization jump");
  t.addNumber("pose-jump-angle", &p.poseJumpAngle, "rad", 1.0, 0.001, 6.3,
              "frame-to-frame heading change treated as a localization jump");
  t.addSwitch("draw-ball", &p.drawBall, "draw the ball model into the OccupancyGridMap");
  t.addNumber("teammate-diameter", &p.teammateDiameter, "mm", kMm, 10.0, 2000.0,
              "footprint of a teammate in the DynamicMapObjectList");
  return t;
}

}  // namespace grid
