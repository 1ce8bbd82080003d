// GridMapDrawingBeam (thesis 6.1.4): one percept ray from its start to its end point in world
// coordinates, cells on the way free, the end cell free or occupied (IsObstacle), weighted by
// the linear measurement reliability of 6.9. Obstacles found this frame cast a shadow (6.1.6).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "grid/bresenham.hpp"
#include "grid/drawing_options.hpp"
#include "grid/grid_map.hpp"
#include "grid/map_merger.hpp"
#include "grid/mapping_parameters.hpp"

namespace grid {

// What one beam is drawn with. The parameters' part (d_max and the values) defaults to
// from(MappingParameters{}); robotPosition and isObstacle belong to each beam.
struct BeamParameters {
  // Where the robot stands (world frame): d_r of 6.9 is measured from here.
  Eigen::Vector2d robotPosition = Eigen::Vector2d::Zero();
  // d_max of 6.9 (m, max-trusted-distance): cells at or beyond it get no weight.
  double maxTrustedDistance = MappingParameters{}.maxTrustedDistance;
  // IsObstacle: the end cell is updated as occupied instead of free.
  bool isObstacle = false;
  // Values handed to the merge function, before 6.9 and ValueScaling scale them. The defaults
  // are free-count and occupied-count, for MergeCount on CountGridCells; for MergeBayes use e.g.
  // 0.4 / 0.7.
  float freeValue = -static_cast<float>(MappingParameters{}.freeCount);
  float occupiedValue = static_cast<float>(MappingParameters{}.occupiedCount);
  // free-beam-lateral-scaling: a cell d from the robot lies d·lateralSlope across the ray at one
  // σ of the head's pan error (tan σ_pan; 0 = off); beyond lateralReference (reference-std-dev)
  // its weight falls as lateralReference / (d·lateralSlope), as an obstacle Gaussian's peak does
  // with its width.
  double lateralSlope = 0.0;
  double lateralReference = MappingParameters{}.referenceStdDev;  // m

  static BeamParameters from(const MappingParameters& p) {
    return {.maxTrustedDistance = p.maxTrustedDistance,
            .freeValue = -static_cast<float>(p.freeCount),
            .occupiedValue = static_cast<float>(p.occupiedCount)};
  }
};

struct BeamResult {
  int cellsUpdated = 0;
  // The beam met a cell found occupied earlier this frame and stopped there (shading).
  bool shaded = false;
  CellIndex stopCell = CellIndex::Zero();
};

// Draws one beam. Cells outside the map are skipped (the beam is clipped, no error). With an
// UpdateIndex in `options`, a cell updated earlier this frame is not updated again, and if it
// is occupied the beam ends there, so nothing behind an obstacle is cleared.
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell> BeamResult
drawBeam(GridMap<Cell>& map, const Eigen::Vector2d& startWorld, const Eigen::Vector2d& endWorld,
         const BeamParameters& beam, const Merge& merge, const DrawOptions& options = {}) {
  BeamResult result;
  const CellIndex start = map.worldToCell(startWorld);
  const CellIndex end = map.worldToCell(endWorld);
  // Distances are computed in cell units from the robot's continuous map position (6.9).
  const Eigen::Vector2d robotCells = map.worldToMapCells(beam.robotPosition);
  const float robotX = static_cast<float>(robotCells.x()) - 0.5F;
  const float robotY = static_cast<float>(robotCells.y()) - 0.5F;
  const float inverseMaxCells = beam.maxTrustedDistance > 0.0
                                    ? static_cast<float>(map.resolution() / beam.maxTrustedDistance)
                                    : 0.0F;
  // Lateral σ in cells per cell of distance, and the reference in cells: the lateral factor of a
  // cell d cells away is min(1, reference / (d·slope)).
  const float lateralSlope = static_cast<float>(beam.lateralSlope);
  const float lateralReferenceCells = static_cast<float>(beam.lateralReference / map.resolution());
  const MergeOptions mergeOptions = options.mergeOptions();
  // No cell ever carries INT_MIN, so without an UpdateIndex nothing counts as updated.
  const int stamp = options.updateIndex ? *options.updateIndex : std::numeric_limits<int>::min();
  // The line as increments (BresenhamLine::walk): coordinates and linear index stay in
  // registers, the minor step is a carry without a branch, the map test two unsigned compares.
  const BresenhamLine::Walk w = BresenhamLine(start, end).walk();
  const auto sizeX = static_cast<unsigned>(map.sizeX());
  const auto sizeY = static_cast<unsigned>(map.sizeY());
  const std::ptrdiff_t majorStride = w.majorStep.x() + w.majorStep.y() * map.sizeX();
  const std::ptrdiff_t minorStride = w.minorStep.x() + w.minorStep.y() * map.sizeX();
  // The linear index of a cell outside the map is never dereferenced.
  std::ptrdiff_t index = w.cell.x() + static_cast<std::ptrdiff_t>(w.cell.y()) * map.sizeX();
  Cell* const cells = map.cells().data();
  int x = w.cell.x();
  int y = w.cell.y();
  int r = w.r;
  const float endValue = beam.isObstacle ? beam.occupiedValue : beam.freeValue;
  bool entered = false;
  for (int k = w.remaining; k > 0; --k) {
    if (static_cast<unsigned>(x) < sizeX && static_cast<unsigned>(y) < sizeY) {
      entered = true;
      Cell& cell = cells[index];
      if (cell.getUpdateIndex() == stamp) {
        if (cell.isOccupied()) {
          result.shaded = true;
          result.stopCell = CellIndex(x, y);
          break;
        }
      } else {
        const float ddx = static_cast<float>(x) - robotX;
        const float ddy = static_cast<float>(y) - robotY;
        const float distance = std::sqrt(ddx * ddx + ddy * ddy);
        // 6.9: rel_d = 1 − min(1, d_r / d_max)
        float reliability = 1.0F - std::min(1.0F, distance * inverseMaxCells);
        const float lateral = distance * lateralSlope;
        if (lateral > lateralReferenceCells) {
          reliability *= lateralReferenceCells / lateral;
        }
        const float value = k == 1 ? endValue : beam.freeValue;
        if (mergeCell(cell, merge.scale(value, reliability * options.valueScaling), merge,
                      mergeOptions)) {
          ++result.cellsUpdated;
        }
      }
    } else if (entered) {
      break;  // left the map: nothing further along can be inside again
    }
    r += w.rStep;
    const int carry = static_cast<int>(r >= w.rLimit);
    r -= w.rLimit & -carry;
    x += w.majorStep.x() + (w.minorStep.x() & -carry);
    y += w.majorStep.y() + (w.minorStep.y() & -carry);
    index += majorStride + (minorStride & -static_cast<std::ptrdiff_t>(carry));
  }
  return result;
}

}  // namespace grid
