// The obstacle perceptor of thesis 5.2 (after [24]) on the simulated world: vertical scanlines
// across the image, each searched from the bottom for its first obstacle pixel. Obstacle
// percept at the base point it projects to, partial percept when the image's lower edge already
// shows an object (figure 5.1b), free percept at the upper image end; outliers as in figure 5.1a.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "grid/percepts.hpp"
#include "world/camera_rig.hpp"
#include "world/detection_errors.hpp"
#include "world/occlusion.hpp"
#include "world/random.hpp"

namespace world {

// How a percept comes about, from the ground truth.
// - The true geometry decides which pixel of the scanline is the first obstacle pixel: the
//   first point of the scanline's ground line inside a Shadow (nearer objects hide farther
//   ones, figure 6.7). On the footprint it is a true base point; behind it, the object's side
//   seen over the ground (columns near the image edge, where objects appear tilted, 5.1a).
// - That pixel, moved by the base-point detection noise, is projected with the perception's
//   nominal chain (measured joints, no sway, no mounting error): the error of a percept is that
//   of the perceptor on a robot. With the idealised camera it grows with distance as
//   CameraRig::groundStdDev predicts from the reported σ; the realistic one adds sway, mounting
//   error, motion blur and the detection errors of CameraParameters (issue 15).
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
  // Issue 15 (realistic camera). `missed`: an obstacle was there (`object`, `groundPoint`) but
  // the scanline reports free. `falsePositive`: an obstacle percept where the carpet is free
  // (a line, a shadow; `groundPoint` is where; `object` −1). `phantom`: that false point is a
  // persistent spot. `ball`: the ball taken for an obstacle (`groundPoint` its near side).
  // `goalPost`: the scanline ended free at a recognised goal post's base (`object` the post).
  // `blurred`: motion blur (switched on, pan speed above its threshold) acted on this scanline.
  bool missed = false;
  bool falsePositive = false;
  bool phantom = false;
  bool ball = false;
  bool goalPost = false;
  bool blurred = false;
};

// One image as the world takes it: the true camera pose at the exposure, the perception's
// nominal pose from the joints as read, and what the extra error sources need.
struct CameraView {
  Eigen::Isometry3d trueCamera = Eigen::Isometry3d::Identity();     // robot frame
  Eigen::Isometry3d nominalCamera = Eigen::Isometry3d::Identity();  // robot frame
  double panSpeed = 0.0;                                            // rad/s, true (blur)
  double time = 0.0;                                                // s
  // The scene's shadows are cast from the true optical centre: `scene` is in the frame of the
  // ground point below it, `sceneOrigin` (robot frame).
  Eigen::Vector2d sceneOrigin = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> ball;  // robot frame, ground contact point
  double ballRadius = 0.0;
  Eigen::Isometry2d robotTworld = Eigen::Isometry2d::Identity();
};

class ObstaclePerceptor {
 public:
  ObstaclePerceptor(const CameraRig& camera, const ObstaclePerceptorParameters& parameters);

  // Horizontal image coordinate of scanline i: the centres of scanlineCount equal columns.
  double scanlineU(int index) const;

  // One image: scanlines of the true camera over `scene`, projected with the nominal one
  // (robot frame), ordered from the image's left edge to its right (neighbours in the vector are
  // neighbours in the image, as the outlier filter of 6.1.6 needs). `rng` draws the errors of
  // the idealised camera (as before issue 15), `errorRng` those of the realistic one; `state`
  // keeps the persistent false spots (may be null: none). `truth` may be null.
  void perceive(const CameraView& view, const OcclusionScene& scene, Random& rng, Random& errorRng,
                CameraState* state, std::vector<grid::ScanlinePercept>& percepts,
                std::vector<ScanlineTruth>* truth) const;
  // The idealised camera's call: the point camera at the true angles, read with the measured.
  void perceive(const PanTilt& trueHead, const PanTilt& measuredHead, const OcclusionScene& scene,
                Random& rng, std::vector<grid::ScanlinePercept>& percepts,
                std::vector<ScanlineTruth>* truth) const;

  const ObstaclePerceptorParameters& parameters() const { return params_; }

 private:
  CameraRig camera_;
  ObstaclePerceptorParameters params_;
};

}  // namespace world
