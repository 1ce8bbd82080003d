// The sample validation fuzz target without libFuzzer (fuzz_replay.hpp): every seed must come
// through whole (a seed that validation or a conversion refuses explores nothing past it), then
// the seeds and their mutations, then every input in the directories named after the mutation
// count whose name starts with "sample_validation-" (tests/fuzz/regressions: what a fuzzer once
// found stays a test in the g++ and sanitizer builds).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_replay.hpp"
#include "sample_fuzz_seeds.hpp"

int main(int argc, char** argv) {
  const int mutationsPerSeed = argc > 1 ? std::atoi(argv[1]) : 1000;
  const auto seeds = gridgaze::dds::fuzz::sampleSeeds();
  for (const auto& [name, input] : seeds) {
    if (!gridgaze::dds::fuzz::sampleAccepted(input.data(), input.size())) {
      std::fprintf(stderr, "seed %s is refused\n", name.c_str());
      return 1;
    }
  }
  gridgaze::fuzz::replay(seeds, mutationsPerSeed);
  for (int i = 2; i < argc; ++i) {
    for (const auto& entry : std::filesystem::directory_iterator(argv[i])) {
      if (!entry.is_regular_file() ||
          entry.path().filename().string().rfind("sample_validation-", 0)) {
        continue;
      }
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<std::uint8_t> input{std::istreambuf_iterator<char>(in), {}};
      LLVMFuzzerTestOneInput(input.data(), input.size());
      std::printf("regression %s: no crash\n", entry.path().filename().c_str());
    }
  }
  return 0;
}
