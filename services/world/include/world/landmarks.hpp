// Landmarks for the simulated self-localization (2.2, 6.2.1): the two centre-line poles, the
// goal posts and the line crossings (penalty marks, kick-off point). A landmark counts as seen
// when it is in the image, near enough and not hidden behind an obstacle.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "grid/field_geometry.hpp"
#include "world/camera_rig.hpp"
#include "world/objects.hpp"
#include "world/occlusion.hpp"

namespace world {

enum class LandmarkType : std::uint8_t { FieldPole, GoalPost, PenaltyMark, KickOffPoint };

struct WorldLandmark {
  LandmarkType type = LandmarkType::PenaltyMark;
  std::string name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world frame
  int object = -1;      // the WorldObject of a pole or post, −1 for a line crossing
  double radius = 0.0;  // of a pole or post
};

// Poles and posts from the field's objects, line crossings from the field geometry.
std::vector<WorldLandmark> worldLandmarks(const grid::FieldGeometry& field,
                                          std::span<const WorldObject> objects);

// One landmark seen in an image, where the perception puts it (robot frame).
struct LandmarkPercept {
  int landmark = -1;  // index into the World's landmark list
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// Poles and posts are large and seen across the field; line crossings are small marks.
struct LandmarkPerceptorParameters {
  double maxDistance = 5.0;              // m
  double lineCrossingMaxDistance = 3.0;  // m
};

class LandmarkPerceptor {
 public:
  LandmarkPerceptor(const CameraRig& camera, const LandmarkPerceptorParameters& parameters);

  // Appends the landmarks the true camera sees, projected with the nominal one. `scene` is in
  // the frame below the true optical centre, `sceneOrigin` (robot frame).
  void perceive(std::span<const WorldLandmark> landmarks, const Eigen::Isometry2d& robotTworld,
                const Eigen::Isometry3d& trueCamera, const Eigen::Isometry3d& nominalCamera,
                const OcclusionScene& scene, const Eigen::Vector2d& sceneOrigin,
                std::vector<LandmarkPercept>& seen) const;

 private:
  CameraRig camera_;
  LandmarkPerceptorParameters params_;
};

}  // namespace world
