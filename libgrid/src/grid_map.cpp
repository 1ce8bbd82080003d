#include "grid/grid_map.hpp"

#include <cmath>

namespace grid {

GridMapBase::GridMapBase(int sizeX, int sizeY, double resolution,
                         const Eigen::Isometry2d& mapTworld)
    : sizeX_(sizeX),
      sizeY_(sizeY),
      resolution_(resolution),
      mapTworld_(mapTworld),
      worldTmap_(mapTworld.inverse()) {
  if (sizeX <= 0 || sizeY <= 0) {
    throw std::invalid_argument("GridMapBase: size must be positive, got " + std::to_string(sizeX) +
                                " x " + std::to_string(sizeY));
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("GridMapBase: resolution must be a positive number of metres");
  }
}

GridMapBase GridMapBase::covering(const Eigen::Vector2d& worldOrigin, const Eigen::Vector2d& extent,
                                  double resolution) {
  // A tolerance keeps 7.4 m / 0.05 m at 148 cells although the quotient is 147.999...
  auto cellsFor = [resolution](double length) {
    return static_cast<int>(std::ceil(length / resolution - 1e-9));
  };
  Eigen::Isometry2d mapTworld = Eigen::Isometry2d::Identity();
  mapTworld.translation() = -worldOrigin;
  return {cellsFor(extent.x()), cellsFor(extent.y()), resolution, mapTworld};
}

bool GridMapBase::sameGeometry(const GridMapBase& other) const {
  return sizeX_ == other.sizeX_ && sizeY_ == other.sizeY_ &&
         std::abs(resolution_ - other.resolution_) < 1e-12 &&
         mapTworld_.isApprox(other.mapTworld_, 1e-12);
}

}  // namespace grid
