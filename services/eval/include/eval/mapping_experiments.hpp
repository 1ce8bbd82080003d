// The mapping experiments of thesis chapter 7 on the simulated world: validity (7.2, figure 7.2:
// three poles and a box, phantom obstacles of the sector model and of the grid) and accuracy
// (7.3, tables 7.4 and 7.5: a pole at three placements, σ of the sector model's representatives
// and of the occupied and free cells, sampled every 500 ms with the thresholds 0.55 / 0.45).
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "eval/map_audit.hpp"
#include "eval/stats.hpp"
#include "grid/mapping_parameters.hpp"
#include "world/scenario.hpp"

namespace eval {

struct ValidityOptions {
  double duration = 10.0;       // s
  double learnTime = 3.0;       // s: the first two sweeps, both models are still learning
  double sampleInterval = 0.5;  // s, as in 7.3
  std::uint64_t seed = 0;       // 0: the scenario's
  std::string figurePath;       // PNG of the end state; empty: none
  grid::MappingParameters mapping;
};

struct ValidityResult {
  std::map<std::string, int> objectCells;  // occupied cells on each test object at the end
  int gridOccupied = 0;                    // at the end
  int gridPhantoms = 0;                    // phantom cells at the end
  int gridMaxPhantoms = 0;                 // most phantom cells in any 500 ms sample
  int gridPhantomSamples = 0;              // samples with at least one phantom cell
  int samples = 0;
  int sectorPhantomSamples = 0;     // samples with at least one phantom sector
  double sectorMeanPhantoms = 0.0;  // phantom sector representatives per sample
  int sectorMaxPhantoms = 0;
  int sectorPhantomFrames = 0;  // frames (after learning) with at least one phantom sector
  int frames = 0;
  int outliersInjected = 0;  // false obstacle percepts the world produced
  int outliersFiltered = 0;  // obstacle percepts the outlier filter refused
  // The same at the strict phantom distance (0.15 m, map_audit.hpp).
  int gridStrictPhantoms = 0;
  int gridMaxStrictPhantoms = 0;
  int gridStrictPhantomSamples = 0;
  int sectorMaxStrictPhantoms = 0;
  int sectorStrictPhantomSamples = 0;
  // Smear (cm², map_audit.hpp): mean and most over the samples, and at the end.
  double smearMean = 0.0;
  double smearMax = 0.0;
  double smearEnd = 0.0;
  MissedSummary missed;  // missed obstacles over the samples (map_audit.hpp)
  FilterAudit filters;   // the sensor model's refusals of true base points
};

// Figure 7.2: the robot of figure-7.2.yaml stands; its head sweeps over the objects (bearings
// −45° to +25°) at up to 1.9 rad/s, as a search sweep does, so that fast pans smear percepts
// (4.2) and the world's outliers come in.
ValidityResult runValidity(const world::Scenario& scenario, const ValidityOptions& options);

struct AccuracyOptions {
  double duration = 20.0;  // s
  double learnTime = 2.0;  // s before the first sample
  double sampleInterval = 0.5;
  std::uint64_t seed = 0;
  std::string figurePath;
  grid::MappingParameters mapping;
};

struct AccuracyResult {
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();  // pole relative to the robot (m)
  Spread occupied;  // occupied cells (p > 0.55) whose nearest obstacle is the pole
  Spread free;      // free cells (p < 0.45) on the edge of free space at the pole
  Spread sector;    // sector representatives whose nearest obstacle is the pole
  // Largest error an occupied cell can have under the camera model (see the source).
  double bound = 0.0;
  double smearMean = 0.0;  // cm², mean over the samples (map_audit.hpp)
  FilterAudit filters;     // the sensor model's refusals of true base points
};

// Table 7.4 experiment: the robot stands, the head sweeps ±0.35 rad about the pole (a gaze
// control keeping it in view); every 500 ms the error of every cell and representative whose
// nearest obstacle is the pole, as the distance to the pole's centre minus its radius (7.3):
// - occupied state: occupied cells;
// - free state: free cells with a 4-neighbour that is not free, within 0.3 m of the pole's
//   surface (where the map's free space ends at the obstacle), error = signed distance to the
//   surface (our reading: 7.3 does not say which free cells it measured);
// - sector model: the representatives of occupied sectors (4.2).
AccuracyResult runAccuracy(const world::Scenario& scenario, const AccuracyOptions& options);

}  // namespace eval
