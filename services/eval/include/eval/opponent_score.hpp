// How well a robot's opponent tracks (team::OpponentTracker, thesis 8.1 "opponent modeling")
// match the world's opponents: precision, recall and mean position error of one-to-one matches
// within a radius (issue 16: an opponent within 0.3 m counts), summed over samples.
#pragma once

#include <Eigen/Core>
#include <span>

namespace eval {

struct OpponentScore {
  int tracks = 0;     // confirmed tracks, summed over samples
  int opponents = 0;  // true opponents, summed over samples
  int matched = 0;    // one-to-one pairs within the radius
  double errorSum = 0.0;

  // Shares of tracks that are an opponent and of opponents that have a track; 1 and 0 when
  // there was none to count.
  double precision() const { return tracks > 0 ? static_cast<double>(matched) / tracks : 1.0; }
  double recall() const { return opponents > 0 ? static_cast<double>(matched) / opponents : 0.0; }
  // Mean distance of the matched pairs (m); 0 without any.
  double meanError() const { return matched > 0 ? errorSum / matched : 0.0; }
  OpponentScore& operator+=(const OpponentScore& other);
};

// One sample: tracks and true opponents paired one to one, nearest pairs first, as long as they
// are within `radius`.
OpponentScore scoreOpponents(std::span<const Eigen::Vector2d> tracks,
                             std::span<const Eigen::Vector2d> opponents, double radius = 0.3);

}  // namespace eval
