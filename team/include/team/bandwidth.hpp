// The traffic side of the thesis' trade-off between "the map's accuracy and total traffic"
// (8.1): a per-robot budget in bytes per second from which the share rate and down-sampling
// factor follow, and the bytes actually sent per second for the status.
#pragma once

#include <cstddef>
#include <deque>
#include <utility>

#include "grid/grid_map.hpp"
#include "team/team_parameters.hpp"

namespace team {

struct BandwidthSettings {
  // From team.yaml's keys (TeamParameters states the defaults).
  double budget = TeamParameters{}.bandwidthBudget;          // B/s
  double maxRate = TeamParameters{}.shareRate;               // Hz, the rate when the budget allows
  int minFactor = TeamParameters{}.shareDownsamplingFactor;  // finest down-sampling factor
  int maxFactor = TeamParameters{}.shareMaxDownsamplingFactor;  // coarsest
  // Plans use this fraction of the budget, so that a share somewhat larger than the estimate
  // does not push the traffic over it.
  double headroom = 0.9;
  double window = 5.0;  // s over which bytesPerSecond averages

  static BandwidthSettings from(const TeamParameters& parameters);
};

struct SharePlan {
  int factor = 4;
  double rate = 2.0;           // Hz
  double expectedBytes = 0.0;  // per share (whole sample)
  double bytesPerSecond() const { return rate * expectedBytes; }
};

// Plans the next shares from an estimate of their size and keeps the bytes sent.
// Policy, in this order of preference (fresh data beats fine data for moving obstacles):
//  1. the finest factor from minFactor up to maxFactor whose shares fit the budget at maxRate;
//  2. otherwise maxFactor at the rate the budget allows (below maxRate).
// The size of a share at factor f is estimated as overhead + bytesPerCell · cells(f), where
// bytesPerCell is a moving average of what zstd actually produced (compressed size scales with
// the number of cells for a given map). Before the first share it assumes one octet per cell,
// zstd's worst case, so the first plan is within budget whatever the map.
class BandwidthController {
 public:
  BandwidthController(const BandwidthSettings& settings, const grid::GridMapBase& map);

  SharePlan plan() const;
  // Whether a share is due at `now` under the current plan (the first one always is).
  bool due(double now) const;
  // Records a share sent at `now` with `factor`, of `wireBytes` on the wire.
  void recordSent(double now, int factor, std::size_t wireBytes);
  // Bytes sent over the last `window` seconds, per second (the status' bytes_sent_per_second).
  double bytesPerSecond(double now) const;

  double bytesPerCell() const { return bytesPerCell_; }
  std::size_t cellsAt(int factor) const;
  double expectedBytes(int factor) const;
  const BandwidthSettings& settings() const { return settings_; }

 private:
  BandwidthSettings settings_;
  int sizeX_;
  int sizeY_;
  double bytesPerCell_ = 1.0;
  bool measured_ = false;
  double lastSent_ = 0.0;
  bool sentAny_ = false;
  std::deque<std::pair<double, std::size_t>> sent_;
};

}  // namespace team
