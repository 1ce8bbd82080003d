// The failures of thesis 6.2.1 that a scenario can switch on: falls (no camera matrix, so no
// percepts, until the robot stands up) and jumps of the self-localization (the estimate moves
// to a wrong pose and later back). Events come at given times or at random with a mean interval.
#pragma once

#include <vector>

#include "world/random.hpp"

namespace world {

struct FailureParameters {
  std::vector<double> jumpTimes;  // s
  double jumpMeanInterval = 0.0;  // s between random jumps; 0: none
  double jumpDistance = 1.0;      // m, size of the wrong offset
  double jumpAngle = 0.5;         // rad, largest heading error of the wrong pose
  double jumpDuration = 3.0;      // s until the estimate jumps back
  std::vector<double> fallTimes;  // s
  double fallMeanInterval = 0.0;  // s between random falls; 0: none
  double fallDuration = 5.0;      // s lying and standing up
};

struct FailureEvents {
  bool jumpStarts = false;
  bool jumpEnds = false;
  bool fallStarts = false;
  bool standsUp = false;
  bool fallen = false;      // lying during this step
  bool jumpActive = false;  // the estimate is off by a jump during this step
};

class FailureSchedule {
 public:
  explicit FailureSchedule(const FailureParameters& parameters = {});

  // Events of the step (before, after]; random events draw from `rng` every step.
  FailureEvents step(double before, double after, Random& rng);
  const FailureParameters& parameters() const { return params_; }

 private:
  static bool due(const std::vector<double>& times, double before, double after);
  // One episode (a jump, a fall) at the end `after` of a step: one that lasts ends when its time
  // is up (`endsAt`, -1 while none lasts); otherwise `triggered` starts one for `duration`. A
  // trigger during an episode is dropped, and an episode that ends does not restart in the
  // same step.
  static void advanceEpisode(double& endsAt, bool triggered, double after, double duration,
                             bool& starts, bool& ends);

  FailureParameters params_;
  double jumpEndsAt_ = -1.0;
  double standsUpAt_ = -1.0;
};

}  // namespace world
