#include "eval/seeds.hpp"

#include <algorithm>

namespace eval {

std::vector<std::uint64_t> seedsOf(SeedSet set, int count) {
  const std::uint64_t first = set == SeedSet::Tuning ? kTuningSeedBase + 1 : 1;
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < std::clamp(count, 0, kMaxSeeds); ++i) {
    seeds.push_back(first + static_cast<std::uint64_t>(i));
  }
  return seeds;
}

const char* toString(SeedSet set) {
  return set == SeedSet::Tuning ? "tuning" : "report";
}

std::optional<SeedSet> seedSetNamed(std::string_view name) {
  if (name == "tuning") {
    return SeedSet::Tuning;
  }
  if (name == "report") {
    return SeedSet::Report;
  }
  return std::nullopt;
}

}  // namespace eval
