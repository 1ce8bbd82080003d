#include "world/ground_truth.hpp"

#include <algorithm>
#include <cmath>

namespace world {

TruthGrid rasterizeTruth(std::span<const WorldObject> objects, const grid::GridMapBase& geometry,
                         const TruthOptions& options) {
  TruthGrid truth(geometry);
  const int n = std::max(options.samplesPerAxis, 1);
  const double r = geometry.resolution();
  const float weight = 1.0F / static_cast<float>(n * n);
  for (const WorldObject& o : objects) {
    if (!o.obstacle || (!options.includeRobots && o.kind == ObjectKind::Robot) ||
        (!options.includeGoals && (o.kind == ObjectKind::Goal || o.kind == ObjectKind::GoalPost))) {
      continue;
    }
    // Cells under the footprint's bounding disc (in map coordinates, any mapTworld).
    const Eigen::Vector2d centre = geometry.worldToMapCells(o.footprint.centre);
    const double reach = o.footprint.boundingRadius() / r + 1.0;
    const int x0 = std::max(0, static_cast<int>(std::floor(centre.x() - reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(centre.y() - reach)));
    const int x1 = std::min(geometry.sizeX() - 1, static_cast<int>(std::ceil(centre.x() + reach)));
    const int y1 = std::min(geometry.sizeY() - 1, static_cast<int>(std::ceil(centre.y() + reach)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        int inside = 0;
        for (int j = 0; j < n; ++j) {
          for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d mapPoint((x + (i + 0.5) / n) * r, (y + (j + 0.5) / n) * r);
            inside += o.footprint.contains(geometry.worldTmap() * mapPoint) ? 1 : 0;
          }
        }
        if (inside > 0) {
          grid::WrapperCell<float>& cell = truth.cell(x, y);
          cell.setValue(std::min(1.0F, cell.getValue() + weight * static_cast<float>(inside)));
        }
      }
    }
  }
  return truth;
}

}  // namespace world
