// The sample validation fuzz target without libFuzzer (fuzz_replay.hpp), over its seeds.
#include <cstdlib>

#include "fuzz_replay.hpp"
#include "sample_fuzz_seeds.hpp"

int main(int argc, char** argv) {
  const int mutationsPerSeed = argc > 1 ? std::atoi(argv[1]) : 1000;
  gridgaze::fuzz::replay(gridgaze::dds::fuzz::sampleSeeds(), mutationsPerSeed);
  return 0;
}
