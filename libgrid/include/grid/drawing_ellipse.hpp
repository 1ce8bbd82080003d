// GridMapDrawingEllipse and GridMapDrawingCircle (thesis 6.1.4, algorithm 3, 6.10-6.18):
// filled shapes written with one value, in world coordinates, clipped at the map border.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "grid/drawing_options.hpp"
#include "grid/grid_map.hpp"
#include "grid/map_merger.hpp"

namespace grid {

// An ellipse by centre (world), semi-axes (m; the first along `angle`) and angle (rad).
struct Ellipse {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d semiAxes = Eigen::Vector2d::Ones();
  double angle = 0.0;

  // The thesis' parameters: a circle of `diameter` stretched by a and b (T_s = diag(1/a, 1/b),
  // 6.10) and rotated by α: semi-axes a·d/2 and b·d/2.
  static Ellipse fromThesis(const Eigen::Vector2d& centre, double diameter, double a, double b,
                            double angle) {
    return {centre, Eigen::Vector2d(a * diameter / 2.0, b * diameter / 2.0), angle};
  }
};

// Rotates a world offset into the ellipse frame and scales it (errata 6.14/6.17: d = ‖T_s T_−α
// r‖₂); a point is inside when the distance is at most 1.
class EllipseDistance {
 public:
  explicit EllipseDistance(const Ellipse& e)
      : cos_(std::cos(e.angle)),
        sin_(std::sin(e.angle)),
        inverseA_(1.0 / e.semiAxes.x()),
        inverseB_(1.0 / e.semiAxes.y()) {}
  double operator()(const Eigen::Vector2d& offset) const {
    const double u = (cos_ * offset.x() + sin_ * offset.y()) * inverseA_;
    const double v = (-sin_ * offset.x() + cos_ * offset.y()) * inverseB_;
    return std::sqrt(u * u + v * v);
  }

 private:
  double cos_;
  double sin_;
  double inverseA_;
  double inverseB_;
};

// Half extents of the axis-aligned box around a rotated ellipse.
inline Eigen::Vector2d ellipseHalfExtents(const Ellipse& e) {
  const double c = std::cos(e.angle);
  const double s = std::sin(e.angle);
  const double a = e.semiAxes.x();
  const double b = e.semiAxes.y();
  return {std::sqrt(a * a * c * c + b * b * s * s), std::sqrt(a * a * s * s + b * b * c * c)};
}

// Visits every cell of `map` whose centre lies within the world-frame box centre ± halfExtents,
// clipped at the border, calling visit(cellIndex, offsetOfCellCentreFromCentre).
template <class Visit>
void forEachCellInBox(const GridMapBase& map, const Eigen::Vector2d& centre,
                      const Eigen::Vector2d& halfExtents, Visit&& visit) {
  const CellIndex low = map.worldToCell(centre - halfExtents);
  const CellIndex high = map.worldToCell(centre + halfExtents);
  const int x0 = std::max(low.x(), 0);
  const int y0 = std::max(low.y(), 0);
  const int x1 = std::min(high.x(), map.sizeX() - 1);
  const int y1 = std::min(high.y(), map.sizeY() - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const CellIndex c(x, y);
      visit(c, map.cellCentreToWorld(c) - centre);
    }
  }
}

// The cells a drawing over the box centre ± halfExtents may still write: visit(cell, offset) for
// every cell of `map` whose centre lies in the box (clipped at the border), except those that the
// UpdateIndex of `options` shows as updated earlier in this frame (6.1.6: once per frame).
template <GridCell Cell, class Visit>
void forEachDrawableCell(GridMap<Cell>& map, const Eigen::Vector2d& centre,
                         const Eigen::Vector2d& halfExtents, const DrawOptions& options,
                         Visit&& visit) {
  forEachCellInBox(map, centre, halfExtents,
                   [&](const CellIndex& c, const Eigen::Vector2d& offset) {
                     Cell& cell = map.cell(c);
                     if (!options.alreadyUpdated(cell.getUpdateIndex())) {
                       visit(cell, offset);
                     }
                   });
}

// Algorithm 3: every cell whose centre lies inside the ellipse is merged with `value`
// (scaled by ValueScaling). Returns the number of cells merged.
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell>
int drawEllipse(GridMap<Cell>& map, const Ellipse& ellipse, float value, const Merge& merge,
                const DrawOptions& options = {}) {
  if (!(ellipse.semiAxes.x() > 0.0) || !(ellipse.semiAxes.y() > 0.0)) {
    return 0;
  }
  const EllipseDistance distance(ellipse);
  const float scaled = merge.scale(value, options.valueScaling);
  const MergeOptions mergeOptions = options.mergeOptions();
  int merged = 0;
  forEachDrawableCell(map, ellipse.centre, ellipseHalfExtents(ellipse), options,
                      [&](Cell& cell, const Eigen::Vector2d& offset) {
                        if (distance(offset) > 1.0) {
                          return;
                        }
                        merged += mergeCell(cell, scaled, merge, mergeOptions) ? 1 : 0;
                      });
  return merged;
}

// GridMapDrawingCircle: algorithm 3 without rotation and with T_s = I (6.18).
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell>
int drawCircle(GridMap<Cell>& map, const Eigen::Vector2d& centre, double radius, float value,
               const Merge& merge, const DrawOptions& options = {}) {
  return drawEllipse(map, Ellipse{centre, Eigen::Vector2d(radius, radius), 0.0}, value, merge,
                     options);
}

}  // namespace grid
