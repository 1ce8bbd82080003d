// The map types of the pipeline (thesis 6.2, 6.3.1) by their thesis names.
#pragma once

#include "grid/grid_cell.hpp"
#include "grid/grid_map.hpp"

namespace grid {

// Updated from obstacle percepts only, aged every frame (6.2).
using ObstacleGridMap = GridMap<CountGridCell>;
// ObstacleGridMap + DynamicMapObjectList (Bayes) + StaticMapObjectList (overwrite) (6.2).
using OccupancyGridMap = GridMap<GridCellBase>;
// Entropy in bits per cell, plus object entropies added (6.3.1).
using EntropyCell = WrapperCell<float>;
using EntropyCellMap = GridMap<EntropyCell>;

}  // namespace grid
