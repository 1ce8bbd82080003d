// Hands the view's newest Snapshot from its DDS loop to the HTTP connections that stream it as
// server-sent events (issue 18 item 1): one writer, any number of waiting readers, each woken
// once per new snapshot, all released by close().
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "view/view_model.hpp"

namespace gridgaze::view {

class EventHub {
 public:
  void publish(std::shared_ptr<const Snapshot> snapshot) {
    {
      const std::lock_guard lock(mutex_);
      snapshot_ = std::move(snapshot);
    }
    changed_.notify_all();
  }
  void close() {
    {
      const std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }
  bool closed() const {
    const std::lock_guard lock(mutex_);
    return closed_;
  }
  std::shared_ptr<const Snapshot> latest() const {
    const std::lock_guard lock(mutex_);
    return snapshot_;
  }
  // The first snapshot newer than `sequence`, or null after `timeout` or close().
  std::shared_ptr<const Snapshot> waitNewer(std::uint64_t sequence,
                                            std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout,
                      [&] { return closed_ || (snapshot_ && snapshot_->sequence > sequence); });
    if (closed_ || !snapshot_ || snapshot_->sequence <= sequence) {
      return nullptr;
    }
    return snapshot_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::shared_ptr<const Snapshot> snapshot_;
  bool closed_ = false;
};

}  // namespace gridgaze::view
