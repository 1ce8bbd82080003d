#include "world/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace world {
namespace {

Eigen::Matrix2d rotation(double angle) {
  return Eigen::Rotation2Dd(angle).toRotationMatrix();
}

// Gap between two convex polygons along the normals of their edges (separating axis theorem).
double polygonGap(const std::array<Eigen::Vector2d, 4>& a,
                  const std::array<Eigen::Vector2d, 4>& b) {
  double best = -std::numeric_limits<double>::infinity();
  const auto axesOf = [&](const std::array<Eigen::Vector2d, 4>& poly) {
    for (std::size_t i = 0; i < 2; ++i) {
      const Eigen::Vector2d edge = poly[i + 1] - poly[i];
      const Eigen::Vector2d axis = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
      double minA = std::numeric_limits<double>::infinity();
      double maxA = -minA;
      double minB = minA;
      double maxB = -minA;
      for (const Eigen::Vector2d& p : a) {
        minA = std::min(minA, axis.dot(p));
        maxA = std::max(maxA, axis.dot(p));
      }
      for (const Eigen::Vector2d& p : b) {
        minB = std::min(minB, axis.dot(p));
        maxB = std::max(maxB, axis.dot(p));
      }
      best = std::max(best, std::max(minB - maxA, minA - maxB));
    }
  };
  axesOf(a);
  axesOf(b);
  return best;
}

}  // namespace

Footprint Footprint::circle(const Eigen::Vector2d& centre, double radius) {
  Footprint f;
  f.shape = Shape::Circle;
  f.centre = centre;
  f.radius = radius;
  return f;
}

Footprint Footprint::rectangle(const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                               double heading) {
  Footprint f;
  f.shape = Shape::Rectangle;
  f.centre = centre;
  f.halfSize = 0.5 * size;
  f.heading = heading;
  return f;
}

Contact Footprint::contact(const Eigen::Vector2d& point) const {
  if (shape == Shape::Circle) {
    const Eigen::Vector2d offset = point - centre;
    const double d = offset.norm();
    Contact c;
    c.distance = d - radius;
    c.normal = d > 1e-12 ? Eigen::Vector2d(offset / d) : Eigen::Vector2d::UnitX();
    return c;
  }
  const Eigen::Matrix2d r = rotation(heading);
  const Eigen::Vector2d local = r.transpose() * (point - centre);
  const Eigen::Vector2d q = local.cwiseAbs() - halfSize;
  Contact c;
  if (q.x() > 0.0 || q.y() > 0.0) {
    const Eigen::Vector2d outside = q.cwiseMax(0.0);
    c.distance = outside.norm();
    const Eigen::Vector2d n(local.x() < 0.0 ? -outside.x() : outside.x(),
                            local.y() < 0.0 ? -outside.y() : outside.y());
    c.normal = r * (n / c.distance);
  } else {
    // Inside: leave through the nearer side.
    c.distance = std::max(q.x(), q.y());
    const Eigen::Vector2d n = q.x() > q.y() ? Eigen::Vector2d(local.x() < 0.0 ? -1.0 : 1.0, 0.0)
                                            : Eigen::Vector2d(0.0, local.y() < 0.0 ? -1.0 : 1.0);
    c.normal = r * n;
  }
  return c;
}

double Footprint::boundingRadius() const {
  return shape == Shape::Circle ? radius : halfSize.norm();
}

std::array<Eigen::Vector2d, 4> Footprint::corners() const {
  const Eigen::Matrix2d r = rotation(heading);
  const double hx = halfSize.x();
  const double hy = halfSize.y();
  return {centre + r * Eigen::Vector2d(-hx, -hy), centre + r * Eigen::Vector2d(hx, -hy),
          centre + r * Eigen::Vector2d(hx, hy), centre + r * Eigen::Vector2d(-hx, hy)};
}

Footprint Footprint::transformed(const Eigen::Isometry2d& aTb) const {
  Footprint f = *this;
  f.centre = aTb * centre;
  if (shape == Shape::Rectangle) {
    f.heading = heading + Eigen::Rotation2Dd(aTb.rotation()).angle();
  }
  return f;
}

double Footprint::area() const {
  return shape == Shape::Circle ? std::numbers::pi * radius * radius
                                : 4.0 * halfSize.x() * halfSize.y();
}

double separation(const Footprint& a, const Footprint& b) {
  if (a.shape == Shape::Circle && b.shape == Shape::Circle) {
    return (a.centre - b.centre).norm() - a.radius - b.radius;
  }
  if (a.shape == Shape::Circle) {
    return b.contact(a.centre).distance - a.radius;
  }
  if (b.shape == Shape::Circle) {
    return a.contact(b.centre).distance - b.radius;
  }
  return polygonGap(a.corners(), b.corners());
}

}  // namespace world
