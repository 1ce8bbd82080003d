#include "team/clock_offset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace team {
namespace {

std::string seconds(double s) {
  return std::to_string(s) + " s";
}

}  // namespace

ClockOffsetSettings ClockOffsetSettings::from(const TeamParameters& team,
                                              const grid::MappingParameters& mapping) {
  ClockOffsetSettings s;
  s.maxOffset = team.shareMaxClockOffset;
  s.maxSkew = team.shareMaxClockSkew;
  s.window = team.shareClockWindow;
  s.confirmShares = team.shareClockConfirmShares;
  s.minDelay = team.shareMinDelay;
  s.maxAge = mapping.maxTeammodelAge;
  return s;
}

ClockOffsets::ClockOffsets(const ClockOffsetSettings& settings) : settings_(settings) {}

std::optional<double> ClockOffsets::estimate(const std::deque<Sample>& samples, double now,
                                             std::optional<double> extra) const {
  // The two lowest d: the second is the estimate, so that one share alone cannot set it.
  double lowest = std::numeric_limits<double>::infinity();
  double second = lowest;
  std::size_t count = 0;
  const auto take = [&](double d) {
    ++count;
    if (d < lowest) {
      second = lowest;
      lowest = d;
    } else if (d < second) {
      second = d;
    }
  };
  for (const Sample& s : samples) {
    if (now - s.at <= settings_.window) {
      take(s.d);
    }
  }
  if (extra) {
    take(*extra);
  }
  if (count == 0) {
    return std::nullopt;
  }
  return count == 1 ? lowest : second;
}

ClockOffsets::Judgement ClockOffsets::judge(std::uint16_t robot, double sourceTime,
                                            double now) const {
  Judgement j;
  const double d = now - sourceTime;
  const double bound = settings_.maxOffset;
  if (!std::isfinite(d)) {
    j.verdict = Verdict::Refuse;
    j.reason = RejectReason::InvalidHeader;
    j.detail = "non-finite source_time or receiver time";
    return j;
  }
  // Fits no allowed clock: refused before any history is looked at (no candidate either).
  if (d < -(bound + settings_.maxSkew) || d > bound + settings_.maxAge) {
    j.verdict = Verdict::Refuse;
    j.reason = d < 0.0 ? RejectReason::FromFuture : RejectReason::TooOld;
    j.detail = "source_time " + seconds(sourceTime) + ", receiver at " + seconds(now) +
               ": beyond share-max-clock-offset " + seconds(bound) + " of any clock";
    // The decoder judges by the offset: this one makes it refuse with the same reason.
    j.offset = 0.0;
    return j;
  }
  const auto found = mates_.find(robot);
  const std::optional<double> base =
      found != mates_.end() ? estimate(found->second.window, now, std::nullopt) : std::nullopt;
  const auto bounded = [&](double offset) {
    if (std::abs(offset) <= bound) {
      return true;
    }
    j.verdict = Verdict::Refuse;
    j.reason = RejectReason::ClockOffset;
    j.detail = "robot " + std::to_string(robot) + "'s clock is " + seconds(offset) +
               " behind this robot's (negative: ahead), beyond share-max-clock-offset " +
               seconds(bound);
    j.offset = offset;
    return false;
  };
  if (!base) {
    j.verdict = Verdict::NewBase;
    j.offset = d - settings_.minDelay;
    j.age = settings_.minDelay;
    bounded(d);
    return j;
  }
  // The pending candidate run: its lowest d and how many shares it holds.
  const std::deque<Sample>& run = found->second.candidate;
  double low = std::numeric_limits<double>::infinity();
  std::size_t held = 0;
  for (const Sample& s : run) {
    if (now - s.at <= settings_.window) {
      low = std::min(low, s.d);
      ++held;
    }
  }
  const bool continues = held > 0 && d >= low - settings_.maxSkew && d <= low + settings_.maxSkew;
  // Later than the base explains, with a stamp not after the newest believed (or continuing a
  // run begun so): the teammate's clock went back (a restart, a step), not a delayed share.
  const bool wentBack =
      d > *base + settings_.maxSkew && (!(sourceTime > found->second.newest) || continues);
  // A young base (fewer believed shares than confirm a candidate) may have been set by delayed
  // shares: the first share after a start is often the teammate's last one kept for late
  // joiners (transient local), up to a share period old. A faster share then lowers it, as the
  // fastest shares set the estimate, instead of being refused as from the future.
  std::size_t believedShares = 0;
  for (const Sample& s : found->second.window) {
    believedShares += now - s.at <= settings_.window ? 1 : 0;
  }
  const bool young = static_cast<int>(believedShares) < settings_.confirmShares;
  if ((d >= *base - settings_.maxSkew || young) && d <= *base + settings_.maxAge && !wentBack) {
    const double o = *estimate(found->second.window, now, d);
    j.verdict = Verdict::Believe;
    // A young base's faster share is placed by its own d, as the decoder checks its stamp by
    // this offset (o, still the delayed share's, would put it in the future).
    j.offset = (young ? std::min(o, d) : o) - settings_.minDelay;
    j.age = std::max(0.0, d - o) + settings_.minDelay;
    bounded(o);
    return j;
  }
  // Off the base: refused unless it confirms a candidate base.
  if (continues && static_cast<int>(held) + 1 >= settings_.confirmShares) {
    const double o = *estimate(run, now, d);
    j.verdict = Verdict::NewBase;
    j.offset = o - settings_.minDelay;
    j.age = std::max(0.0, d - o) + settings_.minDelay;
    bounded(o);
    return j;
  }
  j.verdict = Verdict::Refuse;
  j.candidate = true;
  j.offset = *base;  // the decoder refuses it by this offset with the same reason
  if (wentBack && d <= *base + settings_.maxAge) {
    j.reason = RejectReason::OutOfOrder;
    j.detail = "source_time " + seconds(sourceTime) + " is not after robot " +
               std::to_string(robot) + "'s newest, " + seconds(found->second.newest) +
               ", or continues shares that were not, and is " + seconds(d - *base) +
               " late: its clock went back";
  } else if (d < *base) {
    j.reason = RejectReason::FromFuture;
    j.detail = "source_time " + seconds(sourceTime) + " is " + seconds(*base - d) +
               " ahead of robot " + std::to_string(robot) + "'s clock as estimated";
  } else {
    j.reason = RejectReason::TooOld;
    j.detail = seconds(d - *base) + " old in this robot's clock, max-teammodel-age " +
               seconds(settings_.maxAge);
  }
  return j;
}

void ClockOffsets::believed(std::uint16_t robot, double sourceTime, double now,
                            const Judgement& judgement) {
  if (judgement.verdict == Verdict::Refuse) {
    return;
  }
  Mate& mate = mates_[robot];
  const Sample sample{now, now - sourceTime};
  if (judgement.verdict == Verdict::NewBase) {
    // A confirmed candidate's shares are the new base's first samples.
    const bool hadBase = estimate(mate.window, now, std::nullopt).has_value();
    mate.window.clear();
    for (const Sample& s : mate.candidate) {
      if (now - s.at <= settings_.window) {
        mate.window.push_back(s);
      }
    }
    newBases_ += hadBase ? 1 : 0;
    mate.newest = -std::numeric_limits<double>::infinity();
  }
  mate.newest = std::max(mate.newest, sourceTime);
  mate.candidate.clear();
  mate.window.push_back(sample);
  while (!mate.window.empty() &&
         (mate.window.size() > kMaxSamples || now - mate.window.front().at > settings_.window)) {
    mate.window.pop_front();
  }
}

void ClockOffsets::refused(std::uint16_t robot, double sourceTime, double now,
                           const Judgement& judgement) {
  if (judgement.verdict != Verdict::Refuse || !judgement.candidate) {
    return;
  }
  Mate& mate = mates_[robot];
  const double d = now - sourceTime;
  double low = std::numeric_limits<double>::infinity();
  for (const Sample& s : mate.candidate) {
    if (now - s.at <= settings_.window) {
      low = std::min(low, s.d);
    }
  }
  // A share that does not continue the run starts a new one.
  if (!(d >= low - settings_.maxSkew && d <= low + settings_.maxSkew)) {
    mate.candidate.clear();
  }
  mate.candidate.push_back({now, d});
  while (!mate.candidate.empty() && (mate.candidate.size() > kMaxSamples ||
                                     now - mate.candidate.front().at > settings_.window)) {
    mate.candidate.pop_front();
  }
}

std::optional<double> ClockOffsets::offset(std::uint16_t robot, double now) const {
  const auto found = mates_.find(robot);
  return found != mates_.end() ? estimate(found->second.window, now, std::nullopt) : std::nullopt;
}

}  // namespace team
