// GridMapBase and GridMap<Cell> (thesis 6.1.1): a 2-D array of cells over the carpet with the
// world↔map transform mTw, cell-centre back-transform and the per-frame UpdateIndex counter.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/grid_cell.hpp"

namespace grid {

using CellIndex = Eigen::Vector2i;

// Geometry of a grid: size in cells, cell edge length (m) and mapTworld. Cell (x, y) covers
// [x·r, (x+1)·r) × [y·r, (y+1)·r) in map coordinates; a cell maps back to the world at its
// centre (6.1.1). Storage is row-major from cell (0, 0), x fastest (as nav_msgs/OccupancyGrid).
class GridMapBase {
 public:
  GridMapBase(int sizeX, int sizeY, double resolution, const Eigen::Isometry2d& mapTworld);

  // The map covering `extent` (m) from `worldOrigin` (world coordinates of the map corner that
  // becomes cell (0, 0)), with as many cells as fit, rounding up partial cells.
  static GridMapBase covering(const Eigen::Vector2d& worldOrigin, const Eigen::Vector2d& extent,
                              double resolution);

  int sizeX() const { return sizeX_; }
  int sizeY() const { return sizeY_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(sizeX_) * sizeY_; }
  double resolution() const { return resolution_; }
  const Eigen::Isometry2d& mapTworld() const { return mapTworld_; }
  const Eigen::Isometry2d& worldTmap() const { return worldTmap_; }

  // Continuous map coordinates in cells (not metres) of a world point.
  Eigen::Vector2d worldToMapCells(const Eigen::Vector2d& world) const {
    return (mapTworld_ * world) / resolution_;
  }
  // The cell containing a world point (may lie outside the map; check with contains()). A
  // point beyond ±2^30 cells, or not finite, gives a cell ±2^30 away: far outside every map,
  // and a double → int conversion that cannot overflow (undefined behaviour) whatever the point.
  CellIndex worldToCell(const Eigen::Vector2d& world) const {
    const Eigen::Vector2d m = worldToMapCells(world);
    return {toCellCoordinate(m.x()), toCellCoordinate(m.y())};
  }
  static int toCellCoordinate(double cells) {
    constexpr int kFar = 1 << 30;
    if (!(cells > -kFar)) {  // NaN too
      return -kFar;
    }
    if (cells >= kFar) {
      return kFar;
    }
    return static_cast<int>(std::floor(cells));
  }
  Eigen::Vector2d cellCentreToWorld(const CellIndex& cell) const {
    return worldTmap_ * ((cell.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * resolution_);
  }
  bool contains(const CellIndex& cell) const { return contains(cell.x(), cell.y()); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < sizeX_ && y < sizeY_; }
  std::size_t linearIndex(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(sizeX_) +
           static_cast<std::size_t>(x);
  }
  bool sameGeometry(const GridMapBase& other) const;

  // UpdateIndex (6.1.2, hector_slam's scheme): each frame gets a new index; a cell updated in
  // this frame stores it, so "updated this frame" needs no clearing pass.
  int currentUpdateIndex() const { return updateIndex_; }
  int beginFrame() { return ++updateIndex_; }

 private:
  int sizeX_;
  int sizeY_;
  double resolution_;
  Eigen::Isometry2d mapTworld_;
  Eigen::Isometry2d worldTmap_;
  int updateIndex_ = 0;
};

template <GridCell Cell>
class GridMap : public GridMapBase {
 public:
  using CellType = Cell;

  GridMap(const GridMapBase& geometry, const Cell& prototype = Cell{})
      : GridMapBase(geometry), cells_(geometry.cellCount(), prototype) {}
  GridMap(int sizeX, int sizeY, double resolution, const Eigen::Isometry2d& mapTworld,
          const Cell& prototype = Cell{})
      : GridMap(GridMapBase(sizeX, sizeY, resolution, mapTworld), prototype) {}

  // Unchecked access: the caller guarantees contains(x, y).
  Cell& cell(int x, int y) { return cells_[linearIndex(x, y)]; }
  const Cell& cell(int x, int y) const { return cells_[linearIndex(x, y)]; }
  Cell& cell(const CellIndex& c) { return cell(c.x(), c.y()); }
  const Cell& cell(const CellIndex& c) const { return cell(c.x(), c.y()); }

  // Checked access: throws std::out_of_range naming the cell and the map size.
  Cell& at(int x, int y) { return cells_[checkedIndex(x, y)]; }
  const Cell& at(int x, int y) const { return cells_[checkedIndex(x, y)]; }
  Cell* find(const Eigen::Vector2d& world) {
    const CellIndex c = worldToCell(world);
    return contains(c) ? &cell(c) : nullptr;
  }

  std::span<Cell> cells() { return cells_; }
  std::span<const Cell> cells() const { return cells_; }

  // 6.2: every cell not updated in the current frame ages by `elapsed` seconds.
  void ageNotUpdated(float elapsed, float maxAge) {
    const int current = currentUpdateIndex();
    if constexpr (requires(Cell & c, float d) { c.ageBy(d); }) {
      const float decrement = elapsed / maxAge;  // the quotient doAging would compute per cell
      for (Cell& c : cells_) {
        if (c.getUpdateIndex() != current) {
          c.ageBy(decrement);
        }
      }
    } else {
      for (Cell& c : cells_) {
        if (c.getUpdateIndex() != current) {
          c.doAging(elapsed, maxAge);
        }
      }
    }
  }
  void reset() {
    for (Cell& c : cells_) {
      c.resetGridCell();
    }
  }
  // Copies the values of another map of the same geometry into this one (any cell types);
  // used to start the OccupancyGridMap from the ObstacleGridMap (6.2).
  template <GridCell Other>
  void copyValuesFrom(const GridMap<Other>& other) {
    if (!sameGeometry(other)) {
      throw std::invalid_argument("GridMap::copyValuesFrom: maps differ in size or placement");
    }
    const auto source = other.cells();
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      cells_[i].setValue(source[i].getValue());
    }
  }

 private:
  std::size_t checkedIndex(int x, int y) const {
    if (!contains(x, y)) {
      throw std::out_of_range("grid cell (" + std::to_string(x) + ", " + std::to_string(y) +
                              ") outside map of " + std::to_string(sizeX()) + " x " +
                              std::to_string(sizeY()) + " cells");
    }
    return linearIndex(x, y);
  }

  std::vector<Cell> cells_;
};

}  // namespace grid
