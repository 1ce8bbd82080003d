#include "service/frame_assembly.hpp"

#include <cmath>

namespace gridgaze::service {

namespace {
// Times are the source's own doubles, copied through DDS unchanged: equal means equal.
constexpr double kSameTime = 1e-9;
}  // namespace

bool FrameAssembly::addPercepts(grid::CameraFrame frame) {
  pending_.push_back(std::move(frame));
  if (pending_.size() <= kMaxPending) {
    return true;
  }
  pending_.pop_front();
  return false;
}

std::optional<grid::CameraFrame> FrameAssembly::takeFor(double time) {
  std::optional<grid::CameraFrame> frame;
  while (!pending_.empty() && pending_.front().time <= time + kSameTime) {
    if (std::abs(pending_.front().time - time) < kSameTime) {
      frame = std::move(pending_.front());
    }
    pending_.pop_front();
  }
  return frame;
}

}  // namespace gridgaze::service
