// TimeBase: which frames of a robot's own clock a stage believes (issue 17, "time you can trust";
// DESIGN.md: every sample carries its source time). A single sample far ahead of or behind the
// robot's history is refused and counted; a new time base (the robot's perception restarted,
// its time service stepped) is taken only when frames agree on it for a while.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "pipeline/pipeline_parameters.hpp"

namespace pipeline {

// The rule, with t the frame's source time, `last` the newest frame believed, r its arrival:
// - last − restartThreshold ≤ t ≤ last + maxStep + (r − r_last): the same time base (a late
//   frame within the threshold is the stage's to refuse as old, as before; a source that was
//   silent resumes with its clock advanced by the silence); a pending candidate is dropped, since
//   the old base is still alive;
// - otherwise t is a candidate of a new base, and it is refused unless it continues the pending
//   candidate (later than the candidate's newest by at most maxStep). The candidate becomes the
//   time base once it holds `confirmFrames` frames and lasted `confirmTime` of arrival time
//   without one frame of the old base in between: a restarted world is followed after
//   confirmTime (0.3 s, some ten frames at 30 Hz), while one hostile or glitched sample, or a
//   burst of them between two genuine frames, never restarts the maps.
// Arrival times are the receiver's steady clock in services; in one process, where nothing is
// hostile, the frame's own time stands in (a restarted world is then followed once its new
// frames span confirmTime).
class TimeBase {
 public:
  enum class Verdict {
    Believe,  // same time base
    Restart,  // a new time base, confirmed: start afresh with this frame
    Refuse,   // far from the time base and not (yet) a confirmed new one
  };
  struct Judgement {
    Verdict verdict = Verdict::Believe;
    std::string_view
        reason;  // of a refusal: "time_far_ahead", "time_far_behind", "time_not_finite"
  };

  explicit TimeBase(const ClockParameters& parameters = {}) : params_(parameters) {}

  // Judges a frame of time `t` that arrived at `arrival` (NaN: use t). A believed frame
  // becomes the newest when the caller accepts it (accepted()).
  Judgement judge(double t, double arrival);
  // The stage accepted this frame, which arrived at `arrival` (NaN: t); it may still refuse a
  // frame judge() believed, e.g. as older than its map.
  void accepted(double t, double arrival);
  void setParameters(const ClockParameters& parameters) { params_ = parameters; }

  std::optional<double> last() const { return last_; }
  bool candidatePending() const { return candidate_.has_value(); }

 private:
  struct Candidate {
    double newest;
    double firstArrival;
    int frames;
  };
  ClockParameters params_;
  std::optional<double> last_;
  double lastArrival_ = 0.0;
  std::optional<Candidate> candidate_;
};

}  // namespace pipeline
