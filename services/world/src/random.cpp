#include "world/random.hpp"

#include <cmath>

namespace world {
namespace {

std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

}  // namespace

std::uint64_t Random::deriveSeed(std::uint64_t seed, Stream stream, std::uint64_t index) {
  std::uint64_t h = splitMix64(seed);
  h = splitMix64(h ^ static_cast<std::uint64_t>(stream));
  return splitMix64(h ^ (index * 0xD6E8FEB86659FD93ULL));
}

Random Random::forStream(std::uint64_t seed, Stream stream, std::uint64_t index) {
  return Random(deriveSeed(seed, stream, index));
}

double Random::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  double x = 0.0;
  double y = 0.0;
  double s = 0.0;
  do {
    x = 2.0 * uniform() - 1.0;
    y = 2.0 * uniform() - 1.0;
    s = x * x + y * y;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = y * factor;
  hasSpare_ = true;
  return x * factor;
}

}  // namespace world
