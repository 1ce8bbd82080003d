#include "world/ball_perceptor.hpp"

#include <cmath>

namespace world {

BallPerceptor::BallPerceptor(const CameraRig& camera, const BallPerceptorParameters& parameters)
    : camera_(camera), params_(parameters) {}

std::optional<BallPercept> BallPerceptor::perceive(
    double time, const Eigen::Isometry3d& trueCamera, const Eigen::Isometry3d& nominalCamera,
    const grid::HeadState& head, const Eigen::Vector2d& ball, double ballRadius,
    const OcclusionScene& scene, const Eigen::Vector2d& sceneOrigin, Random& rng) const {
  const double distance = ball.norm();
  if (distance > params_.maxDistance) {
    return std::nullopt;
  }
  const std::optional<Eigen::Vector2d> centre =
      camera_.projectToImage(trueCamera, Eigen::Vector3d(ball.x(), ball.y(), ballRadius));
  if (!centre || std::abs(centre->x()) > 1.0 || std::abs(centre->y()) > 1.0 ||
      scene.hidden(ball - sceneOrigin)) {
    return std::nullopt;
  }
  // Always draw both, so the stream does not depend on the detection's outcome.
  const double detect = rng.uniform();
  const std::optional<Eigen::Vector2d> contact =
      camera_.projectToImage(trueCamera, Eigen::Vector3d(ball.x(), ball.y(), 0.0));
  const double du = rng.normal(params_.pixelStdDev);
  const double dv = rng.normal(params_.pixelStdDev);
  if (detect >= params_.detectionProbability || !contact) {
    return std::nullopt;
  }
  // The ball's ground contact point in the image, moved by the pixel noise (angles turned into
  // image units by dv/dθ = (1 + (v·t)²)/t), projected with the nominal chain.
  const double th = camera_.tanHalfHorizontal();
  const double tv = camera_.tanHalfVertical();
  const double u = contact->x() + du * (1.0 + std::pow(contact->x() * th, 2)) / th;
  const double v = contact->y() + dv * (1.0 + std::pow(contact->y() * tv, 2)) / tv;
  const std::optional<Eigen::Vector2d> ground = camera_.groundIntersection(nominalCamera, u, v);
  if (!ground || ground->norm() > camera_.parameters().maxDistance) {
    return std::nullopt;
  }
  BallPercept percept;
  percept.time = time;
  percept.position = *ground;
  const double panSigma = std::hypot(head.panStdDev, params_.pixelStdDev);
  const double tiltSigma = std::hypot(head.tiltStdDev, params_.pixelStdDev);
  const Eigen::Vector2d sigma = camera_.groundStdDev(*ground, panSigma, tiltSigma);
  const Eigen::Matrix2d rotation =
      Eigen::Rotation2Dd(std::atan2(ground->y(), ground->x())).toRotationMatrix();
  // Floor of 1 cm so that a percept right below the camera still has a proper covariance.
  const Eigen::Vector2d variances = sigma.cwiseMax(0.01).cwiseAbs2();
  percept.covariance = rotation * variances.asDiagonal() * rotation.transpose();
  return percept;
}

}  // namespace world
