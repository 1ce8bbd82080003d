// Ball percepts of the simulated camera (issue 3; the ball model feeds the map objects of 6.1.5
// and the gaze control of 6.3): the ball is seen when it is in the image, within range and not
// hidden by an obstacle, and is located by projecting its image position with the nominal chain
// (the measured head; no sway, no mounting error).
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "grid/percepts.hpp"
#include "world/camera_rig.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"

namespace world {

struct BallPercept {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // robot frame, on the ground (m)
  // Robot frame, from CameraRig::groundStdDev with the head σ and the pixel noise.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

// A small orange ball is found reliably up to about 4 m; its centre is located to a pixel or so.
struct BallPerceptorParameters {
  double maxDistance = 4.0;            // m
  double detectionProbability = 0.95;  // per frame when visible
  double pixelStdDev = 0.003;          // rad, in both image directions
};

class BallPerceptor {
 public:
  BallPerceptor(const CameraRig& camera, const BallPerceptorParameters& parameters);

  // `ball`: the ball's ground contact point in robot coordinates (truth). `trueCamera`: the
  // camera at the exposure; `nominalCamera`: the perception's chain from the reading `head`
  // (measured angles and their σ). `scene` is in the frame below the true optical centre,
  // `sceneOrigin` (robot frame).
  std::optional<BallPercept> perceive(double time, const Eigen::Isometry3d& trueCamera,
                                      const Eigen::Isometry3d& nominalCamera,
                                      const grid::HeadState& head, const Eigen::Vector2d& ball,
                                      double ballRadius, const OcclusionScene& scene,
                                      const Eigen::Vector2d& sceneOrigin, Random& rng) const;

 private:
  CameraRig camera_;
  BallPerceptorParameters params_;
};

}  // namespace world
