#include "team/bandwidth.hpp"

#include <algorithm>
#include <cmath>

#include "team/share_codec.hpp"

namespace team {
namespace {

// Weight of the newest share in the moving average of bytes per cell: a map that changes (the
// robot turns, obstacles appear) changes the estimate within a few shares.
constexpr double kAverageWeight = 0.3;

}  // namespace

BandwidthSettings BandwidthSettings::from(const TeamParameters& p) {
  BandwidthSettings s;
  s.budget = p.bandwidthBudget;
  s.maxRate = p.shareRate;
  s.minFactor = std::max(1, p.shareDownsamplingFactor);
  s.maxFactor = std::max(s.minFactor, p.shareMaxDownsamplingFactor);
  return s;
}

BandwidthController::BandwidthController(const BandwidthSettings& settings,
                                         const grid::GridMapBase& map)
    : settings_(settings), sizeX_(map.sizeX()), sizeY_(map.sizeY()) {
  settings_.minFactor = std::max(1, settings_.minFactor);
  settings_.maxFactor = std::max(settings_.minFactor, settings_.maxFactor);
}

std::size_t BandwidthController::cellsAt(int factor) const {
  const auto side = [factor](int n) { return static_cast<std::size_t>((n + factor - 1) / factor); };
  return side(sizeX_) * side(sizeY_);
}

double BandwidthController::expectedBytes(int factor) const {
  // Before any measurement: zstd's bound for incompressible data, one octet per cell and the
  // frame overhead, plus the sample's fixed fields.
  const double cells = static_cast<double>(cellsAt(factor));
  const double frame = measured_ ? 0.0 : 32.0;
  return static_cast<double>(TeamShare::kWireOverhead) + frame + bytesPerCell_ * cells;
}

SharePlan BandwidthController::plan() const {
  const double budget = settings_.budget * settings_.headroom;
  for (int f = settings_.minFactor; f <= settings_.maxFactor; ++f) {
    const double bytes = expectedBytes(f);
    if (settings_.maxRate * bytes <= budget) {
      return {f, settings_.maxRate, bytes};
    }
  }
  const double bytes = expectedBytes(settings_.maxFactor);
  return {settings_.maxFactor, std::min(settings_.maxRate, budget / bytes), bytes};
}

bool BandwidthController::due(double now) const {
  if (!sentAny_) {
    return true;
  }
  const double rate = plan().rate;
  return rate > 0.0 && now - lastSent_ >= 1.0 / rate - 1e-9;
}

void BandwidthController::recordSent(double now, int factor, std::size_t wireBytes) {
  const double cells = static_cast<double>(cellsAt(std::max(1, factor)));
  const double payload =
      std::max(0.0, static_cast<double>(wireBytes) - static_cast<double>(TeamShare::kWireOverhead));
  const double perCell = payload / cells;
  bytesPerCell_ =
      measured_ ? (1.0 - kAverageWeight) * bytesPerCell_ + kAverageWeight * perCell : perCell;
  measured_ = true;
  lastSent_ = now;
  sentAny_ = true;
  sent_.emplace_back(now, wireBytes);
  while (!sent_.empty() && sent_.front().first <= now - settings_.window) {
    sent_.pop_front();
  }
}

double BandwidthController::bytesPerSecond(double now) const {
  std::size_t bytes = 0;
  for (const auto& [time, size] : sent_) {
    if (time > now - settings_.window && time <= now) {
      bytes += size;
    }
  }
  return static_cast<double>(bytes) / settings_.window;
}

}  // namespace team
