// The objects of the simulated KidSize field (issue 3, thesis 2.2 and 7.2-7.4): robots of both
// teams, the goals (posts and the box behind the goal line), the two poles at the centre line,
// and test objects (poles, pylons, boxes). Each has a footprint, a height and a velocity.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "grid/field_geometry.hpp"
#include "world/footprint.hpp"

namespace world {

enum class ObjectKind : std::uint8_t {
  Robot,      // a robot of either team (a cylinder)
  Pole,       // a test pole (figure 7.2, table 7.4)
  Pylon,      // a test pylon, a cone (figures 6.5, 6.6)
  Box,        // a test box (figure 7.2)
  GoalPost,   // a post of a goal
  Goal,       // the box between the posts and the back of the goal
  FieldPole,  // one of the two landmark poles at the centre line (2.2)
};

std::string_view toString(ObjectKind kind);

struct WorldObject {
  int id = -1;  // index in World::objects()
  std::string name;
  ObjectKind kind = ObjectKind::Pole;
  int team = 0;         // robots: team number; 0 for everything else
  Footprint footprint;  // world frame, at the current time
  double height = 0.0;  // m
  // Radius of the top over the radius of the base: 1 for cylinders, less for cones (pylons).
  double topScale = 1.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s, world frame
  // Seen by the obstacle perceptor and kept in the truth grid. Off only for a robot that is
  // taken out of the scene.
  bool obstacle = true;
};

// Heights of the field's objects; table 2.1 gives none. A KidSize goal of 2010 was 0.8 m high
// to its crossbar (the exact value does not matter: it is taller than the camera, so it hides
// everything behind it); the landmark poles have three 0.15 m segments (2.2).
struct FieldObjectParameters {
  double goalHeight = 0.8;   // m
  double poleHeight = 0.45;  // m
};

// Goals (two posts, then the goal box, own goal first) and the two centre-line poles.
std::vector<WorldObject> fieldObjects(const grid::FieldGeometry& field,
                                      const FieldObjectParameters& parameters);

}  // namespace world
