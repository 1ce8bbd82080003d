// The fuzz targets without libFuzzer, for the normal (g++, and sanitizer) builds: every seed,
// then deterministic mutations of it (bit flips, truncations, overwritten and inserted bytes,
// spliced seeds) through LLVMFuzzerTestOneInput. A crash, a sanitizer report or a broken
// invariant (the targets abort) fails the test. Coverage-guided fuzzing is run-short.sh's job.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace gridgaze::fuzz {

using Seeds = std::vector<std::pair<std::string, std::vector<std::uint8_t>>>;

// Runs every seed and `mutationsPerSeed` mutations of each; returns the number of inputs run.
inline long replay(const Seeds& seeds, int mutationsPerSeed) {
  std::mt19937 rng(12345);
  long runs = 0;
  const auto pick = [&](std::size_t n) {
    return n == 0 ? std::size_t{0} : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  for (const auto& [name, input] : seeds) {
    LLVMFuzzerTestOneInput(input.data(), input.size());
    ++runs;
    for (int m = 0; m < mutationsPerSeed; ++m) {
      std::vector<std::uint8_t> x = input;
      switch (m % 5) {
        case 0:  // flip 1-8 bits
          for (int k = 0, n = 1 + static_cast<int>(pick(8)); k < n && !x.empty(); ++k) {
            x[pick(x.size())] ^= static_cast<std::uint8_t>(1U << pick(8));
          }
          break;
        case 1:  // truncate
          x.resize(pick(x.size() + 1));
          break;
        case 2:  // overwrite a byte with an interesting value
          if (!x.empty()) {
            const std::uint8_t values[] = {0x00, 0xFF, 0x7F, 0x80, 0x0B, 0x05, 0x28, 0xFD};
            x[pick(x.size())] = values[pick(8)];
          }
          break;
        case 3:  // insert random bytes
          for (int k = 0, n = 1 + static_cast<int>(pick(16)); k < n; ++k) {
            x.insert(x.begin() + static_cast<std::ptrdiff_t>(pick(x.size() + 1)),
                     static_cast<std::uint8_t>(pick(256)));
          }
          break;
        default: {  // splice: this seed's head, another seed's tail
          const auto& other = seeds[pick(seeds.size())].second;
          x.resize(pick(x.size() + 1));
          const std::size_t from = pick(other.size() + 1);
          x.insert(x.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
          break;
        }
      }
      LLVMFuzzerTestOneInput(x.data(), x.size());
      ++runs;
    }
  }
  std::printf("%ld inputs from %zu seeds: no crash, every invariant held\n", runs, seeds.size());
  return runs;
}

}  // namespace gridgaze::fuzz
