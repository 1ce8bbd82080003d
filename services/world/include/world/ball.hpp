// The ball of the simulated world (issue 3): it rolls with constant rolling friction, can be
// kicked, bounces off robots, poles, boxes and goals, and stays on the carpet (2.2, table 2.1).
#pragma once

#include <Eigen/Core>
#include <span>

#include "grid/field_geometry.hpp"
#include "world/objects.hpp"

namespace world {

// Table 2.1 gives no ball size: the default is grid::kBallDiameter, the one statement of it that
// the mapping and the gaze use too. A ball on carpet slows by about 0.6 m/s², so a 2.5 m/s kick
// rolls some 5 m.
struct BallParameters {
  double radius = 0.5 * grid::kBallDiameter;  // m
  double rollingDeceleration = 0.6;           // m/s²
  double restitution = 0.5;                   // bounce off objects (normal speed kept)
  double borderRestitution = 0.3;             // bounce off the carpet's edge
  int substeps = 4;  // per step, so a fast ball does not pass through a post
};

struct BallState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world frame (m)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

class Ball {
 public:
  // `carpetHalfSize`: half the carpet's extent (field plus border strip), the ball's bounds.
  Ball(const BallParameters& parameters, const BallState& initial,
       const Eigen::Vector2d& carpetHalfSize);

  // Sets the ball's velocity (a kick replaces whatever it was doing).
  void kick(const Eigen::Vector2d& velocity) { state_.velocity = velocity; }
  void place(const BallState& state) { state_ = state; }
  // Rolls for dt. Under constant deceleration the step is integrated exactly (the ball stops
  // after v²/2a), then contacts push it out of objects and reflect its velocity relative to
  // theirs.
  void step(double dt, std::span<const WorldObject> objects);

  const BallState& state() const { return state_; }
  const BallParameters& parameters() const { return params_; }

 private:
  void roll(double dt);
  void collide(std::span<const WorldObject> objects);

  BallParameters params_;
  BallState state_;
  Eigen::Vector2d carpetHalfSize_;
};

}  // namespace world
