// Team-aware gaze (beyond the thesis; 6.3.1's EntropyGridMap with the team fusion of 8.1): per
// cell the teammates' evidence as the gaze should count it, so that the gaze's cell entropy is
// the entropy of the fused cell: agreement lowers it, disagreement raises it.
#pragma once

#include <span>
#include <vector>

#include "grid/grid_map.hpp"
#include "team/team_fusion.hpp"

namespace team {

// Per cell i, p_team,i = σ(w · g_i · L_i), where
// - L_i is TeamFusion::teamEvidence, the teammates' tempered, summed, clamped log-odds (the same
//   evidence the OccupancyGridMap composition adds to the own map),
// - w is team-gaze-weight,
// - g_i = clamp((d_i − r0)/Δr, 0, 1) the own priority: d_i the cell centre's distance from the
//   robot, r0 team-gaze-own-radius, Δr team-gaze-own-ramp. Near the robot (its front and the
//   ground it walks on in the next seconds) its own evidence alone sets the entropy, so a
//   teammate's 20 cm, up to 3 s old view never makes the robot skip looking where it walks.
// Cells no teammate knows (and those within r0) hold 0.5. The values are probabilities in [0, 1],
// so they travel in gridgaze/gaze_feed's team_coverage as they are, and libgaze computes the
// cell entropy H(σ(logit(p_own) + logit(p_team))) (entropy_grid_map.hpp).
class TeamCoverage {
 public:
  struct Settings {
    double weight = TeamParameters{}.teamGazeWeight;
    double ownRadius = TeamParameters{}.teamGazeOwnRadius;  // m
    double ownRamp = TeamParameters{}.teamGazeOwnRamp;      // m
    static Settings from(const TeamParameters& parameters);
  };

  TeamCoverage(const grid::GridMapBase& map, const Settings& settings);

  // Recomputes every cell from the teammates' current shares, the robot at `robot`.
  void update(const TeamFusion& fusion, double now, const Eigen::Vector2d& robot);
  // Per cell of the map given to the constructor, row-major, x fastest, each in [0, 1].
  std::span<const float> values() const { return values_; }
  float value(int x, int y) const { return values_[geometry_.linearIndex(x, y)]; }
  // The own-priority factor g at distance d from the robot.
  double ownPriority(double distance) const;
  const grid::GridMapBase& geometry() const { return geometry_; }
  const Settings& settings() const { return settings_; }

 private:
  grid::GridMapBase geometry_;
  Settings settings_;
  std::vector<float> evidence_;  // L_i of the last update
  std::vector<float> values_;
};

}  // namespace team
