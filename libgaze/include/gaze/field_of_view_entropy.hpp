// FieldOfViewEntropy (FOVE): the weighted mean entropy of the view a candidate gaze would give,
// approximated by an ellipse from the camera's opening angles (thesis 6.3.4, equation 6.36).
#pragma once

#include <Eigen/Core>

#include "grid/camera_model.hpp"
#include "grid/drawing_ellipse.hpp"
#include "grid/frames.hpp"
#include "grid/maps.hpp"

namespace gaze {

// The weight of a cell at Mahalanobis distance Δ (Δ = 1 on the ellipse, σ = 1 fitted to it):
// - Clamped: 6.36 as printed, 1 − Δ, clamped at 0 (DESIGN.md errata); a cone that falls to 0 at
//   the edge, so partially seen objects at the border count little (5.3).
// - Gaussian: exp(−Δ²/2), the weighting the text names; 0.61 at the edge.
// Clamped is what fove-gaussian-weight's default (off, GazeParameters) selects: it is the
// equation, it needs no exp per cell, and it ranks a candidate by what will be near the image
// centre.
enum class FoveWeight { Clamped, Gaussian };

inline double foveWeight(FoveWeight kind, double delta) {
  if (kind == FoveWeight::Gaussian) {
    return delta <= 1.0 ? std::exp(-0.5 * delta * delta) : 0.0;
  }
  return std::max(0.0, 1.0 - delta);
}

// The simulated camera for one candidate.
struct FoveView {
  grid::PanTilt head;                                    // lookAt, within the neck limits
  Eigen::Vector2d focusRobot = Eigen::Vector2d::Zero();  // image centre on the ground
  grid::Ellipse ellipse;                                 // world frame
};

struct FoveResult {
  double mean = 0.0;       // 6.36: Σ w(Δ)·H / n
  int cells = 0;           // n: lattice points inside the ellipse (off-map ones included)
  int samples = 0;         // cells actually read (a sub-lattice for large ellipses)
  double weightSum = 0.0;  // Σ w(Δ) over the samples
};

// The camera is simulated pointing at a candidate (CameraModel::lookAt), its new field of view on
// the ground approximated by an ellipse whose radial semi-axis reaches the lower image edge, and
// the entropy inside weighted by the Mahalanobis distance from the centre and averaged (6.36).
class FieldOfViewEntropy {
 public:
  // Ellipses with more cells than `maxSamples` are sampled on a regular sub-lattice (every k-th
  // cell in x and y, k the smallest that fits): the mean of 6.36 is then estimated from about
  // maxSamples cells. A far candidate's field of view covers 20 m² (8000 cells at 5 cm); 512
  // samples estimate its mean to a few hundredths of a bit and keep FOVE linear in the number
  // of particles (6.3.4) with a small constant.
  explicit FieldOfViewEntropy(const grid::CameraModel& camera, int maxSamples = 512)
      : camera_(camera), maxSamples_(maxSamples) {}

  const grid::CameraModel& camera() const { return camera_; }

  // Simulates the camera pointing at `targetRobot` (robot frame): the head angles lookAt gives,
  // the image centre's ground point, and the ellipse whose radial semi-axis reaches the lower
  // image edge and whose lateral semi-axis reaches the image side at the centre row (the
  // projection of the upper edge would make it far larger than the real view, 6.3.4).
  FoveView view(const Eigen::Vector2d& targetRobot, const grid::Pose2& worldTrobot) const;

  // 6.36 over `ellipse` (world frame). Cells off the map count in n with zero entropy: there is
  // nothing to learn off the carpet, and a view half off the map should rank lower.
  FoveResult evaluate(const grid::EntropyCellMap& map, const grid::Ellipse& ellipse,
                      FoveWeight weight) const;

 private:
  grid::CameraModel camera_;
  int maxSamples_;
};

}  // namespace gaze
