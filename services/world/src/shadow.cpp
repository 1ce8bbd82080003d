#include "world/shadow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace world {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Andrew's monotone chain; writes the counter-clockwise hull of `points` into `hull`.
int convexHull(std::array<Eigen::Vector2d, 8> points, int count,
               std::array<Eigen::Vector2d, 8>& hull) {
  std::sort(points.begin(), points.begin() + count,
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
              return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
            });
  std::array<Eigen::Vector2d, 16> chain{};
  int k = 0;
  for (int i = 0; i < count; ++i) {
    while (k >= 2 && cross(chain[k - 1] - chain[k - 2], points[i] - chain[k - 2]) <= 0.0) {
      --k;
    }
    chain[k++] = points[i];
  }
  const int lower = k + 1;
  for (int i = count - 2; i >= 0; --i) {
    while (k >= lower && cross(chain[k - 1] - chain[k - 2], points[i] - chain[k - 2]) <= 0.0) {
      --k;
    }
    chain[k++] = points[i];
  }
  const int size = std::min(k - 1, 8);
  for (int i = 0; i < size; ++i) {
    hull[i] = chain[i];
  }
  return size;
}

// Scale factor of the projection of the highest point that can matter, and that height. For an
// object lower than the camera it is H / (H − h); taller objects (and low ones far enough) are
// cut where their projection already lies beyond `reach`.
void projectionScale(double nearDistance, double height, double cameraHeight, double reach,
                     double& scale, double& cutHeight) {
  const double needed = std::clamp(1.5 * reach / std::max(nearDistance, 1e-3), 1.0, 1e4);
  const double full = height < cameraHeight ? cameraHeight / (cameraHeight - height)
                                            : std::numeric_limits<double>::infinity();
  scale = std::min(full, needed);
  cutHeight = std::min(height, cameraHeight * (1.0 - 1.0 / scale));
}

}  // namespace

Shadow Shadow::cast(const Footprint& footprint, double height, double topScale, double cameraHeight,
                    double reach) {
  Shadow s;
  s.polygon_.fill(Eigen::Vector2d::Zero());  // Eigen does not zero on value-initialisation
  if (footprint.shape == Shape::Circle) {
    const double nearDistance = footprint.centre.norm() - footprint.radius;
    double scale = 1.0;
    double cut = 0.0;
    projectionScale(nearDistance, height, cameraHeight, reach, scale, cut);
    const double topRadius =
        footprint.radius * (1.0 - (1.0 - topScale) * (height > 0.0 ? cut / height : 0.0));
    const Disc base{footprint.centre, footprint.radius};
    const Disc top{scale * footprint.centre, scale * topRadius};
    const Eigen::Vector2d between = top.centre - base.centre;
    const double d = between.norm();
    if (d + std::min(base.radius, top.radius) <= std::max(base.radius, top.radius)) {
      // One disc holds the other (the camera stands above the object, or it is flat).
      s.discs_[0] = base.radius >= top.radius ? base : top;
      s.discCount_ = 1;
    } else {
      // External tangents: their normal n meets n·(c₂ − c₁) = r₁ − r₂.
      const Eigen::Vector2d w = between / d;
      const Eigen::Vector2d wPerp(-w.y(), w.x());
      const double cosPhi = (base.radius - top.radius) / d;
      const double sinPhi = std::sqrt(std::max(0.0, 1.0 - cosPhi * cosPhi));
      const Eigen::Vector2d nPlus = cosPhi * w + sinPhi * wPerp;
      const Eigen::Vector2d nMinus = cosPhi * w - sinPhi * wPerp;
      s.discs_[0] = base;
      s.discs_[1] = top;
      s.discCount_ = top.radius > 1e-9 ? 2 : 1;
      std::array<Eigen::Vector2d, 8> quad{};
      quad[0] = base.centre + base.radius * nMinus;
      quad[1] = top.centre + top.radius * nMinus;
      quad[2] = top.centre + top.radius * nPlus;
      quad[3] = base.centre + base.radius * nPlus;
      s.polygonSize_ = convexHull(quad, 4, s.polygon_);
    }
    s.bounds_.centre = 0.5 * (base.centre + top.centre);
    s.bounds_.radius = 0.5 * d + std::max(base.radius, top.radius);
    return s;
  }
  const double nearDistance = footprint.contact(Eigen::Vector2d::Zero()).distance;
  double scale = 1.0;
  double cut = 0.0;
  projectionScale(nearDistance, height, cameraHeight, reach, scale, cut);
  const std::array<Eigen::Vector2d, 4> corners = footprint.corners();
  std::array<Eigen::Vector2d, 8> points{};
  for (std::size_t i = 0; i < 4; ++i) {
    points[i] = corners[i];
    points[i + 4] = scale * corners[i];
  }
  s.polygonSize_ = convexHull(points, 8, s.polygon_);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < s.polygonSize_; ++i) {
    centre += s.polygon_[i];
  }
  centre /= std::max(s.polygonSize_, 1);
  double radius = 0.0;
  for (int i = 0; i < s.polygonSize_; ++i) {
    radius = std::max(radius, (s.polygon_[i] - centre).norm());
  }
  s.bounds_ = {centre, radius};
  return s;
}

bool Shadow::clip(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double& entry,
                  double& exit) const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int i = 0; i < discCount_; ++i) {
    const Eigen::Vector2d rel = origin - discs_[i].centre;
    const double b = direction.dot(rel);
    const double c = rel.squaredNorm() - discs_[i].radius * discs_[i].radius;
    const double disc = b * b - c;
    if (disc < 0.0) {
      continue;
    }
    const double root = std::sqrt(disc);
    lo = std::min(lo, -b - root);
    hi = std::max(hi, -b + root);
  }
  if (polygonSize_ >= 3) {
    // Cyrus-Beck: inside every edge's half-plane n·(x − vᵢ) ≤ 0 (n outward).
    double in = -std::numeric_limits<double>::infinity();
    double out = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int i = 0; i < polygonSize_ && !miss; ++i) {
      const Eigen::Vector2d& a = polygon_[i];
      const Eigen::Vector2d& b = polygon_[(i + 1) % polygonSize_];
      const Eigen::Vector2d normal(b.y() - a.y(), a.x() - b.x());
      const double num = normal.dot(a - origin);
      const double den = normal.dot(direction);
      if (std::abs(den) < 1e-15) {
        miss = num < 0.0;
        continue;
      }
      const double t = num / den;
      if (den > 0.0) {
        out = std::min(out, t);
      } else {
        in = std::max(in, t);
      }
      miss = in > out;
    }
    if (!miss) {
      lo = std::min(lo, in);
      hi = std::max(hi, out);
    }
  }
  if (lo > hi) {
    return false;
  }
  entry = lo;
  exit = hi;
  return true;
}

bool Shadow::contains(const Eigen::Vector2d& point) const {
  for (int i = 0; i < discCount_; ++i) {
    if ((point - discs_[i].centre).squaredNorm() <= discs_[i].radius * discs_[i].radius) {
      return true;
    }
  }
  if (polygonSize_ < 3) {
    return false;
  }
  for (int i = 0; i < polygonSize_; ++i) {
    const Eigen::Vector2d& a = polygon_[i];
    const Eigen::Vector2d& b = polygon_[(i + 1) % polygonSize_];
    if (cross(b - a, point - a) < 0.0) {
      return false;
    }
  }
  return true;
}

}  // namespace world
