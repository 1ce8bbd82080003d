// Writes the seed corpus of the share decoder's fuzz target into a directory.
// Usage: share_fuzz_seeds <directory>
#include "share_fuzz_seeds.hpp"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus directory>\n", argv[0]);
    return 2;
  }
  int written = 0;
  for (const auto& [name, input] : team::fuzz::seedInputs()) {
    std::ofstream out(std::string(argv[1]) + "/" + name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(input.data()),
              static_cast<std::streamsize>(input.size()));
    if (!out) {
      std::fprintf(stderr, "cannot write %s/%s\n", argv[1], name.c_str());
      return 1;
    }
    ++written;
  }
  std::printf("%d seeds in %s\n", written, argv[1]);
  return 0;
}
