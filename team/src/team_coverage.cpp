#include "team/team_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace team {

TeamCoverage::Settings TeamCoverage::Settings::from(const TeamParameters& p) {
  return {p.teamGazeWeight, p.teamGazeOwnRadius, p.teamGazeOwnRamp};
}

TeamCoverage::TeamCoverage(const grid::GridMapBase& map, const Settings& settings)
    : geometry_(map), settings_(settings), values_(map.cellCount(), grid::kUnknown) {}

double TeamCoverage::ownPriority(double distance) const {
  if (!(settings_.ownRamp > 0.0)) {
    return distance >= settings_.ownRadius ? 1.0 : 0.0;
  }
  return std::clamp((distance - settings_.ownRadius) / settings_.ownRamp, 0.0, 1.0);
}

void TeamCoverage::update(const TeamFusion& fusion, double now, const Eigen::Vector2d& robot) {
  std::fill(values_.begin(), values_.end(), grid::kUnknown);
  const double w = std::max(0.0, settings_.weight);
  if (!fusion.mapGeometry().sameGeometry(geometry_) || !(w > 0.0) ||
      fusion.teamEvidence(now, evidence_) == 0) {
    return;
  }
  // g is 1 beyond r0 + Δr; only the cells within that disc need their distance.
  const double full = settings_.ownRadius + std::max(0.0, settings_.ownRamp);
  const bool robotKnown = robot.allFinite();
  for (int y = 0; y < geometry_.sizeY(); ++y) {
    for (int x = 0; x < geometry_.sizeX(); ++x) {
      const std::size_t i = geometry_.linearIndex(x, y);
      const float l = evidence_[i];
      if (l == 0.0F) {
        continue;
      }
      double g = 1.0;
      if (robotKnown) {
        const double d = (geometry_.cellCentreToWorld({x, y}) - robot).norm();
        g = d >= full ? 1.0 : ownPriority(d);
      }
      if (g > 0.0) {
        values_[i] = grid::probabilityFromLogOdds(static_cast<float>(w * g) * l);
      }
    }
  }
}

}  // namespace team
