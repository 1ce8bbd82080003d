#include "world/head_measurement.hpp"

#include <cmath>

namespace world {

HeadMeasurement::HeadMeasurement(const HeadNoiseParameters& parameters,
                                 const CameraParameters& camera)
    : params_(parameters),
      idealised_(camera.model == CameraModelKind::Idealised),
      nominalOffset_(camera.nominalImageJointOffset) {}

PanTilt HeadMeasurement::nominalStdDev(const PanTilt& velocity, bool walking) const {
  const double walkPan = walking ? params_.walkingPanStdDev : 0.0;
  const double walkTilt = walking ? params_.walkingTiltStdDev : 0.0;
  return {std::hypot(params_.panStdDev, nominalOffset_ * velocity.pan, walkPan),
          std::hypot(params_.tiltStdDev, nominalOffset_ * velocity.tilt, walkTilt)};
}

double HeadMeasurement::meanSquareOffset() const {
  // E[Δ²] for Δ ~ U[a, b] is (a² + ab + b²) / 3.
  const double a = params_.imageJointOffsetMin;
  const double b = params_.imageJointOffsetMax;
  return (a * a + a * b + b * b) / 3.0;
}

PanTilt HeadMeasurement::stdDev(const PanTilt& velocity, bool walking) const {
  const double offset2 = meanSquareOffset();
  const double walkPan = walking ? params_.walkingPanStdDev : 0.0;
  const double walkTilt = walking ? params_.walkingTiltStdDev : 0.0;
  return {std::sqrt(params_.panStdDev * params_.panStdDev + offset2 * velocity.pan * velocity.pan +
                    walkPan * walkPan),
          std::sqrt(params_.tiltStdDev * params_.tiltStdDev +
                    offset2 * velocity.tilt * velocity.tilt + walkTilt * walkTilt)};
}

HeadReading HeadMeasurement::read(const PanTilt& trueAngles, const PanTilt& velocity, bool walking,
                                  double extraTiltStdDev, Random& rng) const {
  HeadReading r;
  r.imageJointOffset = rng.uniform(params_.imageJointOffsetMin, params_.imageJointOffsetMax);
  // Joints read Δ after the exposure: they have turned on by ω·Δ (the speed is constant within
  // a 30 Hz step of the simulated neck).
  r.error.pan = velocity.pan * r.imageJointOffset + rng.normal(params_.panStdDev);
  r.error.tilt = velocity.tilt * r.imageJointOffset + rng.normal(params_.tiltStdDev);
  if (walking && idealised_) {
    r.error.pan += rng.normal(params_.walkingPanStdDev);
    r.error.tilt += rng.normal(params_.walkingTiltStdDev);
  }
  const PanTilt sigma = idealised_ ? stdDev(velocity, walking) : nominalStdDev(velocity, walking);
  r.state.pan = trueAngles.pan + r.error.pan;
  r.state.tilt = trueAngles.tilt + r.error.tilt;
  r.state.panStdDev = sigma.pan;
  r.state.tiltStdDev = std::sqrt(sigma.tilt * sigma.tilt + extraTiltStdDev * extraTiltStdDev);
  r.state.panVelocity = velocity.pan;
  r.state.tiltVelocity = velocity.tilt;
  return r;
}

}  // namespace world
