// Seeds of the YAML parameter fuzz target: the project's parameter files (config/*.yaml) under
// the table selector byte each belongs to, and a few texts that each break one rule.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace gridgaze::fuzz {

inline std::vector<std::uint8_t> yamlSeed(std::uint8_t table, const std::string& text) {
  // Sized up front: GCC 12 warns falsely (-Warray-bounds) about inserting into a vector built
  // from a one-element initialiser list.
  std::vector<std::uint8_t> out;
  out.reserve(1 + text.size());
  out.push_back(table);
  out.insert(out.end(), text.begin(), text.end());
  return out;
}

// `configDir`: the source tree's config/ folder.
inline std::vector<std::pair<std::string, std::vector<std::uint8_t>>> yamlSeeds(
    const std::string& configDir) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds;
  const std::pair<const char*, std::uint8_t> files[] = {
      {"mapping.yaml", 0}, {"gaze.yaml", 2}, {"team.yaml", 3}};
  for (const auto& [fileName, tableOfFile] : files) {
    // Named copies: a lambda may not capture structured bindings (before C++20's P1091).
    const std::string file = fileName;
    const std::uint8_t table = tableOfFile;
    std::ifstream in(configDir + "/" + file);
    // Without the comment lines, and in pieces of 12 lines: the files' comments are most of
    // their bytes, and short inputs keep the fuzzer fast (yaml-cpp allocates for every node);
    // the loader treats every key alike, so the pieces reach the same code as the whole file.
    std::string text;
    int lines = 0;
    int piece = 0;
    const auto flush = [&] {
      if (!text.empty()) {
        // Past the first piece, mapping.yaml's lines are no longer under "mapping:": they
        // go to the mapping table without a section.
        const std::uint8_t selector = piece > 0 && table == 0 ? 1 : table;
        seeds.emplace_back(file + "." + std::to_string(piece++), yamlSeed(selector, text));
      }
      text.clear();
      lines = 0;
    };
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') {
        text += line + "\n";
        if (++lines == 12) {
          flush();
        }
      }
    }
    flush();
  }
  seeds.emplace_back("unknown-key", yamlSeed(1, "max-age: 1500\nno-such-key: 1\n"));
  seeds.emplace_back("out-of-range", yamlSeed(1, "max-age: -5\n"));
  seeds.emplace_back("wrong-type", yamlSeed(2, "number-of-particles: [1, 2]\n"));
  seeds.emplace_back("map-key", yamlSeed(3, "? {a: 1}\n: 2\n"));
  seeds.emplace_back("not-a-map", yamlSeed(0, "- mapping\n"));
  seeds.emplace_back("anchors", yamlSeed(1, "a: &x 1\nmax-age: *x\n"));
  seeds.emplace_back("broken", yamlSeed(2, "{ [ : \"\n"));
  return seeds;
}

}  // namespace gridgaze::fuzz
