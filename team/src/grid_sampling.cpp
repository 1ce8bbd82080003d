#include "team/grid_sampling.hpp"

#include <cmath>

namespace team {

grid::GridMapBase downsampledGeometry(const grid::GridMapBase& fine, int factor) {
  if (factor < 1) {
    throw std::invalid_argument("downsampledGeometry: factor must be at least 1");
  }
  return {(fine.sizeX() + factor - 1) / factor, (fine.sizeY() + factor - 1) / factor,
          fine.resolution() * factor, fine.mapTworld()};
}

namespace {

// Calls emit(firstTargetIndex, count, value) for every run of consecutive target cells whose
// centres lie in one known (not unknown) cell of `coarse`, in ascending target index order.
// Runs rather than cells, so that the callers' loops are plain fills the compiler vectorises.
template <class Emit>
void forEachUpsampled(const ValueGrid& coarse, const grid::GridMapBase& target, Emit&& emit) {
  // coarseTtarget maps target map coordinates (m) into coarse map coordinates (m).
  const Eigen::Isometry2d coarseTtarget = coarse.mapTworld() * target.worldTmap();
  const double r = target.resolution();
  const double inverseCoarse = 1.0 / coarse.resolution();
  const auto coarseIndex = [](double cells, int size) {
    const double f = std::floor(cells);
    return f >= 0.0 && f < static_cast<double>(size) ? static_cast<int>(f) : -1;
  };
  const auto source = coarse.cells();
  if (coarseTtarget.linear().isApprox(Eigen::Matrix2d::Identity(), 1e-12)) {
    // Same heading: the coarse column depends on the target column only, the row on the row,
    // and each coarse column covers a contiguous run of target columns. Unknown share cells are
    // skipped run by run, so the work is that of the known cells.
    const Eigen::Vector2d t = coarseTtarget.translation();
    const auto sizeX = static_cast<std::size_t>(coarse.sizeX());
    std::vector<int> first(sizeX, 0);
    std::vector<int> last(sizeX, 0);  // one past the end; first == last: no target column
    for (int x = 0; x < target.sizeX(); ++x) {
      const int cx = coarseIndex(((x + 0.5) * r + t.x()) * inverseCoarse, coarse.sizeX());
      if (cx < 0) {
        continue;
      }
      auto& f = first[static_cast<std::size_t>(cx)];
      auto& l = last[static_cast<std::size_t>(cx)];
      if (f == l) {
        f = x;
      }
      l = x + 1;
    }
    for (int y = 0; y < target.sizeY(); ++y) {
      const int cy = coarseIndex(((y + 0.5) * r + t.y()) * inverseCoarse, coarse.sizeY());
      if (cy < 0) {
        continue;
      }
      const std::size_t row = target.linearIndex(0, y);
      const std::size_t coarseRow = coarse.linearIndex(0, cy);
      for (std::size_t cx = 0; cx < sizeX; ++cx) {
        const float v = source[coarseRow + cx].getValue();
        if (v == grid::kUnknown) {
          continue;
        }
        if (first[cx] < last[cx]) {
          emit(row + static_cast<std::size_t>(first[cx]),
               static_cast<std::size_t>(last[cx] - first[cx]), v);
        }
      }
    }
    return;
  }
  for (int y = 0; y < target.sizeY(); ++y) {
    for (int x = 0; x < target.sizeX(); ++x) {
      const Eigen::Vector2d m = coarseTtarget * Eigen::Vector2d((x + 0.5) * r, (y + 0.5) * r);
      const int cx = coarseIndex(m.x() * inverseCoarse, coarse.sizeX());
      const int cy = coarseIndex(m.y() * inverseCoarse, coarse.sizeY());
      if (cx >= 0 && cy >= 0 && coarse.cell(cx, cy).getValue() != grid::kUnknown) {
        emit(target.linearIndex(x, y), std::size_t{1}, coarse.cell(cx, cy).getValue());
      }
    }
  }
}

}  // namespace

void upsample(const ValueGrid& coarse, const grid::GridMapBase& target,
              std::vector<float>& values) {
  values.assign(target.cellCount(), grid::kUnknown);
  forEachUpsampled(coarse, target, [&](std::size_t i, std::size_t n, float v) {
    std::fill_n(values.begin() + static_cast<std::ptrdiff_t>(i), n, v);
  });
}

void upsampleKnown(const ValueGrid& coarse, const grid::GridMapBase& target,
                   std::vector<std::uint32_t>& indices, std::vector<float>& values) {
  // Each known share cell covers at most (⌈ratio⌉ + 1)² target cell centres; sized for that
  // bound, the runs are written through pointers and the vectors cut to length at the end.
  std::size_t known = 0;
  for (const auto& c : coarse.cells()) {
    known += c.getValue() != grid::kUnknown ? 1 : 0;
  }
  const double side = std::ceil(coarse.resolution() / target.resolution()) + 1.0;
  const auto bound = std::min(target.cellCount(),
                              static_cast<std::size_t>(static_cast<double>(known) * side * side));
  indices.resize(bound);
  values.resize(bound);
  std::size_t used = 0;
  forEachUpsampled(coarse, target, [&](std::size_t i, std::size_t n, float v) {
    std::uint32_t* index = indices.data() + used;
    float* value = values.data() + used;
    for (std::size_t k = 0; k < n; ++k) {
      index[k] = static_cast<std::uint32_t>(i + k);
      value[k] = v;
    }
    used += n;
  });
  indices.resize(used);
  values.resize(used);
}

}  // namespace team
