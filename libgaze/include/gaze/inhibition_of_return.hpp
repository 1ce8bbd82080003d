// InhibitionOfReturn: negative-entropy marks at used gaze targets that age out, as the end of
// thesis 6.3.4 proposes after the "activation dynamics" of [38] (4.3).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "gaze/gaze_parameters.hpp"

namespace gaze {

// ior-entropy, ior-max-age, ior-radius; a default-constructed one is from(GazeParameters{}).
struct InhibitionParameters {
  double entropy = GazeParameters{}.iorEntropy;  // bits removed at a fresh mark's centre
  double maxAge = GazeParameters{}.iorMaxAge;    // s until a mark has decayed to nothing
  double radius = GazeParameters{}.iorRadius;    // m, one σ of the mark's Gaussian

  static InhibitionParameters from(const GazeParameters& p) {
    return {.entropy = p.iorEntropy, .maxAge = p.iorMaxAge, .radius = p.iorRadius};
  }
};

// The marks, oldest first, in a fixed-capacity buffer (no allocation once constructed); when it
// is full the oldest mark goes. A mark's strength decays linearly with its age, as the cells of
// the ObstacleGridMap age (6.2): strength(t) = entropy · max(0, 1 − (t − t_mark) / maxAge).
class InhibitionOfReturn {
 public:
  struct Mark {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world frame
    double time = 0.0;                                   // s
  };

  explicit InhibitionOfReturn(std::size_t capacity = 32) { marks_.reserve(capacity); }

  void setParameters(const InhibitionParameters& parameters) { params_ = parameters; }
  const InhibitionParameters& parameters() const { return params_; }

  // A target was used at `time`. A live mark within one σ (radius) of it is renewed (moved here,
  // aged 0) rather than a second one added.
  void add(const Eigen::Vector2d& position, double time);
  // Drops marks that have decayed at `time`.
  void prune(double time);
  void clear() { marks_.clear(); }

  // Bits a mark removes at its centre at `time` (0 once decayed or before it was set).
  double strength(const Mark& mark, double time) const;
  const std::vector<Mark>& marks() const { return marks_; }

 private:
  InhibitionParameters params_;
  std::vector<Mark> marks_;
};

}  // namespace gaze
