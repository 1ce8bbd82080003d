// GridMapDrawingRectangle (thesis 6.1.4): a filled, rotated rectangle written with one value,
// used for objects of known shape such as the goals.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "grid/drawing_ellipse.hpp"

namespace grid {

// Centre (world), size (m; x along `angle`, y across) and angle (rad).
struct Rectangle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Ones();
  double angle = 0.0;
};

// Every cell whose centre lies inside the rectangle is merged with `value`.
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell>
int drawRectangle(GridMap<Cell>& map, const Rectangle& rectangle, float value, const Merge& merge,
                  const DrawOptions& options = {}) {
  if (!(rectangle.size.x() > 0.0) || !(rectangle.size.y() > 0.0)) {
    return 0;
  }
  const double c = std::cos(rectangle.angle);
  const double s = std::sin(rectangle.angle);
  const Eigen::Vector2d half = 0.5 * rectangle.size;
  const Eigen::Vector2d box(std::abs(c) * half.x() + std::abs(s) * half.y(),
                            std::abs(s) * half.x() + std::abs(c) * half.y());
  const float scaled = merge.scale(value, options.valueScaling);
  const MergeOptions mergeOptions = options.mergeOptions();
  int merged = 0;
  forEachDrawableCell(map, rectangle.centre, box, options,
                      [&](Cell& cell, const Eigen::Vector2d& offset) {
                        const double u = c * offset.x() + s * offset.y();
                        const double v = -s * offset.x() + c * offset.y();
                        if (std::abs(u) > half.x() || std::abs(v) > half.y()) {
                          return;
                        }
                        merged += mergeCell(cell, scaled, merge, mergeOptions) ? 1 : 0;
                      });
  return merged;
}

}  // namespace grid
