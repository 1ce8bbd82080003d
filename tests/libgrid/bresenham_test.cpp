// Generalized Bresenham (algorithm 4) in integer arithmetic: properties and a hand example.
#include "grid/bresenham.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace grid {
namespace {

std::vector<CellIndex> cellsOf(const CellIndex& from, const CellIndex& to) {
  std::vector<CellIndex> cells;
  for (BresenhamLine line(from, to); !line.done(); line.next()) {
    cells.push_back(line.cell());
  }
  return cells;
}

// Algorithm 4 as printed in appendix 9.2, its error kept exactly as a multiple of 1/(2Δx): the
// printed float accumulation of Δy/Δx misrounds exact ties (e.g. 6 · 1/12 < 0.5 in binary).
std::vector<CellIndex> algorithm4(int x0, int y0, int x1, int y1) {
  std::vector<CellIndex> cells;
  const bool steep = std::abs(y1 - y0) > std::abs(x1 - x0);
  if (steep) {
    std::swap(x0, y0);
    std::swap(x1, y1);
  }
  if (x0 > x1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const int dx = x1 - x0;
  const int dy = std::abs(y1 - y0);
  int error = 0;  // error · 2Δx
  const int ystep = y0 < y1 ? 1 : -1;
  int y = y0;
  for (int x = x0; x <= x1; ++x) {
    cells.push_back(steep ? CellIndex(y, x) : CellIndex(x, y));
    error += 2 * dy;    // error := error + Δy/Δx
    if (error >= dx) {  // error ≥ 0.5
      y += ystep;
      error -= 2 * dx;  // error := error − 1
    }
  }
  return cells;
}

TEST(BresenhamLine, HandExample) {
  // (0,0) → (5,2): y_i = floor(i·2/5 + 0.5) = 0, 0, 1, 1, 2, 2.
  const std::vector<CellIndex> expected = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(cellsOf({0, 0}, {5, 2}), expected);
  // Backwards: the same cells in reverse order.
  std::vector<CellIndex> reversed(expected.rbegin(), expected.rend());
  EXPECT_EQ(cellsOf({5, 2}, {0, 0}), reversed);
  EXPECT_EQ(cellsOf({3, 3}, {3, 3}), std::vector<CellIndex>{CellIndex(3, 3)});
}

TEST(BresenhamLine, PropertiesInEveryOctant) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-40, 40);
  for (int trial = 0; trial < 4000; ++trial) {
    const CellIndex a(coordinate(rng), coordinate(rng));
    const CellIndex b(coordinate(rng), coordinate(rng));
    const auto forward = cellsOf(a, b);
    ASSERT_EQ(forward.front(), a);
    ASSERT_EQ(forward.back(), b);
    for (std::size_t i = 1; i < forward.size(); ++i) {
      const CellIndex d = forward[i] - forward[i - 1];
      ASSERT_LE(std::abs(d.x()), 1);  // 8-connected, no repeated cell
      ASSERT_LE(std::abs(d.y()), 1);
      ASSERT_NE(d, CellIndex(0, 0));
    }
    auto backward = cellsOf(b, a);
    std::reverse(backward.begin(), backward.end());
    ASSERT_EQ(forward, backward) << "direction changes the cells for " << a.transpose() << " → "
                                 << b.transpose();
    // Same cells as algorithm 4 with its float error, up to the traversal direction.
    auto reference = algorithm4(a.x(), a.y(), b.x(), b.y());
    auto sortedForward = forward;
    auto key = [](const CellIndex& l, const CellIndex& r) {
      return l.x() != r.x() ? l.x() < r.x() : l.y() < r.y();
    };
    std::sort(sortedForward.begin(), sortedForward.end(), key);
    std::sort(reference.begin(), reference.end(), key);
    ASSERT_EQ(sortedForward, reference);
  }
}

}  // namespace
}  // namespace grid

// BresenhamLine::walk (the increments drawBeam steps by) visits the same cells in the same order
// as next(), from the start and from any cell on the way, in all octants and both directions
// (the reversed walk carries on the mirrored remainder 2Δx − 1 − r; an off-by-one there would
// move the minor step one cell on some lines).
TEST(BresenhamLine, WalkVisitsTheCellsNextVisits) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(-40, 40);
  for (int n = 0; n < 2000; ++n) {
    const grid::CellIndex from(coordinate(rng), coordinate(rng));
    const grid::CellIndex to(coordinate(rng), coordinate(rng));
    grid::BresenhamLine line(from, to);
    const int skip = n % 3 == 0 ? std::min(2, line.size() - 1) : 0;
    for (int i = 0; i < skip; ++i) {
      line.next();
    }
    const grid::BresenhamLine::Walk w = line.walk();
    grid::CellIndex c = w.cell;
    int r = w.r;
    ASSERT_EQ(w.remaining, line.size() - skip);
    for (int k = 0; k < w.remaining; ++k, line.next()) {
      ASSERT_FALSE(line.done());
      ASSERT_EQ(c, line.cell()) << "line " << from.transpose() << " -> " << to.transpose()
                                << ", cell " << k;
      r += w.rStep;
      const bool carry = r >= w.rLimit;
      if (carry) {
        r -= w.rLimit;
      }
      c += w.majorStep + (carry ? w.minorStep : grid::CellIndex::Zero());
    }
    EXPECT_TRUE(line.done());
  }
}
