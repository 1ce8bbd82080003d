// ClockOffsets: each teammate's clock offset as the receiver estimates it from its shares'
// arrival, so that a share's age is judged in the receiver's clock (issue 17, item 1: "shares
// between robots tolerate a bounded clock offset"; thesis 8.1: shares age out with
// max-teammodel-age, 6.2). Robots' clocks are offset by tens to hundreds of milliseconds even
// when synchronised: judged on the sender's stamp alone, a share from a teammate 0.2 s ahead
// would be "from the future", one from a teammate 0.3 s behind 0.3 s too old.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "grid/mapping_parameters.hpp"
#include "team/share_codec.hpp"
#include "team/team_parameters.hpp"

namespace team {

// What the estimator needs from team.yaml and table 6.1 (defaults: TeamParameters', stated there
// once, and max-teammodel-age).
struct ClockOffsetSettings {
  double maxOffset = TeamParameters{}.shareMaxClockOffset;       // s
  double maxSkew = TeamParameters{}.shareMaxClockSkew;           // s
  double window = TeamParameters{}.shareClockWindow;             // s of the receiver's clock
  int confirmShares = TeamParameters{}.shareClockConfirmShares;  // shares
  double minDelay = TeamParameters{}.shareMinDelay;              // s
  double maxAge = grid::MappingParameters{}.maxTeammodelAge;     // s

  static ClockOffsetSettings from(const TeamParameters& team,
                                  const grid::MappingParameters& mapping);
  bool operator==(const ClockOffsetSettings&) const = default;
};

// The rule, per teammate, with t a share's source time (the sender's clock) and `now` the
// receiver's frame time it is handed to the fusion at; d = now − t is the sender's offset plus
// the share's one-way delay, and the delay is ≥ 0:
// - the offset estimate o is the second-lowest d of the shares believed over the last
//   share-clock-window of the receiver's clock (the lowest while it holds one), so the fastest
//   shares set it and no single share moves it by itself; the share's time in the receiver's
//   clock is t + o − m and its age max(0, d − o) + m, m = share-min-delay: the delay the
//   window's fastest shares are taken to have had (o holds the offset plus that least delay,
//   which no receiver can tell apart). In one process every share is fused one frame after its
//   stamp, and m = one frame leaves every age as it was on one clock; across hosts the least
//   delay is the link's millisecond plus 0 to 1 frame of waiting.
// - with o the estimate of the window before the share: o − share-max-clock-skew ≤ d ≤
//   o + max-teammodel-age is the same clock base (believed, it joins the window, a pending
//   candidate is dropped), unless d > o + share-max-clock-skew and t is not after the newest
//   stamp believed (or the share continues a run begun so): that is the teammate's clock gone
//   back, not a delayed share (out_of_order).
//   d below the base is a share from the teammate's future (from_future), d above it too old
//   (too_old); all three are refused and begin or continue a candidate base.
// - a candidate is a run of consecutive refused shares whose d lie within share-max-clock-skew
//   of the run's lowest; its share-clock-confirm-shares-th share is believed and the candidate
//   becomes the base (the teammate restarted or its time service stepped): one hostile or
//   glitched share, or a few between genuine ones, never move the estimate.
// - a teammate whose window is empty (the first share, or silent for a window) starts a base
//   with its share; while the base holds fewer believed shares than share-clock-confirm-shares,
//   a share below it is believed too (the first share after a start is often a delayed one, the
//   teammate's last share kept for late joiners).
// - no share is believed with |o| > share-max-clock-offset (clock_offset), and a share with
//   d < −(share-max-clock-offset + share-max-clock-skew) or d > share-max-clock-offset +
//   max-teammodel-age fits no allowed clock at all: refused without becoming a candidate.
// judge() says what a share would be, without changing anything; the fusion calls believed()
// once the share was fused and refused() once it was refused for its time (a well-formed share:
// one the decoder refused for anything else is no evidence of a clock).
class ClockOffsets {
 public:
  enum class Verdict {
    Believe,  // the teammate's clock base as known
    NewBase,  // a new base (first share, or a confirmed candidate): forget the old order
    Refuse,
  };
  struct Judgement {
    Verdict verdict = Verdict::Believe;
    RejectReason reason = RejectReason::None;  // of a refusal: FromFuture, TooOld, ClockOffset
    std::string detail;
    double offset = 0.0;     // s: the share's time in the receiver's clock is t + offset
    double age = 0.0;        // s, in the receiver's clock, ≥ m (of a believed share)
    bool candidate = false;  // a refusal that begins or continues a candidate base
  };

  explicit ClockOffsets(const ClockOffsetSettings& settings = {});

  Judgement judge(std::uint16_t robot, double sourceTime, double now) const;
  // The share judged Believe or NewBase was fused.
  void believed(std::uint16_t robot, double sourceTime, double now, const Judgement& judgement);
  // The share judged Refuse (candidate) was refused for its time.
  void refused(std::uint16_t robot, double sourceTime, double now, const Judgement& judgement);

  // The current estimate o of a teammate's offset (receiver minus sender clock), when known.
  std::optional<double> offset(std::uint16_t robot, double now) const;
  // New bases taken after the first (restarts and steps of teammates' clocks).
  std::uint64_t newBases() const { return newBases_; }
  const ClockOffsetSettings& settings() const { return settings_; }

  // At most this many shares per window (a flood cannot grow it): 20 s at 2 Hz and more.
  static constexpr std::size_t kMaxSamples = 64;

 private:
  struct Sample {
    double at;  // receiver's clock
    double d;   // s, now − source time
  };
  struct Mate {
    std::deque<Sample> window;     // the believed base
    std::deque<Sample> candidate;  // consecutive refused shares agreeing on another base
    double newest = -std::numeric_limits<double>::infinity();  // believed source time
  };
  // The samples of `window` still within share-clock-window of `now`, plus `extra`.
  std::optional<double> estimate(const std::deque<Sample>& samples, double now,
                                 std::optional<double> extra) const;

  ClockOffsetSettings settings_;
  std::map<std::uint16_t, Mate> mates_;
  std::uint64_t newBases_ = 0;
};

}  // namespace team
