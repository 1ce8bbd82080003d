// The seeds of gridgaze-eval and gridgaze-eval-sweep (issue 15): two fixed, disjoint sets, so
// that a parameter is chosen on seeds the report never shows. Defaults are tuned with
// gridgaze-eval-sweep on the tuning set (its default); report.md's tables are over the report
// set (gridgaze-eval's default). Every experiment of a run uses the same seeds of its set; the
// scenarios' own `seed:` keys are for the services and tests that run a scenario without one.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace eval {

enum class SeedSet : std::uint8_t { Tuning, Report };

// The one statement of both sets: report seeds 1..N, tuning seeds kTuningSeedBase + 1..N. At
// most kMaxSeeds per set, so that the two never meet.
inline constexpr int kMaxSeeds = 100;
inline constexpr std::uint64_t kTuningSeedBase = 1000;
static_assert(static_cast<std::uint64_t>(kMaxSeeds) < kTuningSeedBase + 1,
              "the tuning and the report seeds must be disjoint");

// The first `count` seeds of `set` (count clamped to [0, kMaxSeeds]).
std::vector<std::uint64_t> seedsOf(SeedSet set, int count);

// "tuning" / "report".
const char* toString(SeedSet set);
// The set named `name`, or nothing when it names none.
std::optional<SeedSet> seedSetNamed(std::string_view name);

}  // namespace eval
