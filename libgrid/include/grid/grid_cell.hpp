// Grid cell types of the ObstacleGridMap framework (thesis 6.1.2) and the cell requirements of
// appendix 9.1 as a C++20 concept, so that every map algorithm runs with every cell type.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace grid {

// Binary state thresholds of 7.3: a cell is occupied above 0.55 and free below 0.45.
inline constexpr float kOccupiedThreshold = 0.55F;
inline constexpr float kFreeThreshold = 0.45F;
// Probability of a cell nobody has seen (prior p0 = 0.5, maximal uncertainty).
inline constexpr float kUnknown = 0.5F;
// UpdateIndex a cell carries before its first update; never equal to a frame's index.
inline constexpr int kNeverUpdated = -1;

// Appendix 9.1. `doAging(elapsed, maxAge)` takes seconds (the thesis used milliseconds; SI
// inside the code, DESIGN.md). `getInitialValue` is the value of a reset cell.
template <class C>
concept GridCell = requires(C cell, const C constCell, float value, int index) {
  cell.setValue(value);
  cell.update(value);
  cell.updateValue(value);
  cell.updateFree(value);
  cell.updateOccupied(value);
  { constCell.getValue() } -> std::convertible_to<float>;
  { constCell.isOccupied() } -> std::same_as<bool>;
  { constCell.isFree() } -> std::same_as<bool>;
  cell.doAging(value, value);
  cell.resetGridCell();
  { constCell.getInitialValue() } -> std::convertible_to<float>;
  cell.setUpdateIndex(index);
  { constCell.getUpdateIndex() } -> std::same_as<int>;
};

// Binary Bayes filter with prior 0.5 (2.10) in its odds-product form,
// bel' = p·bel / (p·bel + (1−p)(1−bel)), which is algebraically equal to 2.10 and has no
// division by zero for p or bel in (0, 1).
inline float bayesUpdate(float belief, float measurement) {
  const float occ = measurement * belief;
  const float free = (1.0F - measurement) * (1.0F - belief);
  const float sum = occ + free;
  return sum > 0.0F ? occ / sum : kUnknown;
}

// Binary Bayes filter with a general prior p0 (2.9): odds' = odds(p)·odds(bel)/odds(p0).
inline float bayesUpdate(float belief, float measurement, float prior) {
  const float occ = measurement * belief * (1.0F - prior);
  const float free = (1.0F - measurement) * (1.0F - belief) * prior;
  const float sum = occ + free;
  return sum > 0.0F ? occ / sum : prior;
}

// Log odds of a probability (2.11) and back (2.12).
inline float logOdds(float p) {
  return std::log(p / (1.0F - p));
}
inline float probabilityFromLogOdds(float l) {
  return 1.0F - 1.0F / (1.0F + std::exp(l));
}

// Probability cells are clamped to this range so that a cell never converges to exactly 0 or 1,
// from where a Bayes update could never move it again (the weakness of [11] named in 4.1).
inline constexpr float kMinProbability = 0.001F;
inline constexpr float kMaxProbability = 0.999F;
inline float clampProbability(float p) {
  return std::clamp(p, kMinProbability, kMaxProbability);
}

// Inverse sensor model used when a probability cell is told "free" or "occupied" with a weight
// w in [0, 1]: the measurement moves from 0.5 (w = 0, no effect by 2.15-2.18) to these values
// (w = 1). OctoMap's documented defaults (miss 0.4, hit 0.7).
inline constexpr float kFreeMeasurement = 0.4F;
inline constexpr float kOccupiedMeasurement = 0.7F;
inline float weightedMeasurement(float target, float weight) {
  return kUnknown + std::clamp(weight, 0.0F, 1.0F) * (target - kUnknown);
}

// GridCellBase (6.1.2): a probability in [0, 1] updated by the binary Bayes filter with prior
// 0.5 (2.10). It does not age on its own (doAging is a no-op): maps built from it are recomputed.
class GridCellBase {
 public:
  void setValue(float value) { value_ = value; }
  // update and updateValue both take a measurement probability p(m|z, x).
  void update(float measurement) { updateValue(measurement); }
  void updateValue(float measurement) {
    value_ = clampProbability(bayesUpdate(value_, measurement));
  }
  void updateFree(float weight) { updateValue(weightedMeasurement(kFreeMeasurement, weight)); }
  void updateOccupied(float weight) {
    updateValue(weightedMeasurement(kOccupiedMeasurement, weight));
  }
  float getValue() const { return value_; }
  bool isOccupied() const { return value_ > kOccupiedThreshold; }
  bool isFree() const { return value_ < kFreeThreshold; }
  void doAging(float /*elapsed*/, float /*maxAge*/) {}
  void resetGridCell() { value_ = kUnknown; }
  float getInitialValue() const { return kUnknown; }
  void setUpdateIndex(int index) { updateIndex_ = index; }
  int getUpdateIndex() const { return updateIndex_; }

  // to[i].value ← clamp(bayesUpdate(to[i].value, from[i].value)) for i < n, the update indices
  // kept: algorithm 2 with MergeBayes between two GridCellBase maps (2.10). The same float
  // operations in the same order as the cell-by-cell merge, four cells at a time with SSE2 (the
  // compiler does not vectorise a loop that stores every other float), so the result is the same
  // to the bit.
  static void mergeBayes(GridCellBase* to, const GridCellBase* from, std::size_t n) {
    std::size_t i = 0;
#if defined(__SSE2__)
    static_assert(sizeof(GridCellBase) == 2 * sizeof(float) && sizeof(int) == sizeof(float));
    const __m128 one = _mm_set1_ps(1.0F);
    const __m128 unknown = _mm_set1_ps(kUnknown);
    const __m128 lo = _mm_set1_ps(kMinProbability);
    const __m128 hi = _mm_set1_ps(kMaxProbability);
    const __m128 zero = _mm_setzero_ps();
    // The SSE load and store intrinsics may alias any type (GCC's __m128 is may_alias).
    auto* t = reinterpret_cast<float*>(to);
    const auto* f = reinterpret_cast<const float*>(from);
    for (; i + 4 <= n; i += 4) {
      const __m128 t0 = _mm_loadu_ps(t + 2 * i);  // value, index, value, index
      const __m128 t1 = _mm_loadu_ps(t + 2 * i + 4);
      const __m128 f0 = _mm_loadu_ps(f + 2 * i);
      const __m128 f1 = _mm_loadu_ps(f + 2 * i + 4);
      const __m128 belief = _mm_shuffle_ps(t0, t1, _MM_SHUFFLE(2, 0, 2, 0));
      const __m128 index = _mm_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 1, 3, 1));
      const __m128 measurement = _mm_shuffle_ps(f0, f1, _MM_SHUFFLE(2, 0, 2, 0));
      const __m128 occ = _mm_mul_ps(measurement, belief);
      const __m128 free = _mm_mul_ps(_mm_sub_ps(one, measurement), _mm_sub_ps(one, belief));
      const __m128 sum = _mm_add_ps(occ, free);
      const __m128 positive = _mm_cmpgt_ps(sum, zero);
      __m128 p =
          _mm_or_ps(_mm_and_ps(positive, _mm_div_ps(occ, sum)), _mm_andnot_ps(positive, unknown));
      // std::clamp(p, lo, hi) = p < lo ? lo : (hi < p ? hi : p); maxps(a, b) = a > b ? a : b.
      p = _mm_min_ps(hi, _mm_max_ps(lo, p));
      _mm_storeu_ps(t + 2 * i, _mm_unpacklo_ps(p, index));
      _mm_storeu_ps(t + 2 * i + 4, _mm_unpackhi_ps(p, index));
    }
#endif
    for (; i < n; ++i) {
      to[i].value_ = clampProbability(bayesUpdate(to[i].value_, from[i].value_));
    }
  }

 private:
  float value_ = kUnknown;
  int updateIndex_ = kNeverUpdated;
};

// LogOddsGridCell (6.1.2): the same filter in log-odds form (2.14). `update` takes a log-odds
// increment (the "other number domain" of appendix 9.1); `updateValue` a probability. The log
// odds are clamped to the same probability range as GridCellBase, so both agree.
class LogOddsGridCell {
 public:
  void setValue(float p) { logOdds_ = logOdds(clampProbability(p)); }
  void update(float logOddsIncrement) {
    logOdds_ = std::clamp(logOdds_ + logOddsIncrement, kMinLogOdds, kMaxLogOdds);
  }
  void updateValue(float measurement) { update(logOdds(measurement)); }
  void updateFree(float weight) { updateValue(weightedMeasurement(kFreeMeasurement, weight)); }
  void updateOccupied(float weight) {
    updateValue(weightedMeasurement(kOccupiedMeasurement, weight));
  }
  float getValue() const { return probabilityFromLogOdds(logOdds_); }
  float getLogOdds() const { return logOdds_; }
  bool isOccupied() const { return getValue() > kOccupiedThreshold; }
  bool isFree() const { return getValue() < kFreeThreshold; }
  void doAging(float /*elapsed*/, float /*maxAge*/) {}
  void resetGridCell() { logOdds_ = 0.0F; }
  float getInitialValue() const { return kUnknown; }
  void setUpdateIndex(int index) { updateIndex_ = index; }
  int getUpdateIndex() const { return updateIndex_; }

 private:
  inline static const float kMinLogOdds = logOdds(kMinProbability);
  inline static const float kMaxLogOdds = logOdds(kMaxProbability);
  float logOdds_ = 0.0F;
  int updateIndex_ = kNeverUpdated;
};

// What CountGridCell and EMACountGridCell share (6.1.2, 6.2, 6.3): a free and an occupied
// counter, the reliability that aging lowers, the occupancy cached from them and the UpdateIndex.
// `Cell` (CRTP) supplies the counter rule as updateFree and updateOccupied, which hand the new
// counters and the update's count to setCounts(). Aging (6.2) lowers only the reliability, so
// that knowledge is kept while the head looks elsewhere for less than t_max; at reliability 0
// the cell resets.
//
// Occupancy, with a prior pseudo-count a per counter (`priorCount`, a per-map constant like c_max):
//   p = rel·(c_occ + a)/(c_free + c_occ + 2a) + (1 − rel)·0.5,
// the mean of a Beta(c_occ + a, c_free + a) posterior shrunk towards 0.5 by the reliability as
// (6.3) shrinks its ratio. With a = 0 this is (6.3) exactly (0.5 without counts).
// Reliability after an update of count w:
//   a > 0: rel' = rel + min(1, w)·(1 − rel), starting from 0 (a reset cell knows nothing), so a
//          faint glimpse refreshes old knowledge only by as much as it weighs;
//   a = 0: rel' = 1 and a reset cell starts at 1, as in the thesis.
// So a = 0 is the thesis' cell (MappingParameters::thesisOccupancy), a > 0 the Beta-prior cell:
// one count of 0.05 then gives p = 0.4994 (a = 1), not 0, and p moves towards 0 or 1 as counts
// accumulate. The prior also bounds p to [a/(c_max + 2a), (c_max + a)/(c_max + 2a)].
template <class Cell>
class CountingCellBase {
 public:
  // `update`/`updateValue` take a measurement probability: above 0.5 it counts as occupied with
  // weight 2(p − 0.5), below as free with weight 2(0.5 − p).
  void update(float measurement) { updateValue(measurement); }
  void updateValue(float measurement) {
    Cell& self = static_cast<Cell&>(*this);
    if (measurement > kUnknown) {
      self.updateOccupied(2.0F * (measurement - kUnknown));
    } else if (measurement < kUnknown) {
      self.updateFree(2.0F * (kUnknown - measurement));
    }
  }
  float getValue() const { return value_; }
  bool isOccupied() const { return value_ > kOccupiedThreshold; }
  bool isFree() const { return value_ < kFreeThreshold; }
  // 6.2: rel_t = max(0, rel_{t-1} − Δt/t_max); the cell resets when it reaches zero.
  void doAging(float elapsed, float maxAge) { ageBy(elapsed / maxAge); }
  // doAging with Δt/t_max given: a whole map's aging divides once, not once per cell.
  void ageBy(float decrement) {
    if (free_ + occupied_ <= 0.0F) {
      return;
    }
    reliability_ = std::max(0.0F, reliability_ - decrement);
    if (reliability_ <= 0.0F) {
      resetGridCell();
    } else {
      recompute();
    }
  }
  void resetGridCell() {
    free_ = 0.0F;
    occupied_ = 0.0F;
    reliability_ = prior_ > 0.0F ? 0.0F : 1.0F;
    value_ = kUnknown;
  }
  float getInitialValue() const { return kUnknown; }
  void setUpdateIndex(int index) { updateIndex_ = index; }
  int getUpdateIndex() const { return updateIndex_; }

  float freeCount() const { return free_; }
  float occupiedCount() const { return occupied_; }
  float reliability() const { return reliability_; }
  // a: 0 for the thesis' (6.3).
  float priorCount() const { return prior_; }

 protected:
  CountingCellBase() = default;
  explicit CountingCellBase(float priorCount)
      : prior_(std::max(0.0F, priorCount)), reliability_(prior_ > 0.0F ? 0.0F : 1.0F) {}

  // The counters after an update of `count`: fresh evidence, so the reliability rises by its
  // weight (the thesis: back to 1).
  void setCounts(float free, float occupied, float count) {
    free_ = free;
    occupied_ = occupied;
    reliability_ =
        prior_ > 0.0F ? reliability_ + std::clamp(count, 0.0F, 1.0F) * (1.0F - reliability_) : 1.0F;
    recompute();
  }
  // setValue: counters at full reliability whose occupancy is as near `value` as the model
  // reaches; the cached value is `value` itself, so that getValue() returns exactly what was set
  // (a grid copied value by value, e.g. into the gaze, reads the same) until the next update or
  // aging recomputes it from the counters.
  void setCountsForValue(float free, float occupied, float value) {
    free_ = free;
    occupied_ = occupied;
    reliability_ = 1.0F;
    value_ = value;
  }

 private:
  // Cached because a cell is read far more often than it is updated (6.1.1). One formula for
  // both models (a = 0 is 6.3); the denominator is 0 only for a = 0 without counts.
  void recompute() {
    const float total = free_ + occupied_ + 2.0F * prior_;
    value_ = total > 0.0F
                 ? (occupied_ + prior_) / total * reliability_ + kUnknown - 0.5F * reliability_
                 : kUnknown;
  }

  float prior_ = 0.0F;
  float free_ = 0.0F;
  float occupied_ = 0.0F;
  float reliability_ = 1.0F;
  float value_ = kUnknown;
  int updateIndex_ = kNeverUpdated;
};

// CountGridCell (6.1.2, equations 6.1-6.7): counts how often the cell was seen free and
// occupied, bounded by c_max, with the contrary counter decreased on every update so that moving
// obstacles are followed. Aging and occupancy: CountingCellBase (6.2, 6.3, with or without the
// prior count).
class CountGridCell : public CountingCellBase<CountGridCell> {
 public:
  // c_max of 6.5, the default of max-count (MappingParameters). 10: a cell flips after about a
  // third of a second of contrary evidence at 30 Hz (6.6, 6.7 halve the contrary count on each
  // full update).
  static constexpr float kDefaultMaxCount = 10.0F;
  // a, the default of prior-count (MappingParameters), whose comment says why.
  static constexpr float kDefaultPriorCount = 1.0F;

  CountGridCell() : CountGridCell(kDefaultMaxCount) {}
  // priorCount 0: the thesis' cell (6.3).
  explicit CountGridCell(float maxCount, float priorCount = kDefaultPriorCount)
      : CountingCellBase(priorCount), maxCount_(maxCount) {}

  // Counters that reproduce p = value at full reliability with c_free + c_occ = c_max:
  // c_occ = p·(c_max + 2a) − a. Beyond what the prior lets counts up to c_max reach (p below
  // a/(c_max + 2a) or above (c_max + a)/(c_max + 2a)) the counters are those of that bound.
  void setValue(float value) {
    const float p = std::clamp(value, 0.0F, 1.0F);
    const float occupied =
        std::clamp(p * (maxCount_ + 2.0F * priorCount()) - priorCount(), 0.0F, maxCount_);
    setCountsForValue(maxCount_ - occupied, occupied, p);
  }
  // 6.5 for the free counter, 6.6 for the occupied one.
  void updateFree(float count) {
    setCounts(std::min(maxCount_, freeCount() + count),
              std::max(0.0F, occupiedCount() - count * occupiedCount() * 0.5F), count);
  }
  // 6.5 for the occupied counter, 6.7 for the free one.
  void updateOccupied(float count) {
    setCounts(std::max(0.0F, freeCount() - count * freeCount() * 0.5F),
              std::min(maxCount_, occupiedCount() + count), count);
  }
  float maxCount() const { return maxCount_; }

 private:
  float maxCount_ = kDefaultMaxCount;
};

// EMACountGridCell (6.8): the counters follow an exponential moving average,
// c_t = α·c_update + (1 − α)·c_{t−1}; an update of one counter feeds 0 into the other.
// Experimental in the thesis (one α cannot both update fast and forget slowly); kept for
// comparison, with the thesis' occupancy (6.3, no prior). Aging: CountingCellBase (6.2).
class EMACountGridCell : public CountingCellBase<EMACountGridCell> {
 public:
  static constexpr float kDefaultAlpha = 0.3F;

  EMACountGridCell() = default;
  explicit EMACountGridCell(float alpha) : alpha_(alpha) {}

  void setValue(float value) {
    const float p = std::clamp(value, 0.0F, 1.0F);
    setCountsForValue(1.0F - p, p, p);
  }
  void updateFree(float count) {
    setCounts(alpha_ * count + (1.0F - alpha_) * freeCount(), (1.0F - alpha_) * occupiedCount(),
              count);
  }
  void updateOccupied(float count) {
    setCounts((1.0F - alpha_) * freeCount(), alpha_ * count + (1.0F - alpha_) * occupiedCount(),
              count);
  }

 private:
  float alpha_ = kDefaultAlpha;
};

// WrapperCell (6.1.2): lets a plain number type be a cell, e.g. the float cells of the
// EntropyGridMap. The value is a quantity, not a probability: update and updateValue add (the
// entropy of objects is "added by addition", 6.3.1), updateFree subtracts, updateOccupied adds.
// isOccupied/isFree compare with the probability thresholds, so a WrapperCell holding a
// probability classifies like the other cells. Nothing ages. A reset cell holds T{0} (a
// floating-point template parameter for another initial value would need clang ≥ 18).
template <class T>
class WrapperCell {
 public:
  WrapperCell() = default;
  explicit WrapperCell(T value) : value_(value) {}

  void setValue(float value) { value_ = static_cast<T>(value); }
  void update(float value) { value_ += static_cast<T>(value); }
  void updateValue(float value) { value_ += static_cast<T>(value); }
  void updateFree(float value) { value_ -= static_cast<T>(value); }
  void updateOccupied(float value) { value_ += static_cast<T>(value); }
  float getValue() const { return static_cast<float>(value_); }
  bool isOccupied() const { return static_cast<float>(value_) > kOccupiedThreshold; }
  bool isFree() const { return static_cast<float>(value_) < kFreeThreshold; }
  void doAging(float /*elapsed*/, float /*maxAge*/) {}
  void resetGridCell() { value_ = T{0}; }
  float getInitialValue() const { return 0.0F; }
  void setUpdateIndex(int index) { updateIndex_ = index; }
  int getUpdateIndex() const { return updateIndex_; }

 private:
  T value_ = T{0};
  int updateIndex_ = kNeverUpdated;
};

static_assert(GridCell<GridCellBase>);
static_assert(GridCell<LogOddsGridCell>);
static_assert(GridCell<CountGridCell>);
static_assert(GridCell<EMACountGridCell>);
static_assert(GridCell<WrapperCell<float>>);
// The prior costs one float per cell: seven 4-byte fields, as small as the thesis' cell plus a.
static_assert(sizeof(CountGridCell) == 7 * sizeof(float));

}  // namespace grid
