#include "world/landmarks.hpp"

#include <cmath>

namespace world {

std::vector<WorldLandmark> worldLandmarks(const grid::FieldGeometry& field,
                                          std::span<const WorldObject> objects) {
  std::vector<WorldLandmark> landmarks;
  for (const WorldObject& o : objects) {
    if (o.kind != ObjectKind::FieldPole && o.kind != ObjectKind::GoalPost) {
      continue;
    }
    WorldLandmark l;
    l.type = o.kind == ObjectKind::FieldPole ? LandmarkType::FieldPole : LandmarkType::GoalPost;
    l.name = o.name;
    l.position = o.footprint.centre;
    l.object = o.id;
    l.radius = o.footprint.radius;
    landmarks.push_back(l);
  }
  for (const grid::Landmark& crossing : field.lineCrossings()) {
    WorldLandmark l;
    l.type = crossing.kind == grid::LandmarkKind::KickOffPoint ? LandmarkType::KickOffPoint
                                                               : LandmarkType::PenaltyMark;
    l.name = crossing.name;
    l.position = crossing.position;
    landmarks.push_back(l);
  }
  return landmarks;
}

LandmarkPerceptor::LandmarkPerceptor(const CameraRig& camera,
                                     const LandmarkPerceptorParameters& parameters)
    : camera_(camera), params_(parameters) {}

void LandmarkPerceptor::perceive(std::span<const WorldLandmark> landmarks,
                                 const Eigen::Isometry2d& robotTworld,
                                 const Eigen::Isometry3d& trueCamera,
                                 const Eigen::Isometry3d& nominalCamera,
                                 const OcclusionScene& scene, const Eigen::Vector2d& sceneOrigin,
                                 std::vector<LandmarkPercept>& seen) const {
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const WorldLandmark& l = landmarks[i];
    const Eigen::Vector2d centre = robotTworld * l.position;
    const double distance = centre.norm();
    const bool crossing = l.object < 0;
    if (distance > (crossing ? params_.lineCrossingMaxDistance : params_.maxDistance) ||
        distance < 1e-6) {
      continue;
    }
    // A pole or post is found by its base on the side facing the robot.
    const Eigen::Vector2d base = centre - l.radius * centre / distance;
    const std::optional<Eigen::Vector2d> pixel =
        camera_.projectToImage(trueCamera, Eigen::Vector3d(base.x(), base.y(), 0.0));
    if (!pixel || std::abs(pixel->x()) > 1.0 || std::abs(pixel->y()) > 1.0 ||
        scene.hidden(base - sceneOrigin, l.object)) {
      continue;
    }
    const std::optional<Eigen::Vector2d> measured =
        camera_.groundIntersection(nominalCamera, pixel->x(), pixel->y());
    if (!measured) {
      continue;
    }
    seen.push_back({static_cast<int>(i), *measured});
  }
}

}  // namespace world
