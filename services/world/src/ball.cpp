#include "world/ball.hpp"

#include <algorithm>
#include <cmath>

namespace world {

Ball::Ball(const BallParameters& parameters, const BallState& initial,
           const Eigen::Vector2d& carpetHalfSize)
    : params_(parameters), state_(initial), carpetHalfSize_(carpetHalfSize) {}

void Ball::step(double dt, std::span<const WorldObject> objects) {
  const int n = std::max(params_.substeps, 1);
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    roll(h);
    collide(objects);
  }
}

void Ball::roll(double dt) {
  const double speed = state_.velocity.norm();
  if (speed <= 0.0) {
    return;
  }
  const double a = params_.rollingDeceleration;
  const Eigen::Vector2d direction = state_.velocity / speed;
  if (a <= 0.0 || speed > a * dt) {
    const double newSpeed = speed - a * dt;
    state_.position += direction * (0.5 * (speed + newSpeed) * dt);
    state_.velocity = direction * newSpeed;
  } else {
    // Stops within this step, after speed²/2a.
    state_.position += direction * (speed * speed / (2.0 * a));
    state_.velocity.setZero();
  }
}

void Ball::collide(std::span<const WorldObject> objects) {
  for (const WorldObject& o : objects) {
    if (!o.obstacle) {
      continue;
    }
    const Contact c = o.footprint.contact(state_.position);
    const double penetration = params_.radius - c.distance;
    if (penetration <= 0.0) {
      continue;
    }
    state_.position += c.normal * penetration;
    const Eigen::Vector2d relative = state_.velocity - o.velocity;
    const double normalSpeed = relative.dot(c.normal);
    if (normalSpeed < 0.0) {
      state_.velocity -= (1.0 + params_.restitution) * normalSpeed * c.normal;
    }
  }
  for (int axis = 0; axis < 2; ++axis) {
    const double limit = carpetHalfSize_[axis] - params_.radius;
    if (std::abs(state_.position[axis]) > limit) {
      state_.position[axis] = std::copysign(limit, state_.position[axis]);
      if (state_.velocity[axis] * state_.position[axis] > 0.0) {
        state_.velocity[axis] *= -params_.borderRestitution;
      }
    }
  }
}

}  // namespace world
