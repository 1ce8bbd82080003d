// BodyExclusion: head-angle regions where the image shows mostly the robot's own body (the
// shoulders), excluded as gaze targets (thesis 8.1).
#pragma once

#include <string>
#include <vector>

#include "grid/camera_model.hpp"

namespace gaze {

// A box in head-angle space (rad): the image is mostly body while pan and tilt lie in it.
struct BodyRegion {
  std::string name;
  double minPan = 0.0;
  double maxPan = 0.0;
  double minTilt = 0.0;
  double maxTilt = 0.0;
};

class BodyExclusion {
 public:
  // Nothing excluded.
  BodyExclusion() = default;
  BodyExclusion(std::vector<BodyRegion> regions, const grid::CameraParameters& camera);
  // The two shoulders of a KidSize humanoid: |pan| ≥ minPan with tilt ≥ minTilt (looking down
  // to the side); body-min-pan and body-min-tilt of GazeParameters.
  static BodyExclusion shoulders(double minPan, double minTilt,
                                 const grid::CameraParameters& camera);

  const std::vector<BodyRegion>& regions() const { return regions_; }
  bool empty() const { return regions_.empty(); }

  bool excludes(const grid::PanTilt& head) const;
  // Whether CameraModel::lookAt of the ground point at `distance` and `bearing` (robot frame)
  // is excluded — the same answer as excludes(lookAt(point)), without trigonometry per call:
  // the angle boxes are turned into bearing and distance intervals once (tilt = atan(h/d) is
  // monotone in d, pan = bearing clamped to the neck limits).
  bool excludesGround(float distance, float bearing) const {
    for (const GroundRegion& r : ground_) {
      if (bearing >= r.minBearing && bearing <= r.maxBearing && distance >= r.minDistance &&
          distance <= r.maxDistance) {
        return true;
      }
    }
    return false;
  }

 private:
  struct GroundRegion {
    float minBearing;
    float maxBearing;
    float minDistance;
    float maxDistance;
  };

  std::vector<BodyRegion> regions_;
  std::vector<GroundRegion> ground_;
  grid::CameraParameters camera_;
};

}  // namespace gaze
