// Options every GridMapDrawing takes (thesis 6.1.4): ValueScaling, IgnoreValue, UpdateIndex.
#pragma once

#include <optional>

#include "grid/map_merger.hpp"

namespace grid {

// - valueScaling: factor on every value a drawing writes (e.g. the self-localization
//   reliability), applied towards the merge function's neutral element (MergeFunction::scale).
// - ignoreValue: values equal to it (after scaling) are not merged.
// - updateIndex: cells already stamped with it this frame are left alone (each cell is updated
//   at most once per frame, 6.1.6) and merged cells are stamped with it. Without it (the
//   thesis' −1) cells are merged however often they are drawn and keep their index.
struct DrawOptions {
  float valueScaling = 1.0F;
  std::optional<float> ignoreValue;
  std::optional<int> updateIndex;

  MergeOptions mergeOptions() const { return {ignoreValue, updateIndex}; }
  bool alreadyUpdated(int cellUpdateIndex) const {
    return updateIndex && cellUpdateIndex == *updateIndex;
  }
};

}  // namespace grid
