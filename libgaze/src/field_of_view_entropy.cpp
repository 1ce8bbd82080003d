#include "gaze/field_of_view_entropy.hpp"

#include <algorithm>
#include <cmath>

namespace gaze {

FoveView FieldOfViewEntropy::view(const Eigen::Vector2d& targetRobot,
                                  const grid::Pose2& worldTrobot) const {
  FoveView v;
  v.head = camera_.lookAt(targetRobot);
  v.focusRobot = camera_.groundPointClipped(v.head, 0.0, 0.0);
  const Eigen::Vector2d lower = camera_.groundPointClipped(v.head, 0.0, -1.0);
  const Eigen::Vector2d side = camera_.groundPointClipped(v.head, 1.0, 0.0);
  const double radial = std::max((v.focusRobot - lower).norm(), 1e-3);
  const double lateral = std::max((v.focusRobot - side).norm(), 1e-3);
  const Eigen::Isometry2d worldTrobotT = worldTrobot.transform();
  v.ellipse.centre = worldTrobotT * v.focusRobot;
  v.ellipse.semiAxes = Eigen::Vector2d(radial, lateral);
  v.ellipse.angle = worldTrobot.theta + v.head.pan;  // the radial axis points along the pan
  return v;
}

FoveResult FieldOfViewEntropy::evaluate(const grid::EntropyCellMap& map,
                                        const grid::Ellipse& ellipse, FoveWeight weight) const {
  FoveResult result;
  if (!(ellipse.semiAxes.x() > 0.0) || !(ellipse.semiAxes.y() > 0.0) ||
      !ellipse.centre.allFinite()) {
    return result;
  }
  // Everything in continuous map-cell coordinates (cell (x, y) has its centre at x + ½, y + ½).
  const double res = map.resolution();
  const Eigen::Vector2d centre = map.worldToMapCells(ellipse.centre);
  const double mapAngle = Eigen::Rotation2Dd(map.mapTworld().rotation()).angle();
  const grid::Ellipse inCells{centre, ellipse.semiAxes / res, ellipse.angle + mapAngle};
  const grid::EllipseDistance distance(inCells);
  const Eigen::Vector2d half = grid::ellipseHalfExtents(inCells);
  const int x0 = static_cast<int>(std::floor(centre.x() - half.x()));
  const int x1 = static_cast<int>(std::ceil(centre.x() + half.x()));
  const int y0 = static_cast<int>(std::floor(centre.y() - half.y()));
  const int y1 = static_cast<int>(std::ceil(centre.y() + half.y()));
  // π·a·b cells in the ellipse; the stride keeps the samples near maxSamples_.
  const double area = 3.14159265358979 * inCells.semiAxes.x() * inCells.semiAxes.y();
  const int stride =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(area / std::max(maxSamples_, 1)))));
  // The sub-lattice is anchored at multiples of the stride in map cells, so that a view that
  // moves by a cell does not change which cells are sampled by more than a row or column.
  auto anchored = [stride](int v) {
    const int r = v % stride;
    return r == 0 ? v : v + (r < 0 ? -r : stride - r);
  };
  const auto cellsX = map.sizeX();
  const auto cellsY = map.sizeY();
  double sum = 0.0;
  int inside = 0;
  int sampled = 0;
  double weights = 0.0;
  for (int y = anchored(y0); y <= y1; y += stride) {
    for (int x = anchored(x0); x <= x1; x += stride) {
      const Eigen::Vector2d offset(x + 0.5 - centre.x(), y + 0.5 - centre.y());
      const double delta = distance(offset);
      if (delta > 1.0) {
        continue;
      }
      ++inside;
      const double w = foveWeight(weight, delta);
      weights += w;
      if (x >= 0 && y >= 0 && x < cellsX && y < cellsY) {
        ++sampled;
        sum += w * map.cell(x, y).getValue();
      }
    }
  }
  result.cells = inside * stride * stride;
  result.samples = sampled;
  result.weightSum = weights;
  result.mean = inside > 0 ? sum / inside : 0.0;  // 6.36: divided by the cells considered
  return result;
}

}  // namespace gaze
