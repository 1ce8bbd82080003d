// Ball percepts of the simulated camera (issue 3; the ball model feeds the map objects of 6.1.5
// and the gaze control of 6.3): the ball is seen when it is in the image, within range and not
// hidden by an obstacle, and is located by projecting its image position with the measured head.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "grid/camera_model.hpp"
#include "grid/percepts.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"

namespace world {

struct BallPercept {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // robot frame, on the ground (m)
  // Robot frame, from CameraModel::groundStdDev with the head σ and the pixel noise.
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
  BallPerceptor(const grid::CameraModel& camera, const BallPerceptorParameters& parameters);

  // `ball`: the ball's ground contact point in robot coordinates (truth). `head`: the reading
  // that goes with the image (measured angles and their σ).
  std::optional<BallPercept> perceive(double time, const grid::PanTilt& trueHead,
                                      const grid::HeadState& head, const Eigen::Vector2d& ball,
                                      double ballRadius, const OcclusionScene& scene,
                                      Random& rng) const;

 private:
  grid::CameraModel camera_;
  BallPerceptorParameters params_;
  double tanHalfHorizontal_;
  double tanHalfVertical_;
};

}  // namespace world
