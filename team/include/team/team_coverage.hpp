// Team-aware gaze (beyond the thesis; 6.3.1's EntropyGridMap with B-Human's FieldCoverage idea):
// a per-cell factor that lowers the entropy of cells teammates observe, so that robots spread
// their attention instead of all watching the same region.
#pragma once

#include <span>
#include <vector>

#include "grid/grid_map.hpp"
#include "team/team_fusion.hpp"

namespace team {

// factor(i) = 1 − w · max over teammates t of (s_t · c_t,i), where
// - w is team-coverage-weight,
// - s_t the teammate's share weight at `now` (its age and localization reliability, TeamFusion),
// - c_t,i = |2p − 1| the confidence of the teammate's value p in cell i.
// The teammate's confidence already says how recently it saw the cell: a CountGridCell seen
// free or occupied and then aged has |2p − 1| = its reliability, 1 − Δt/t_max (6.2, 6.3). So
// no per-cell timestamps have to travel. Cells no teammate knows get factor 1.
//
// libgaze multiplies the entropy it derives from the ObstacleGridMap (2.20) by factor(i),
// before it adds the map objects' entropy (6.3.1): H'(i) = H(p_i) · factor(i).
class TeamCoverage {
 public:
  TeamCoverage(const grid::GridMapBase& map, double weight);

  // Recomputes every factor from the teammates' current shares.
  void update(const TeamFusion& fusion, double now);
  // Per cell of the map given to the constructor, row-major, x fastest, each in [1 − w, 1].
  std::span<const float> factors() const { return factors_; }
  float factor(int x, int y) const { return factors_[geometry_.linearIndex(x, y)]; }
  const grid::GridMapBase& geometry() const { return geometry_; }
  void setWeight(double weight);
  double weight() const { return weight_; }

 private:
  grid::GridMapBase geometry_;
  double weight_;
  std::vector<float> coverage_;  // max of s·c per cell
  std::vector<float> factors_;
};

}  // namespace team
