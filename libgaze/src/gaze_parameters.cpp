#include "gaze/gaze_parameters.hpp"

#include <numbers>
#include <vector>

#include "grid/yaml_parameters.hpp"

namespace gaze {
namespace {

constexpr double kMm = 0.001;
constexpr double kMs = 0.001;
constexpr double kPi = std::numbers::pi;

// Checks between keys that a single key's range cannot express.
std::vector<std::string> consistencyProblems(const GazeParameters& p) {
  std::vector<std::string> problems;
  if (p.localizationLostReliability > p.localizationRecoveredReliability) {
    problems.push_back(
        "localization-lost-reliability must not exceed localization-recovered-reliability");
  }
  if (p.ballLostValidity > p.ballRecoveredValidity) {
    problems.push_back("ball-lost-validity must not exceed ball-recovered-validity");
  }
  return problems;
}

}  // namespace

void addGazeParameters(grid::ParameterTable& t, GazeParameters& p) {
  // Table 6.2. x_max ≠ 0 in 6.29, so the four search and cost limits are strictly positive.
  t.addSwitch("add-dynamic-model", &p.addDynamicModel,
              "enables adding DynamicMapObjectList into EntropyGridMap");
  t.addSwitch("add-obstacles-map", &p.addObstaclesMap,
              "enables adding ObstacleGridMap into EntropyGridMap");
  t.addSwitch("add-static-model", &p.addStaticModel,
              "enables adding StaticMapObjectList into EntropyGridMap");
  t.addSwitch("generate-entropy-map", &p.generateEntropyMap, "enables EntropyGridMap generation");
  t.addSwitch("simulator-mode", &p.simulatorMode,
              "self-localization and ball model reliability are inverted");
  t.addInteger("number-of-particles", &p.numberOfParticles, 1, 62, "number of particles");
  t.addNumber("particle-start-max-dist", &p.particleStartMaxDist, "mm", kMm, 0.0, 5000.0,
              "scattering of randomized particles");
  t.addNumber("cost-max-pan-angle", &p.costMaxPanAngle, "rad", 1.0, 0.01, 2.0 * kPi,
              "maximal allowed movement in pan");
  t.addNumber("cost-max-tilt-dist", &p.costMaxTiltDist, "mm", kMm, 10.0, 20000.0,
              "maximal allowed movement in tilt");
  t.addNumber("min-particle-dist", &p.minParticleDist, "mm", kMm, 0.0, 5000.0,
              "minimal distance of particle to be respected");
  t.addNumber("particle-weight-threshold", &p.particleWeightThreshold, "[0;1]", 1.0, 0.0, 1.0,
              "minimal weight a cell must have to be considered");
  t.addNumber("priority-ball", &p.priorityBall, "[0;1]", 1.0, 0.0, 1.0,
              "observation priority for the ball");
  t.addNumber("priority-landmarks", &p.priorityLandmarks, "[0;1]", 1.0, 0.0, 1.0,
              "observation priority for all landmarks");
  t.addNumber("priority-teammodel", &p.priorityTeammodel, "[0;1]", 1.0, 0.0, 1.0,
              "observation priority for all team mates");
  t.addNumber("search-max-viewpoint-dist", &p.searchMaxViewpointDist, "mm", kMm, 10.0, 20000.0,
              "maximal search distance to robot");
  t.addNumber("search-opening-angle", &p.searchOpeningAngle, "rad", 1.0, 0.01, 2.0 * kPi,
              "maximal search angle relative to robot");

  // Extras.
  t.addSwitch("entropy-lookup-table", &p.entropyLookupTable,
              "entropy 2.20 through the look-up table of 7.1 (off: exact)");
  t.addSwitch("use-fove", &p.useFove, "rank candidates by field of view entropy (6.3.4)");
  t.addSwitch("fove-gaussian-weight", &p.foveGaussianWeight,
              "FOVE weight exp(-d^2/2) instead of the clamped 1 - d of 6.36");
  t.addNumber("priority-opponents", &p.priorityOpponents, "[0;1]", 1.0, 0.0, 1.0,
              "observation priority for opponents");
  t.addNumber("ball-particle-min-validity", &p.ballParticleMinValidity, "[0;1]", 1.0, 0.0, 1.0,
              "ball validity from which the ball gets its own particle");
  t.addNumber("front-particle-distance", &p.frontParticleDistance, "mm", kMm, 0.0, 3000.0,
              "distance of the particle in front of the robot (0: none)");
  t.addNumber("particle-block-size", &p.particleBlockSize, "mm", kMm, 0.0, 1000.0,
              "cells are offered to the particles as the best cell of blocks this large");
  t.addSwitch("inhibition-of-return", &p.inhibitionOfReturn,
              "negative entropy marks at used gaze targets");
  t.addNumber("ior-entropy", &p.iorEntropy, "[0;1]", 1.0, 0.0, 1.0,
              "entropy removed at a fresh mark (bits)");
  t.addNumber("ior-max-age", &p.iorMaxAge, "ms", kMs, 1.0, 600000.0,
              "age at which a mark has decayed to nothing");
  t.addNumber("ior-radius", &p.iorRadius, "mm", kMm, 10.0, 5000.0, "one sigma of a mark");
  t.addSwitch("exclude-body", &p.excludeBody, "exclude gaze directions showing the body");
  t.addNumber("body-min-pan", &p.bodyMinPan, "rad", 1.0, 0.0, kPi,
              "absolute pan from which a shoulder is in the image");
  t.addNumber("body-min-tilt", &p.bodyMinTilt, "rad", 1.0, -0.5 * kPi, 0.5 * kPi,
              "tilt from which a shoulder fills the image");
  t.addNumber("target-reached-angle", &p.targetReachedAngle, "rad", 1.0, 0.001, 1.0,
              "pan and tilt error within which a gaze target is reached");
  t.addNumber("target-dwell-time", &p.targetDwellTime, "ms", kMs, 0.0, 10000.0,
              "time at a reached target before the next is chosen");
  t.addNumber("target-timeout", &p.targetTimeout, "ms", kMs, 33.0, 60000.0,
              "time after which an unreached target is given up");
  t.addNumber("localization-lost-reliability", &p.localizationLostReliability, "[0;1]", 1.0, 0.0,
              1.0, "reliability below which the localization fallback runs");
  t.addNumber("localization-recovered-reliability", &p.localizationRecoveredReliability, "[0;1]",
              1.0, 0.0, 1.0, "reliability from which active gaze resumes");
  t.addNumber("ball-lost-validity", &p.ballLostValidity, "[0;1]", 1.0, 0.0, 1.0,
              "ball validity below which the ball search runs");
  t.addNumber("ball-recovered-validity", &p.ballRecoveredValidity, "[0;1]", 1.0, 0.0, 1.0,
              "ball validity from which active gaze resumes");
}

GazeParameters loadGazeParameters(const std::string& path, const std::string& section,
                                  const GazeParameters& defaults) {
  GazeParameters loaded = defaults;
  grid::ParameterTable table;
  addGazeParameters(table, loaded);
  grid::loadParameterFile(table, path, section);
  const std::vector<std::string> problems = consistencyProblems(loaded);
  if (!problems.empty()) {
    std::vector<std::string> named;
    for (const std::string& p : problems) {
      named.push_back(path + ": " + p);
    }
    throw grid::ParameterError(named);
  }
  return loaded;
}

}  // namespace gaze
