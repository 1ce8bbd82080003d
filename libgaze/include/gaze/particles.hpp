// ParticleList: the n best cells of the EntropyGridMap in the order of 6.34/6.35, kept
// min-particle-dist apart, with the forced ball and front particles (thesis 6.3.3).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "grid/grid_map.hpp"

namespace gaze {

enum class ParticleOrigin : std::uint8_t {
  Seed,   // scattered around the ball when the map is rebuilt
  Map,    // moved to a better cell while the map was written
  Ball,   // forced: the ball's cell
  Front,  // forced: the cell in front of the robot
};
const char* toString(ParticleOrigin origin);

// A particle holds its cell p_pos, the cell's entropy p_H(X) and weight p_w (6.3.3).
struct Particle {
  grid::CellIndex cell = grid::CellIndex::Zero();
  float entropy = 0.0F;
  float weight = 0.0F;
  ParticleOrigin origin = ParticleOrigin::Map;

  float score() const { return entropy * weight; }
};

// The order of 6.34/6.35: a < b when H_a·w_a < H_b·w_b (6.34); when the products tie (e.g. both
// 0 because seeded particles lie outside the search space), 6.35 compares H and then w — the
// lexicographic total order that extends 6.35's dominance rule.
inline bool particleLess(const Particle& a, const Particle& b) {
  const float sa = a.score();
  const float sb = b.score();
  if (sa != sb) {
    return sa < sb;
  }
  if (a.entropy != b.entropy) {
    return a.entropy < b.entropy;
  }
  return a.weight < b.weight;
}

// The sorted list of free particles (best first) and the forced ones. Distances are in cells.
//
// Minimum distance (6.3.3: "if several particles are within the minimal distance, the particle
// having the worst weight is chosen"): a cell closer than min-particle-dist to free particles
// replaces them only when it is better than every one of them (it then takes their
// neighbourhood alone); a cell closer than that to a forced particle is refused. So free
// particles never come closer than min-particle-dist to each other or to a forced particle —
// the guarantee the thesis notes it could lose — and only the forced particles, placed where
// the ball and the robot are, may be closer to each other.
class ParticleList {
 public:
  // Empties the list for a rebuild with `capacity` free particles and the minimum distance in
  // cells. Allocates only when the capacity grows.
  void reset(int capacity, double minDistanceCells);

  int capacity() const { return static_cast<int>(slots_.size()); }
  double minDistanceCells() const { return minDistance_; }

  // Forced particles (ball, front): always kept, never replaced.
  void addForced(const Particle& particle);
  // A seed is placed unless it is within the minimum distance of a particle already placed
  // (or the list is full); returns whether it was.
  bool seed(const Particle& particle);

  // 6.3.3: a cell written with this entropy and weight moves the worst particle (or the
  // particles it conflicts with) when it is better. The inline part rejects the common case
  // with three comparisons; the rest runs only for cells better than the worst particle.
  bool offer(const grid::CellIndex& cell, float entropy, float weight) {
    return beatsWorst(cell, entropy, weight) && insert(cell, entropy, weight);
  }
  // The inline part of offer(): false when a full list's worst particle is at least as good,
  // the common case, decided with three comparisons; or when the particle that refused the last
  // candidate (cells arrive row by row, so usually the same neighbour) refuses this one too.
  bool beatsWorst(const grid::CellIndex& cell, float entropy, float weight) const {
    if (slots_.empty()) {
      return false;
    }
    if (haveBlocker_ && conflicts(blocker_, cell) &&
        !particleLess({blocker_, blockerEntropy_, blockerWeight_, ParticleOrigin::Map},
                      {cell, entropy, weight, ParticleOrigin::Map})) {
      return false;
    }
    if (count_ < static_cast<int>(slots_.size())) {
      return true;
    }
    const Particle& worst = slots_[count_ - 1];
    const float score = entropy * weight;
    const float worstScore = worst.score();
    return score > worstScore ||
           (score == worstScore &&
            (entropy > worst.entropy || (entropy == worst.entropy && weight > worst.weight)));
  }
  // The rest of offer(), for a cell that beatsWorst(): applies the minimum distance rule.
  bool insert(const grid::CellIndex& cell, float entropy, float weight) {
    return offerSlow({cell, entropy, weight, ParticleOrigin::Map});
  }

  // The score a cell must reach to have a chance (−∞ while the list is not full).
  float worstScore() const {
    return count_ < static_cast<int>(slots_.size()) || slots_.empty()
               ? -std::numeric_limits<float>::infinity()
               : slots_[count_ - 1].score();
  }

  // Free particles, best first (at most capacity()).
  std::span<const Particle> particles() const { return {slots_.data(), std::size_t(count_)}; }
  std::span<const Particle> forced() const { return forced_; }
  // How many offers changed the list in this rebuild (for tests and the benchmark).
  int moves() const { return moves_; }

 private:
  bool offerSlow(const Particle& candidate);
  bool conflicts(const grid::CellIndex& a, const grid::CellIndex& b) const {
    const int dx = a.x() - b.x();
    const int dy = a.y() - b.y();
    const int d2 = dx * dx + dy * dy;
    // The same cell always conflicts, so that a cell never holds two particles even with a
    // minimum distance of 0.
    return d2 == 0 || static_cast<double>(d2) < minDistance2_;
  }
  void insertSorted(const Particle& particle);

  std::vector<Particle> slots_;  // [0, count_) used, sorted best first
  std::vector<Particle> forced_;
  int count_ = 0;
  int moves_ = 0;
  grid::CellIndex blocker_ = grid::CellIndex::Zero();
  float blockerEntropy_ = 0.0F;
  float blockerWeight_ = 0.0F;
  bool haveBlocker_ = false;
  double minDistance_ = 0.0;
  double minDistance2_ = 0.0;
};

}  // namespace gaze
