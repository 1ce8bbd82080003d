#include "world/failures.hpp"

#include <algorithm>

namespace world {

FailureSchedule::FailureSchedule(const FailureParameters& parameters) : params_(parameters) {}

bool FailureSchedule::due(const std::vector<double>& times, double before, double after) {
  return std::any_of(times.begin(), times.end(),
                     [&](double t) { return t > before && t <= after; });
}

FailureEvents FailureSchedule::step(double before, double after, Random& rng) {
  FailureEvents e;
  const double dt = after - before;
  // Both random draws happen every step, so one failure's rate does not shift the other's.
  const bool randomJump =
      params_.jumpMeanInterval > 0.0 && rng.uniform() < dt / params_.jumpMeanInterval;
  const bool randomFall =
      params_.fallMeanInterval > 0.0 && rng.uniform() < dt / params_.fallMeanInterval;

  const bool jumping = jumpEndsAt_ >= 0.0;
  if (jumping && after >= jumpEndsAt_) {
    e.jumpEnds = true;
    jumpEndsAt_ = -1.0;
  } else if (!jumping && (randomJump || due(params_.jumpTimes, before, after))) {
    e.jumpStarts = true;
    jumpEndsAt_ = after + params_.jumpDuration;
  }
  const bool lying = standsUpAt_ >= 0.0;
  if (lying && after >= standsUpAt_) {
    e.standsUp = true;
    standsUpAt_ = -1.0;
  } else if (!lying && (randomFall || due(params_.fallTimes, before, after))) {
    e.fallStarts = true;
    standsUpAt_ = after + params_.fallDuration;
  }
  e.fallen = standsUpAt_ >= 0.0;
  e.jumpActive = jumpEndsAt_ >= 0.0;
  return e;
}

}  // namespace world
