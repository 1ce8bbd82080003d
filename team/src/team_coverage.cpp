#include "team/team_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace team {

TeamCoverage::TeamCoverage(const grid::GridMapBase& map, double weight)
    : geometry_(map),
      weight_(std::clamp(weight, 0.0, 1.0)),
      coverage_(map.cellCount(), 0.0F),
      factors_(map.cellCount(), 1.0F) {}

void TeamCoverage::setWeight(double weight) {
  weight_ = std::clamp(weight, 0.0, 1.0);
}

void TeamCoverage::update(const TeamFusion& fusion, double now) {
  std::fill(coverage_.begin(), coverage_.end(), 0.0F);
  if (fusion.mapGeometry().sameGeometry(geometry_)) {
    fusion.forEachGrid(
        now, [&](const TeamFusion::TeammateView&, float s, const MapObjectDrawingGrid& grid) {
          if (!(s > 0.0F) || !grid.geometry().sameGeometry(geometry_)) {
            return;
          }
          const auto indices = grid.knownIndices();
          const auto values = grid.knownValues();
          for (std::size_t k = 0; k < indices.size(); ++k) {
            const float c = std::abs(2.0F * values[k] - 1.0F);
            float& covered = coverage_[indices[k]];
            covered = std::max(covered, s * c);
          }
        });
  }
  const auto w = static_cast<float>(weight_);
  for (std::size_t i = 0; i < factors_.size(); ++i) {
    factors_[i] = 1.0F - w * coverage_[i];
  }
}

}  // namespace team
