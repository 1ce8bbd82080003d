// Head joint readings as the perception gets them with an image (4.2, 6.1.6): the joints are read
// a little after the image was exposed, so pan and tilt speed become angle errors; servo noise
// and, while walking, gait sway add to them. The reported standard deviations are the RMS of
// exactly the errors injected, so the mapping pipeline can take them as σ_α, σ_β.
#pragma once

#include "grid/camera_model.hpp"
#include "grid/percepts.hpp"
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
  grid::PanTilt error;            // measured − true, the error injected this frame
  double imageJointOffset = 0.0;  // s, drawn for this frame
};

class HeadMeasurement {
 public:
  explicit HeadMeasurement(const HeadNoiseParameters& parameters = {});

  // The reading that goes with an image taken at the true angles while the joints turn at
  // `velocity`: measured = true + ω·Δ + servo noise (+ sway when walking), Δ the image/joint
  // offset. `extraTiltStdDev` is the vertical base-point detection noise of the perceptor
  // (applied per percept there); it is folded into the reported tilt σ because the mapping
  // pipeline only has the head deviations to derive a percept's σ from (6.1.6, figure 6.4).
  HeadReading read(const grid::PanTilt& trueAngles, const grid::PanTilt& velocity, bool walking,
                   double extraTiltStdDev, Random& rng) const;

  // RMS of the joint errors read() injects at this speed: sqrt(σ₀² + E[Δ²]·ω² + σ_walk²).
  grid::PanTilt stdDev(const grid::PanTilt& velocity, bool walking) const;
  // E[Δ²] of the uniform image/joint offset.
  double meanSquareOffset() const;

 private:
  HeadNoiseParameters params_;
};

}  // namespace world
