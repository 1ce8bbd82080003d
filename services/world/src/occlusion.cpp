#include "world/occlusion.hpp"

#include <cmath>

namespace world {

void OcclusionScene::build(std::span<const WorldObject> objects,
                           const Eigen::Isometry2d& robotTworld, int self, double cameraHeight,
                           double reach) {
  occluders_.clear();
  for (const WorldObject& object : objects) {
    if (object.id == self || !object.obstacle) {
      continue;
    }
    const Footprint inRobot = object.footprint.transformed(robotTworld);
    if (inRobot.centre.norm() - inRobot.boundingRadius() > reach) {
      continue;
    }
    Occluder o;
    o.object = object.id;
    o.kind = object.kind;
    o.footprint = inRobot;
    o.height = object.height;
    o.shadow = Shadow::cast(inRobot, object.height, object.topScale, cameraHeight, reach);
    occluders_.push_back(o);
  }
}

ShadowHit OcclusionScene::firstHit(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                                   double length) const {
  ShadowHit best;
  best.s = length;
  for (std::size_t i = 0; i < occluders_.size(); ++i) {
    const Shadow& shadow = occluders_[i].shadow;
    // Quick rejection: the line passes the shadow's bounding disc.
    const Eigen::Vector2d rel = shadow.bounds().centre - start;
    const double lateral = direction.x() * rel.y() - direction.y() * rel.x();
    if (std::abs(lateral) > shadow.bounds().radius) {
      continue;
    }
    double entry = 0.0;
    double exit = 0.0;
    if (!shadow.clip(start, direction, entry, exit) || exit < 0.0 || entry > best.s) {
      continue;
    }
    if (entry <= 0.0) {
      best.kind = ShadowHit::Kind::Inside;
      best.s = 0.0;
      best.occluder = static_cast<int>(i);
      return best;
    }
    best.kind = ShadowHit::Kind::Entry;
    best.s = entry;
    best.occluder = static_cast<int>(i);
  }
  return best;
}

bool OcclusionScene::hidden(const Eigen::Vector2d& point, int ignore) const {
  for (const Occluder& o : occluders_) {
    if (o.object != ignore && o.shadow.contains(point)) {
      return true;
    }
  }
  return false;
}

}  // namespace world
