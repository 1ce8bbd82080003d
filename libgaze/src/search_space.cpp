#include "gaze/search_space.hpp"

namespace gaze {

SearchSpace::SearchSpace(const SearchLimits& limits, const grid::Pose2& worldTrobot,
                         const Eigen::Vector2d& focusRobot, const BodyExclusion* body)
    : limits_(limits),
      pose_(worldTrobot),
      robotTworld_(worldTrobot.transform().inverse()),
      focus_(focusRobot),
      focusDistance_(focusRobot.norm()),
      focusBearing_(std::atan2(focusRobot.y(), focusRobot.x())),
      outerRadius_(std::min(limits.maxDistance, focusRobot.norm() + limits.costMaxDistance)),
      body_(body != nullptr && !body->empty() ? body : nullptr),
      focusDistanceF_(static_cast<float>(focusDistance_)),
      focusBearingF_(static_cast<float>(focusBearing_)),
      invMaxDistance_(static_cast<float>(1.0 / limits.maxDistance)),
      invOpeningAngle_(static_cast<float>(1.0 / limits.openingAngle)),
      invCostDistance_(static_cast<float>(1.0 / limits.costMaxDistance)),
      invCostAngle_(static_cast<float>(1.0 / limits.costMaxAngle)) {}

CellWeights SearchSpace::evaluate(const Eigen::Vector2d& p) const {
  CellWeights w;
  const double distance = p.norm();
  const double bearing = std::atan2(p.y(), p.x());
  w.spaceDistance = omega(distance, limits_.maxDistance);                                // 6.26
  w.spaceAngle = omega(std::abs(bearing), limits_.openingAngle);                         // 6.27
  w.space = w.spaceDistance * w.spaceAngle;                                              // 6.28
  w.costDistance = omega(std::abs(distance - focusDistance_), limits_.costMaxDistance);  // 6.30
  w.costAngle = omega(std::abs(grid::normalizeAngle(bearing - focusBearing_)),
                      limits_.costMaxAngle);  // 6.31
  w.cost = w.costDistance * w.costAngle;      // 6.32
  w.body = body_ != nullptr &&
           body_->excludesGround(static_cast<float>(distance), static_cast<float>(bearing));
  w.total = w.body ? 0.0 : w.space * w.cost;  // 6.33
  return w;
}

}  // namespace gaze
