// Generalized Bresenham line of thesis 2.7 / appendix 9.2 (algorithm 4) in integer arithmetic,
// as an iterator over cell indices (grid_map's LineIterator idea): geometry only, the caller
// decides what to write.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "grid/grid_map.hpp"

namespace grid {

// Visits the cells of algorithm 4's line from `from` to `to`, both included, 8-connected.
// Algorithm 4 always rasterises from the lower to the higher major coordinate, so a line has
// the same cells in both directions; when `from` is the far end, the same cells are visited in
// reverse. Cell i of the normalised line lies at y_i = y0 + round_half_up(i·Δy/Δx), which is
// algorithm 4's float error rule (error ≥ 0.5) written as an integer remainder.
class BresenhamLine {
 public:
  BresenhamLine(const CellIndex& from, const CellIndex& to) {
    int x0 = from.x();
    int y0 = from.y();
    int x1 = to.x();
    int y1 = to.y();
    steep_ = std::abs(y1 - y0) > std::abs(x1 - x0);
    if (steep_) {
      std::swap(x0, y0);
      std::swap(x1, y1);
    }
    reversed_ = x0 > x1;
    if (reversed_) {
      std::swap(x0, x1);
      std::swap(y0, y1);
    }
    x0_ = x0;
    y0_ = y0;
    dx_ = x1 - x0;
    dy_ = std::abs(y1 - y0);
    yStep_ = y0 < y1 ? 1 : -1;
    count_ = dx_ + 1;
    // Step i = 0 forwards, or i = Δx when walking the normalised line backwards.
    setStep(reversed_ ? dx_ : 0);
  }

  // The walk from the current cell on as plain increments, for loops that keep a cell's
  // coordinates and linear index in registers (drawBeam): per cell, x and y move by the major
  // step and, when the remainder carries (r += rStep reaching rLimit, then r −= rLimit), by the
  // minor step too. Walking backwards is the same carry on the mirrored remainder 2Δx − 1 − r.
  struct Walk {
    CellIndex cell;
    CellIndex majorStep;
    CellIndex minorStep;
    int r = 0;
    int rStep = 0;
    int rLimit = 1;
    int remaining = 0;  // cells left, the current one included
  };
  Walk walk() const {
    Walk w;
    w.cell = cell();
    const int major = reversed_ ? -1 : 1;
    const int minor = reversed_ ? -yStep_ : yStep_;
    w.majorStep = steep_ ? CellIndex(0, major) : CellIndex(major, 0);
    w.minorStep = steep_ ? CellIndex(minor, 0) : CellIndex(0, minor);
    w.r = reversed_ ? 2 * dx_ - 1 - r_ : r_;
    w.rStep = 2 * dy_;
    w.rLimit = std::max(1, 2 * dx_);
    w.remaining = count_ - visited_;
    return w;
  }

  int size() const { return count_; }
  bool done() const { return visited_ >= count_; }
  CellIndex cell() const {
    const int major = x0_ + i_;
    const int minor = y0_ + yStep_ * q_;
    return steep_ ? CellIndex(minor, major) : CellIndex(major, minor);
  }
  // Number of cells visited before the current one (0 for `from`).
  int step() const { return visited_; }
  bool isLast() const { return visited_ == count_ - 1; }

  // The minor axis steps by a carry (Δy ≤ Δx: at most one step per cell) computed without a
  // branch: whether it steps is as unpredictable as the line's slope, and a mispredicted branch
  // per cell cost more than the rest of a beam's cell update (issue 22).
  void next() {
    ++visited_;
    if (dx_ == 0) {
      return;  // a single cell: there is no next one
    }
    if (reversed_) {
      --i_;
      r_ -= 2 * dy_;
      const int borrow = static_cast<int>(r_ < 0);
      r_ += (2 * dx_) & -borrow;
      q_ -= borrow;
    } else {
      ++i_;
      r_ += 2 * dy_;
      const int carry = static_cast<int>(r_ >= 2 * dx_);
      r_ -= (2 * dx_) & -carry;
      q_ += carry;
    }
  }

 private:
  // q, r: quotient and remainder of (2·i·Δy + Δx) / (2·Δx).
  void setStep(int i) {
    i_ = i;
    if (dx_ == 0) {
      q_ = 0;
      r_ = 0;
      return;
    }
    const long long numerator = 2LL * i * dy_ + dx_;
    q_ = static_cast<int>(numerator / (2LL * dx_));
    r_ = static_cast<int>(numerator % (2LL * dx_));
  }

  bool steep_ = false;
  bool reversed_ = false;
  int x0_ = 0;
  int y0_ = 0;
  int dx_ = 0;
  int dy_ = 0;
  int yStep_ = 1;
  int count_ = 0;
  int visited_ = 0;
  int i_ = 0;
  int q_ = 0;
  int r_ = 0;
};

}  // namespace grid
