// The obstacle perceptor of thesis 5.2 (after [24]) on the simulated world: vertical scanlines
// across the image, each searched from the bottom for its first obstacle pixel. Obstacle
// percept at the base point it projects to, partial percept when the image's lower edge already
// shows an object (figure 5.1b), free percept at the upper image end; outliers as in figure 5.1a.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "grid/camera_model.hpp"
#include "grid/percepts.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"

namespace world {

// How a percept comes about, from the ground truth.
// - The true geometry decides which pixel of the scanline is the first obstacle pixel: the
//   first point of the scanline's ground line inside a Shadow (nearer objects hide farther
//   ones, figure 6.7). On the footprint it is a true base point; behind it, the object's side
//   seen over the ground (columns near the image edge, where objects appear tilted, 5.1a).
// - That pixel, moved by the base-point detection noise, is projected with the head angles
//   as read (HeadMeasurement): the error of a percept is that of the perceptor on a robot,
//   growing with distance as CameraModel::groundStdDev predicts from the reported σ.
// - With probability outlierRate an obstacle percept takes a pixel on the object's side
//   above the base instead (height a uniform fraction of the object's height, below the
//   camera), which projects far behind the object (5.1a).
struct ObstaclePerceptorParameters {
  int scanlineCount = 60;
  // Vertical jitter of a detected base point as an angle: a scanline sampled every few pixels
  // of a 240-row image at 46° finds the edge to about 0.1°.
  double basePointStdDev = 0.002;  // rad
  double outlierRate = 0.02;       // per obstacle percept
  double outlierMinHeight = 0.3;   // fraction of the object's height
  double outlierMaxHeight = 0.9;   // fraction of the object's height
};

// What the world knows about one scanline's percept.
struct ScanlineTruth {
  int object = -1;                                        // WorldObject id seen, −1: free
  bool onBase = false;                                    // a true base point (Obstacle)
  bool outlier = false;                                   // an injected 5.1a outlier
  Eigen::Vector2d groundPoint = Eigen::Vector2d::Zero();  // true ground point, robot frame
};

class ObstaclePerceptor {
 public:
  ObstaclePerceptor(const grid::CameraModel& camera, const ObstaclePerceptorParameters& parameters);

  // Horizontal image coordinate of scanline i: the centres of scanlineCount equal columns.
  double scanlineU(int index) const;

  // One image: scanlines at the true head angles over `scene`, projected with the measured
  // angles (robot frame), ordered from the image's left edge to its right (neighbours in the
  // vector are neighbours in the image, as the outlier filter of 6.1.6 needs). `truth` may be
  // null.
  void perceive(const grid::PanTilt& trueHead, const grid::PanTilt& measuredHead,
                const OcclusionScene& scene, Random& rng,
                std::vector<grid::ScanlinePercept>& percepts,
                std::vector<ScanlineTruth>* truth) const;

  const ObstaclePerceptorParameters& parameters() const { return params_; }

 private:
  grid::CameraModel camera_;
  ObstaclePerceptorParameters params_;
  double tanHalfVertical_;
};

}  // namespace world
