// The ground footprint of a world object (issue 3; obstacles of 5.2, truth of 7.2-7.4): a disc
// for robots, poles, pylons and goal posts, an oriented rectangle for boxes and goals. Used for
// occlusion, collisions, random placement and the rasterised truth grid.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace world {

enum class Shape : std::uint8_t { Circle, Rectangle };

// Where a point is relative to a footprint: signed distance to its boundary (negative inside)
// and the outward unit normal of the boundary point nearest to it.
struct Contact {
  double distance = 0.0;
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
};

struct Footprint {
  Shape shape = Shape::Circle;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;                                 // Circle (m)
  Eigen::Vector2d halfSize = Eigen::Vector2d::Zero();  // Rectangle, along its own axes (m)
  double heading = 0.0;                                // Rectangle: direction of its x axis (rad)

  static Footprint circle(const Eigen::Vector2d& centre, double radius);
  // `size` is the full extent along the rectangle's own x and y axes.
  static Footprint rectangle(const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                             double heading);

  bool contains(const Eigen::Vector2d& point) const { return contact(point).distance <= 0.0; }
  Contact contact(const Eigen::Vector2d& point) const;
  // Radius of the smallest disc about `centre` that holds the footprint.
  double boundingRadius() const;
  // Rectangle corners, counter-clockwise, starting at (−x, −y) of its own axes.
  std::array<Eigen::Vector2d, 4> corners() const;
  // The same footprint expressed in another frame (aTb maps this frame b into a).
  Footprint transformed(const Eigen::Isometry2d& aTb) const;
  double area() const;
};

// Distance between two footprints' boundaries, negative when they overlap. Exact for discs and
// disc-rectangle pairs; for two rectangles the largest separating-axis gap, a lower bound of the
// distance that is enough to keep random placements apart.
double separation(const Footprint& a, const Footprint& b);

}  // namespace world
