// Down-sampling of a grid map for the team share and up-sampling back to a receiver's map
// (thesis 8.1: "a down- and up-sampling of maps ... to exchange much smaller maps between
// robots while keeping local map accuracy"). Obstacles survive down-sampling, unknown stays
// unknown.
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "grid/grid_cell.hpp"
#include "grid/grid_map.hpp"

namespace team {

// Occupancy probabilities on some geometry. A WrapperCell is the libgrid cell for a plain
// number; cells start at grid::kUnknown.
using ValueGrid = grid::GridMap<grid::WrapperCell<float>>;

// The geometry of a map down-sampled by `factor`: same origin and heading, cells `factor` times
// larger, partial blocks at the far edges rounded up to a whole share cell.
grid::GridMapBase downsampledGeometry(const grid::GridMapBase& fine, int factor);

// Down-samples by an integer factor. Each share cell covers a block of factor × factor fine
// cells (fewer at the far edges):
// - if any fine cell of the block is occupied (> 0.55), the share cell takes the block's largest
//   value, so an obstacle of a single fine cell is not averaged away;
// - otherwise it takes the mean of the block, unknown cells counting as 0.5. A block seen only
//   in part thus says less than a block seen everywhere, and a block nobody saw is exactly 0.5
//   (a sum of 0.5s divided by their count is exact in floating point).
template <grid::GridCell Cell>
ValueGrid downsample(const grid::GridMap<Cell>& fine, int factor) {
  if (factor < 1) {
    throw std::invalid_argument("downsample: factor must be at least 1");
  }
  ValueGrid coarse(downsampledGeometry(fine, factor), grid::WrapperCell<float>(grid::kUnknown));
  for (int cy = 0; cy < coarse.sizeY(); ++cy) {
    const int y0 = cy * factor;
    const int y1 = std::min(y0 + factor, fine.sizeY());
    for (int cx = 0; cx < coarse.sizeX(); ++cx) {
      const int x0 = cx * factor;
      const int x1 = std::min(x0 + factor, fine.sizeX());
      float sum = 0.0F;
      float largest = 0.0F;
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
          const float v = fine.cell(x, y).getValue();
          sum += v;
          largest = std::max(largest, v);
        }
      }
      const float count = static_cast<float>((x1 - x0) * (y1 - y0));
      coarse.cell(cx, cy).setValue(largest > grid::kOccupiedThreshold ? largest : sum / count);
    }
  }
  return coarse;
}

// Up-sampling: the value of `coarse` at the centre of every cell of `target` (nearest
// neighbour: a share cell's value fills every receiver cell whose centre it contains), written
// row-major into `values` (resized to target.cellCount()). Receiver cells whose centre lies
// outside the share are unknown. Separable (one division per row and per column) when the two
// maps have the same heading, which robots on one field always have; per cell otherwise.
void upsample(const ValueGrid& coarse, const grid::GridMapBase& target, std::vector<float>& values);

// The same up-sampling, keeping only the target cells that receive a known value: their linear
// indices (ascending) and values. What the fusion stores, since most of a share is unknown.
void upsampleKnown(const ValueGrid& coarse, const grid::GridMapBase& target,
                   std::vector<std::uint32_t>& indices, std::vector<float>& values);

}  // namespace team
