// Pairs a frame's percepts with its pose estimate at the mapper's DDS edge. A robot's perception
// (here gridgaze-world) sends the percepts of an image first, then the ball, then the pose
// estimate of the same time; the state starts the frame. On a best-effort link any of them may
// be lost: a state without its percepts is a frame without an image (6.2.1), percepts without
// their state are dropped.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "grid/percepts.hpp"

namespace gridgaze::service {

class FrameAssembly {
 public:
  // Keeps a frame's percepts until its state arrives. Returns false when the oldest waiting
  // percepts had to be dropped (no state of their time came).
  bool addPercepts(grid::CameraFrame frame);
  // The percepts of the frame at `time`, if they came; percepts of earlier frames are dropped.
  std::optional<grid::CameraFrame> takeFor(double time);
  void clear() { pending_.clear(); }

 private:
  // A few frames: a state is never more than a frame behind its percepts.
  static constexpr std::size_t kMaxPending = 4;
  std::deque<grid::CameraFrame> pending_;
};

}  // namespace gridgaze::service
