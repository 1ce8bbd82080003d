// What one camera frame can see (5.2, 6.1.6, figure 6.7): the shadows of all obstacles around a
// robot in its frame, the first shadow a scanline's ground line enters (nearer objects occlude
// farther ones), and whether a ground point is hidden.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "world/objects.hpp"
#include "world/shadow.hpp"

namespace world {

struct Occluder {
  int object = -1;  // WorldObject::id
  ObjectKind kind = ObjectKind::Pole;
  Footprint footprint;  // robot frame
  double height = 0.0;
  Shadow shadow;
};

struct ShadowHit {
  enum class Kind : std::uint8_t {
    None,    // the line stays clear up to its end
    Inside,  // the line starts in a shadow: the image's lower edge already shows the object
    Entry,   // the line enters a shadow at `s`
  };
  Kind kind = Kind::None;
  double s = 0.0;
  int occluder = -1;  // index into occluders()
};

class OcclusionScene {
 public:
  // The shadows of every obstacle within `reach` of the robot except the robot itself (`self`,
  // a WorldObject id or −1); `robotTworld` maps world into robot coordinates.
  void build(std::span<const WorldObject> objects, const Eigen::Isometry2d& robotTworld, int self,
             double cameraHeight, double reach);

  // Where the ground line start + s·direction, s ∈ [0, length], first meets a shadow.
  ShadowHit firstHit(const Eigen::Vector2d& start, const Eigen::Vector2d& direction,
                     double length) const;
  // A ground point (robot frame) hidden by an obstacle other than object `ignore`.
  bool hidden(const Eigen::Vector2d& point, int ignore = -1) const;

  std::span<const Occluder> occluders() const { return occluders_; }

 private:
  std::vector<Occluder> occluders_;
};

}  // namespace world
