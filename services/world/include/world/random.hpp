// Deterministic random streams of the simulated world (issue 3): every consumer of randomness
// draws from its own seeded std::mt19937_64, so the same scenario and seed give bit-identical
// outputs, and an extra draw in one module never shifts the numbers another module sees.
#pragma once

#include <cstdint>
#include <random>

namespace world {

// What a stream is for. Robots get one stream of each robot kind, keyed by their index.
enum class Stream : std::uint64_t {
  Placement = 1,     // random positions of the scenario (world)
  Ball = 2,          // ball physics (world)
  Motion = 3,        // scripted motions (robot)
  Head = 4,          // head joint readings (robot)
  Perception = 5,    // obstacle, ball and landmark percepts (robot)
  Localization = 6,  // self-localization estimate (robot)
  Failures = 7,      // falls and pose jumps (robot)
  Camera = 8,        // the realistic camera: mounting, gait phase, detection errors (robot)
};

class Random {
 public:
  explicit Random(std::uint64_t seed = 0) : engine_(seed) {}
  // The stream `stream` of robot `index` (0 for world streams) for a scenario seed. SplitMix64
  // mixes the three so that neighbouring seeds or robots give unrelated sequences.
  static Random forStream(std::uint64_t seed, Stream stream, std::uint64_t index = 0);
  static std::uint64_t deriveSeed(std::uint64_t seed, Stream stream, std::uint64_t index = 0);

  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, 1) from the upper 53 bits. std::uniform_real_distribution and
  // std::normal_distribution are left to the standard library's choice of algorithm; these are
  // not, so the outputs do not depend on which library the world was built with.
  double uniform() { return static_cast<double>(engine_() >> 11U) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Standard normal (Marsaglia's polar method; the second value of a pair is kept).
  double normal();
  double normal(double stdDev) { return stdDev * normal(); }
  bool bernoulli(double probability) { return uniform() < probability; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace world
