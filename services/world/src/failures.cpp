#include "world/failures.hpp"

#include <algorithm>

namespace world {

FailureSchedule::FailureSchedule(const FailureParameters& parameters) : params_(parameters) {}

bool FailureSchedule::due(const std::vector<double>& times, double before, double after) {
  return std::any_of(times.begin(), times.end(),
                     [&](double t) { return t > before && t <= after; });
}

void FailureSchedule::advanceEpisode(double& endsAt, bool triggered, double after, double duration,
                                     bool& starts, bool& ends) {
  const bool lasting = endsAt >= 0.0;
  if (lasting && after >= endsAt) {
    ends = true;
    endsAt = -1.0;
  } else if (!lasting && triggered) {
    starts = true;
    endsAt = after + duration;
  }
}

FailureEvents FailureSchedule::step(double before, double after, Random& rng) {
  FailureEvents e;
  const double dt = after - before;
  // Both random draws happen every step, so one failure's rate does not shift the other's.
  const bool randomJump =
      params_.jumpMeanInterval > 0.0 && rng.uniform() < dt / params_.jumpMeanInterval;
  const bool randomFall =
      params_.fallMeanInterval > 0.0 && rng.uniform() < dt / params_.fallMeanInterval;

  advanceEpisode(jumpEndsAt_, randomJump || due(params_.jumpTimes, before, after), after,
                 params_.jumpDuration, e.jumpStarts, e.jumpEnds);
  advanceEpisode(standsUpAt_, randomFall || due(params_.fallTimes, before, after), after,
                 params_.fallDuration, e.fallStarts, e.standsUp);
  e.fallen = standsUpAt_ >= 0.0;
  e.jumpActive = jumpEndsAt_ >= 0.0;
  return e;
}

}  // namespace world
