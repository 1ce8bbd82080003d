// MapMerger and its MergeFunctions (thesis 6.1.3, algorithms 1 and 2 as corrected in DESIGN.md):
// fuses one value into a cell, or a whole map into another of the same geometry.
#pragma once

#include <algorithm>
#include <concepts>
#include <optional>
#include <string>
#include <type_traits>

#include "grid/grid_cell.hpp"
#include "grid/grid_map.hpp"

namespace grid {

// IgnoreValue and UpdateIndex of 6.1.3. The thesis' sentinel −1 ("none") is std::nullopt here.
// - ignoreValue: an incoming value equal to it is skipped (e.g. 0.5 for Bayes merges, which
//   change nothing by 2.15-2.18, or the "unknown" of a teammate's grid).
// - updateIndex: a merged cell gets this index; without one the cell keeps its own.
struct MergeOptions {
  std::optional<float> ignoreValue;
  std::optional<int> updateIndex;
};

// A MergeFunction applies an incoming value to a target cell, and says how ValueScaling
// (6.1.4) scales a value: towards the function's neutral element, so that scaling by 0 means
// "no information" (0.5 for Bayes merges, 0 for counts, sums and maxima).
template <class F, class Cell>
concept MergeFunction = GridCell<Cell> && requires(const F f, Cell& cell, float value) {
  f(cell, value);
  { f.scale(value, value) } -> std::convertible_to<float>;
};

inline float scaleTowardsUnknown(float value, float scaling) {
  return kUnknown + scaling * (value - kUnknown);
}
inline float scaleTowardsZero(float value, float scaling) {
  return scaling * value;
}

// Bayes update with prior 0.5 (2.10); the incoming value is p(m|z, x).
struct MergeBayes {
  static float scale(float value, float scaling) { return scaleTowardsUnknown(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(clampProbability(bayesUpdate(to.getValue(), value)));
  }
};

// Bayes update with a general prior p0 (2.9).
struct MergeBayesWithPrior {
  static float scale(float value, float scaling) { return scaleTowardsUnknown(value, scaling); }
  float prior = kUnknown;
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(clampProbability(bayesUpdate(to.getValue(), value, prior)));
  }
};

// Log-odds sum (2.13): l' = l + l(value) − l(p0). On a LogOddsGridCell it adds to the stored
// log odds directly; on other cells it goes through the cell's probability.
struct MergeLogOddsSum {
  static float scale(float value, float scaling) { return scaleTowardsUnknown(value, scaling); }
  float prior = kUnknown;
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    const float increment = logOdds(clampProbability(value)) - logOdds(prior);
    if constexpr (requires { to.getLogOdds(); }) {
      to.update(increment);
    } else {
      const float l = logOdds(clampProbability(to.getValue())) + increment;
      to.setValue(clampProbability(probabilityFromLogOdds(l)));
    }
  }
};

struct MergeMax {
  static float scale(float value, float scaling) { return scaleTowardsZero(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(std::max(to.getValue(), value));
  }
};

// Used for the StaticMapObjectList, whose data is ground truth (6.2).
struct MergeOverwrite {
  static float scale(float value, float scaling) { return scaleTowardsZero(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(value);
  }
};

// Used for entropy, which is added (6.3.1).
struct MergeAdd {
  static float scale(float value, float scaling) { return scaleTowardsZero(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(to.getValue() + value);
  }
};

// The cell's own count update rule (CountGridCell, 6.5-6.7): a positive value counts as occupied
// evidence of that weight, a negative one as free evidence.
struct MergeCount {
  static float scale(float value, float scaling) { return scaleTowardsZero(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    if (value > 0.0F) {
      to.updateOccupied(value);
    } else if (value < 0.0F) {
      to.updateFree(-value);
    }
  }
};

// Algorithm 1 (corrected): skip when an IgnoreValue is set and the incoming value equals it;
// otherwise merge and, when an UpdateIndex is given, stamp the cell with it.
// Returns whether the cell was merged.
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell>
inline bool mergeCell(Cell& to, float value, const Merge& merge, const MergeOptions& options = {}) {
  if (options.ignoreValue && value == *options.ignoreValue) {
    return false;
  }
  merge(to, value);
  if (options.updateIndex) {
    to.setUpdateIndex(*options.updateIndex);
  }
  return true;
}

// Outcome of a whole-map merge; false with a reason when the maps cannot be merged.
struct MergeStatus {
  bool ok = true;
  std::string error;
  explicit operator bool() const { return ok; }
};

// Algorithm 2: merges every cell of `from` into `to`. Maps of different geometry are refused
// with a reason instead of the thesis' silent return.
template <GridCell To, GridCell From, class Merge>
requires MergeFunction<Merge, To>
[[nodiscard]] MergeStatus mergeMaps(GridMap<To>& to, const GridMap<From>& from, const Merge& merge,
                                    const MergeOptions& options = {}) {
  if (!to.sameGeometry(from)) {
    return {false, "MapMerger: cannot merge a " + std::to_string(from.sizeX()) + " x " +
                       std::to_string(from.sizeY()) + " map into a " + std::to_string(to.sizeX()) +
                       " x " + std::to_string(to.sizeY()) +
                       " map (sizes, resolutions or placements differ)"};
  }
  auto target = to.cells();
  const auto source = from.cells();
  const std::size_t n = target.size();
  // The options are hoisted out of the loop so that the common case is a tight loop.
  if (!options.ignoreValue && !options.updateIndex) {
    if constexpr (std::is_same_v<To, GridCellBase> && std::is_same_v<From, GridCellBase> &&
                  std::is_same_v<Merge, MergeBayes>) {
      GridCellBase::mergeBayes(target.data(), source.data(), n);
      return {};
    }
    for (std::size_t i = 0; i < n; ++i) {
      merge(target[i], source[i].getValue());
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      mergeCell(target[i], source[i].getValue(), merge, options);
    }
  }
  return {};
}

}  // namespace grid
