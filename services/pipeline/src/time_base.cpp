#include "pipeline/time_base.hpp"

#include <algorithm>
#include <cmath>

namespace pipeline {

TimeBase::Judgement TimeBase::judge(double t, double arrival) {
  if (!std::isfinite(t)) {
    return {Verdict::Refuse, "time_not_finite"};
  }
  const double at = std::isfinite(arrival) ? arrival : t;
  if (!last_) {
    return {Verdict::Believe, {}};
  }
  // A source that was silent (its mapper restarted, a link was down) resumes with its clock
  // advanced by the silence: ahead means ahead of the receiver's clock too.
  const bool ahead = t > *last_ + params_.maxStep + std::max(0.0, at - lastArrival_);
  const bool behind = t < *last_ - params_.restartThreshold;
  if (!ahead && !behind) {
    candidate_.reset();
    return {Verdict::Believe, {}};
  }
  if (candidate_ && t > candidate_->newest && t <= candidate_->newest + params_.maxStep) {
    candidate_->newest = t;
    ++candidate_->frames;
  } else {
    candidate_ = Candidate{t, at, 1};
  }
  // The tolerance lets frames stamped on a period grid meet confirmTime exactly (9 × 1/30 s).
  if (candidate_->frames >= params_.confirmFrames &&
      at - candidate_->firstArrival >= params_.confirmTime - 1e-6) {
    candidate_.reset();
    return {Verdict::Restart, {}};
  }
  return {Verdict::Refuse, ahead ? "time_far_ahead" : "time_far_behind"};
}

void TimeBase::accepted(double t, double arrival) {
  last_ = t;
  lastArrival_ = std::isfinite(arrival) ? arrival : t;
}

}  // namespace pipeline
