// Writes the seed corpora of the fuzz targets for libFuzzer (fuzz-build.sh):
//   fuzz_seeds <seeds dir> <config dir>  →  <seeds dir>/{sample_validation,yaml_parameters}/*
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sample_fuzz_seeds.hpp"
#include "yaml_fuzz_seeds.hpp"

namespace {

void write(const std::filesystem::path& dir,
           const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& seeds) {
  std::filesystem::create_directories(dir);
  for (const auto& [name, bytes] : seeds) {
    std::ofstream out(dir / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  std::cout << seeds.size() << " seeds in " << dir.string() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fuzz_seeds <seeds dir> <config dir>\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  write(out / "sample_validation", gridgaze::dds::fuzz::sampleSeeds());
  write(out / "yaml_parameters", gridgaze::fuzz::yamlSeeds(argv[2]));
  return 0;
}
