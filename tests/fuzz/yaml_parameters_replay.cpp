// The YAML parameter loader's fuzz target without libFuzzer (fuzz_replay.hpp), over its seeds.
#include <cstdlib>

#include "fuzz_replay.hpp"
#include "yaml_fuzz_seeds.hpp"

int main(int argc, char** argv) {
  const int mutationsPerSeed = argc > 1 ? std::atoi(argv[1]) : 1000;
  gridgaze::fuzz::replay(gridgaze::fuzz::yamlSeeds(GRIDGAZE_CONFIG_DIR), mutationsPerSeed);
  return 0;
}
