// Head joint readings as the perception gets them with an image (4.2, 6.1.6): the joints are read
// a little after the image was exposed, so pan and tilt speed become angle errors; servo noise
// and, while walking, gait sway add to them. With the idealised camera the reported standard
// deviations are the RMS of exactly the errors injected, so the mapping pipeline can take them
// as σ_α, σ_β; with the realistic one (issue 15) the sway is in the kinematic chain instead of
// the angles, and the reported σ is the perception's nominal estimate (nominalStdDev).
#pragma once

#include "grid/percepts.hpp"
#include "world/camera_rig.hpp"
#include "world/random.hpp"

namespace world {

// Defaults: USB webcam latency against the servo read-out of 20-40 ms (drawn per frame, uniform);
// servo resolution of the RX-28 (0.29°) plus calibration gives ~0.3° in pan, 0.25° in tilt;
// the body of a walking KidSize robot sways by a degree or two.
struct HeadNoiseParameters {
  double imageJointOffsetMin = 0.020;  // s
  double imageJointOffsetMax = 0.040;  // s
  double panStdDev = 0.005;            // rad
  double tiltStdDev = 0.004;           // rad
  double walkingPanStdDev = 0.02;      // rad
  double walkingTiltStdDev = 0.03;     // rad
};

struct HeadReading {
  grid::HeadState state;          // what the perception reports: measured angles and their σ
  PanTilt error;                  // measured − true, the error injected this frame
  double imageJointOffset = 0.0;  // s, drawn for this frame
};

class HeadMeasurement {
 public:
  // `camera`: with the idealised camera walking adds Gaussian angle errors and the reported σ is
  // their RMS (stdDev); with the realistic camera walking errors come from the chain's sway and
  // the reported σ is nominalStdDev with its nominal image/joint offset.
  explicit HeadMeasurement(const HeadNoiseParameters& parameters = {},
                           const CameraParameters& camera = CameraParameters::idealised());

  // The reading that goes with an image taken at the true angles while the joints turn at
  // `velocity`: measured = true + ω·Δ + servo noise (+ sway when walking), Δ the image/joint
  // offset. `extraTiltStdDev` is the vertical base-point detection noise of the perceptor
  // (applied per percept there); it is folded into the reported tilt σ because the mapping
  // pipeline only has the head deviations to derive a percept's σ from (6.1.6, figure 6.4).
  HeadReading read(const PanTilt& trueAngles, const PanTilt& velocity, bool walking,
                   double extraTiltStdDev, Random& rng) const;

  // RMS of the joint errors read() injects at this speed: sqrt(σ₀² + E[Δ²]·ω² + σ_walk²).
  PanTilt stdDev(const PanTilt& velocity, bool walking) const;
  // The realistic camera's report: √(σ₀² + (ω·Δ_nominal)² + σ_walk²).
  PanTilt nominalStdDev(const PanTilt& velocity, bool walking) const;
  // E[Δ²] of the uniform image/joint offset.
  double meanSquareOffset() const;

 private:
  HeadNoiseParameters params_;
  bool idealised_;
  double nominalOffset_;
};

}  // namespace world
