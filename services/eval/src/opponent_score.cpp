#include "eval/opponent_score.hpp"

#include <algorithm>
#include <vector>

namespace eval {

OpponentScore& OpponentScore::operator+=(const OpponentScore& other) {
  tracks += other.tracks;
  opponents += other.opponents;
  matched += other.matched;
  errorSum += other.errorSum;
  return *this;
}

OpponentScore scoreOpponents(std::span<const Eigen::Vector2d> tracks,
                             std::span<const Eigen::Vector2d> opponents, double radius) {
  OpponentScore score;
  score.tracks = static_cast<int>(tracks.size());
  score.opponents = static_cast<int>(opponents.size());
  struct Pair {
    double distance;
    std::size_t track;
    std::size_t opponent;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    for (std::size_t o = 0; o < opponents.size(); ++o) {
      const double d = (tracks[t] - opponents[o]).norm();
      if (d <= radius) {
        pairs.push_back({d, t, o});
      }
    }
  }
  // Nearest first: with robots at least 0.4 m apart and a 0.3 m radius, a track lies within
  // the radius of at most one opponent, so this is the optimal pairing in practice.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance != b.distance
               ? a.distance < b.distance
               : (a.track != b.track ? a.track < b.track : a.opponent < b.opponent);
  });
  std::vector<bool> trackUsed(tracks.size(), false);
  std::vector<bool> opponentUsed(opponents.size(), false);
  for (const Pair& p : pairs) {
    if (trackUsed[p.track] || opponentUsed[p.opponent]) {
      continue;
    }
    trackUsed[p.track] = true;
    opponentUsed[p.opponent] = true;
    ++score.matched;
    score.errorSum += p.distance;
  }
  return score;
}

}  // namespace eval
