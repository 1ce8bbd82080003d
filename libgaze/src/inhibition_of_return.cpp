#include "gaze/inhibition_of_return.hpp"

#include <algorithm>

namespace gaze {

void InhibitionOfReturn::add(const Eigen::Vector2d& position, double time) {
  if (!position.allFinite()) {
    return;
  }
  if (marks_.capacity() == 0) {
    return;
  }
  // A target within one σ of a live mark renews that mark instead of stacking a second one on
  // it: the inhibition of a place does not grow without bound when the gaze returns to it, and
  // fewer marks are drawn.
  for (auto it = marks_.begin(); it != marks_.end(); ++it) {
    if ((it->position - position).norm() < params_.radius && strength(*it, time) > 0.0) {
      marks_.erase(it);
      break;
    }
  }
  if (marks_.size() == marks_.capacity()) {
    marks_.erase(marks_.begin());
  }
  marks_.push_back({position, time});
}

void InhibitionOfReturn::prune(double time) {
  std::erase_if(marks_, [&](const Mark& m) { return time - m.time >= params_.maxAge; });
}

double InhibitionOfReturn::strength(const Mark& mark, double time) const {
  const double age = time - mark.time;
  if (age < 0.0 || !(params_.maxAge > 0.0)) {
    return 0.0;
  }
  return params_.entropy * std::max(0.0, 1.0 - age / params_.maxAge);
}

}  // namespace gaze
