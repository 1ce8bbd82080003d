// Ground truth of the simulated world to measure maps against (7.2-7.4): every object's
// footprint rasterised into a grid of any resolution, each cell holding the fraction of its
// area that footprints cover (1 occupied, 0 free).
#pragma once

#include <span>

#include "grid/grid_cell.hpp"
#include "grid/grid_map.hpp"
#include "world/objects.hpp"

namespace world {

using TruthGrid = grid::GridMap<grid::WrapperCell<float>>;

struct TruthOptions {
  int samplesPerAxis = 4;     // the cell is sampled on an n × n lattice
  bool includeRobots = true;  // robots (a map of static obstacles leaves them out)
  bool includeGoals = true;   // goals and their posts (the StaticMapObjectList covers them)
};

// Coverage of each cell of `geometry` (e.g. FieldGeometry::carpetGrid(resolution)); where
// footprints overlap the value is capped at 1.
TruthGrid rasterizeTruth(std::span<const WorldObject> objects, const grid::GridMapBase& geometry,
                         const TruthOptions& options = {});

}  // namespace world
