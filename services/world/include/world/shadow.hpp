// The ground region a standing object hides from the head camera (5.2, figures 5.1 and 6.7):
// the central projection of the object from the camera's optical centre onto the ground. A
// scanline's first obstacle pixel from the bottom is where its ground line enters a shadow.
#pragma once

#include <Eigen/Core>
#include <array>

#include "world/footprint.hpp"

namespace world {

struct Disc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

// A ray from the camera to a ground point g passes through a vertical prism standing on the
// footprint F with height h exactly when g lies in the union of the segments [p, k·p] over
// p ∈ F, k = H / (H − h) (H: camera height, points relative to the ground point below the
// camera). That union is convex: for a disc it is the hull of the base disc and the projected
// top disc, for a rectangle the hull of its corners and their projections. Ground points in it
// are hidden; a pixel whose ray ends in it sees the object, at its base only if the point lies
// in F itself, otherwise on its side (the phantom percepts of figure 5.1a).
class Shadow {
 public:
  // `footprint` in the frame whose origin lies below the optical centre (the robot frame).
  // `topScale`: radius of the top over the radius of the base (1 for cylinders, less for
  // cones such as pylons; ignored for rectangles). `reach`: no question is asked beyond this
  // distance (the camera's maximum distance); an object as tall as the camera or taller casts
  // an unbounded shadow, which is cut there.
  static Shadow cast(const Footprint& footprint, double height, double topScale,
                     double cameraHeight, double reach);

  // The interval [entry, exit] of the line origin + s·direction (|direction| = 1) inside the
  // shadow; false when the line misses it.
  bool clip(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double& entry,
            double& exit) const;
  bool contains(const Eigen::Vector2d& point) const;
  // A disc that holds the whole shadow (for quick rejection).
  const Disc& bounds() const { return bounds_; }

 private:
  std::array<Disc, 2> discs_{};
  int discCount_ = 0;
  std::array<Eigen::Vector2d, 8> polygon_{};  // convex, counter-clockwise
  int polygonSize_ = 0;
  Disc bounds_;
};

}  // namespace world
