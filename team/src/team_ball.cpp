#include "team/team_ball.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "team/kalman_filter.hpp"

namespace team {

TeamBallSettings TeamBallSettings::from(const TeamParameters& team,
                                        const grid::MappingParameters& mapping) {
  TeamBallSettings s;
  s.velocityStdDev = team.teamBallVelocityStdDev;
  s.accelerationStdDev = team.ballAccelerationStdDev;
  s.gateProbability = team.teamBallGateProbability;
  s.validityDecayTime = team.teamBallValidityDecayTime;
  s.ownMinValidity = team.teamBallOwnMinValidity;
  s.maxAge = mapping.maxTeammodelAge;
  return s;
}

double TeamBallSettings::gate() const {
  return -2.0 * std::log1p(-std::clamp(gateProbability, 0.0, 1.0 - 1e-12));
}

TeamBall::TeamBall(const TeamBallSettings& settings) : settings_(settings) {}

void TeamBall::receive(std::uint16_t robot, const ShareBall& ball, double shareTime,
                       double reliability) {
  if (!ball.known() || !ballFault(ball).empty() || !std::isfinite(shareTime)) {
    return;  // no ball (the decoder has refused a malformed one before it got here)
  }
  const auto held = mates_.find(robot);
  if (held != mates_.end() && !(shareTime > held->second.shareTime)) {
    return;
  }
  Mate& mate = mates_[robot];
  mate.shareTime = shareTime;
  mate.ball = ball.model(shareTime);
  mate.reliability = std::clamp(reliability, 0.0, 1.0);
  mate.judged = false;
  ++received_;
}

void TeamBall::forget(std::uint16_t robot) {
  mates_.erase(robot);
}

void TeamBall::clear() {
  mates_.clear();
}

std::optional<BallEstimate> TeamBall::teammate(std::uint16_t robot, double now) const {
  const auto found = mates_.find(robot);
  if (found == mates_.end()) {
    return std::nullopt;
  }
  const Mate& m = found->second;
  // A share stamped up to the clock skew ahead is not predicted backwards.
  const double dt = std::max(0.0, now - m.ball.time);
  BallEstimate e;
  e.validity = std::max(0.0, m.ball.validity - dt / settings_.validityDecayTime);
  if (!(e.validity > 0.0) || now - m.ball.time > settings_.maxAge || !(m.reliability > 0.0)) {
    return std::nullopt;
  }
  // The constant-velocity model of kalman_filter.hpp with P = diag(Σ, σv²·I): the position block
  // of F·P·Fᵀ + Q is Σ + σv²·dt²·I + σa²·dt⁴/4·I.
  ConstantVelocityKalmanFilter::Covariance p = ConstantVelocityKalmanFilter::Covariance::Zero();
  p.topLeftCorner<2, 2>() = m.ball.covariance;
  p.bottomRightCorner<2, 2>() =
      Eigen::Matrix2d::Identity() * settings_.velocityStdDev * settings_.velocityStdDev;
  const Eigen::Matrix4d f = ConstantVelocityKalmanFilter::transition(dt);
  const ConstantVelocityKalmanFilter model(settings_.accelerationStdDev);
  const Eigen::Matrix4d predicted = f * p * f.transpose() + model.processNoise(dt);
  e.position = m.ball.position + m.ball.velocity * dt;
  e.velocity = m.ball.velocity;
  // Reliability r: the sender's information counts r times (r = 0.5, as if half an observation).
  e.covariance = predicted.topLeftCorner<2, 2>() / m.reliability;
  return e;
}

namespace {

// Squared Mahalanobis distance of two estimates under their summed covariance.
double distance2(const BallEstimate& a, const BallEstimate& b) {
  const Eigen::Matrix2d s = a.covariance + b.covariance;
  const Eigen::Vector2d d = b.position - a.position;
  if (!(s.determinant() > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  return d.dot(s.inverse() * d);
}

// The Kalman update of `x` with the measurement `z` (H = I on the position).
void kalmanUpdate(BallEstimate& x, const BallEstimate& z) {
  const Eigen::Matrix2d gain = x.covariance * (x.covariance + z.covariance).inverse();
  x.position += gain * (z.position - x.position);
  x.velocity += gain * (z.velocity - x.velocity);
  // Joseph form, symmetric in floating point: (I − K)P(I − K)ᵀ + K R Kᵀ.
  const Eigen::Matrix2d ik = Eigen::Matrix2d::Identity() - gain;
  x.covariance = ik * x.covariance * ik.transpose() + gain * z.covariance * gain.transpose();
  x.validity = std::max(x.validity, z.validity);
}

}  // namespace

TeamBall::Result TeamBall::fuse(double now, const grid::BallModel* own) {
  struct Candidate {
    std::uint16_t robot;
    BallEstimate estimate;
  };
  std::vector<Candidate> mates;
  for (const auto& [robot, mate] : mates_) {
    if (const std::optional<BallEstimate> e = teammate(robot, now)) {
      mates.push_back({robot, *e});
    }
  }
  Result result;
  const double gate = settings_.gate();
  BallEstimate reference;
  std::optional<std::size_t> referenceMate;  // when the reference is a teammate's
  if (own != nullptr && own->validity >= settings_.ownMinValidity && own->position.allFinite() &&
      own->covariance.allFinite() && own->covariance.determinant() > 0.0) {
    reference.position = own->position;
    reference.velocity = own->velocity.allFinite() ? own->velocity : Eigen::Vector2d::Zero();
    reference.covariance = own->covariance;
    reference.validity = std::clamp(own->validity, 0.0, 1.0);
    result.ownTookPart = true;
  } else if (!mates.empty()) {
    // The consensus: the ball most others agree with; ties to the more precise, then the lower id
    // (mates is in robot order and the first best is kept).
    int bestAgree = -1;
    double bestDet = 0.0;
    for (std::size_t i = 0; i < mates.size(); ++i) {
      int agree = 0;
      for (std::size_t j = 0; j < mates.size(); ++j) {
        agree += j != i && distance2(mates[i].estimate, mates[j].estimate) <= gate ? 1 : 0;
      }
      const double det = mates[i].estimate.covariance.determinant();
      if (agree > bestAgree || (agree == bestAgree && det < bestDet)) {
        bestAgree = agree;
        bestDet = det;
        referenceMate = i;
      }
    }
    reference = mates[*referenceMate].estimate;
  } else {
    return result;
  }
  result.valid = true;
  BallEstimate fused = reference;
  for (std::size_t i = 0; i < mates.size(); ++i) {
    Mate& mate = mates_.at(mates[i].robot);
    if (referenceMate && *referenceMate == i) {
      ++result.teammatesFused;
    } else if (distance2(reference, mates[i].estimate) <= gate) {
      kalmanUpdate(fused, mates[i].estimate);
      ++result.teammatesFused;
    } else {
      ++result.teammatesRejected;
      if (!mate.judged) {
        ++rejected_;
        mate.judged = true;
      }
      continue;
    }
    if (!mate.judged) {
      ++fused_;
      mate.judged = true;
    }
  }
  result.ball.time = now;
  result.ball.position = fused.position;
  result.ball.velocity = fused.velocity;
  result.ball.covariance = fused.covariance;
  result.ball.validity = fused.validity;
  return result;
}

}  // namespace team
