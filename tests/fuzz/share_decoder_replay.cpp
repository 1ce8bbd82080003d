// The share decoder's fuzz target without libFuzzer (fuzz_replay.hpp), over its seeds, and then
// over every input in the directories named after the mutation count (tests/fuzz/regressions:
// what a fuzzer once found stays a test in the g++ and sanitizer builds).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz_replay.hpp"
#include "share_fuzz_seeds.hpp"

int main(int argc, char** argv) {
  const int mutationsPerSeed = argc > 1 ? std::atoi(argv[1]) : 1000;
  gridgaze::fuzz::replay(team::fuzz::seedInputs(), mutationsPerSeed);
  for (int i = 2; i < argc; ++i) {
    for (const auto& entry : std::filesystem::directory_iterator(argv[i])) {
      if (!entry.is_regular_file() || entry.path().filename().string().rfind("share_decoder-", 0)) {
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
