// libgrid benchmarks (issue "Foundation"): beam drawing, whole-map Bayes merge, entropy LUT.
// Reported, never asserted. Run: build/bin/libgrid_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "grid/drawing_beam.hpp"
#include "grid/entropy.hpp"
#include "grid/field_geometry.hpp"
#include "grid/map_merger.hpp"
#include "grid/maps.hpp"

namespace {

// 3 m beams (60 cells at 5 cm) from around the field centre in random directions into
// CountGridCells on the 7.4 × 5.4 m carpet. range(0) = 1: 60 beams per frame with UpdateIndex as
// the camera model draws them (overlapping cells are skipped, which costs branches);
// range(0) = 0: every beam independent (no UpdateIndex), the "3 m beams per second".
void BM_Beam3mIntoCountCells(benchmark::State& state) {
  const bool frames = state.range(0) != 0;
  const grid::FieldGeometry field;
  grid::ObstacleGridMap map(field.carpetGrid(0.05));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  constexpr int kBeams = 4096;
  std::vector<Eigen::Vector2d> starts(kBeams);
  std::vector<Eigen::Vector2d> ends(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const Eigen::Vector2d s(offset(rng), offset(rng));
    const double a = angle(rng);
    starts[i] = s;
    ends[i] = s + 3.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  grid::BeamParameters beam;
  beam.maxTrustedDistance = 4.0;
  beam.isObstacle = true;
  grid::DrawOptions options;
  long long cells = 0;
  int i = 0;
  for (auto _ : state) {
    if (frames && i % 60 == 0) {
      options.updateIndex = map.beginFrame();
    }
    const auto& s = starts[static_cast<std::size_t>(i % kBeams)];
    beam.robotPosition = s;
    const grid::BeamResult r = drawBeam(map, s, ends[static_cast<std::size_t>(i % kBeams)], beam,
                                        grid::MergeCount{}, options);
    cells += r.cellsUpdated;
    ++i;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["cells_per_beam"] =
      benchmark::Counter(static_cast<double>(cells) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_Beam3mIntoCountCells)->ArgName("frames")->Arg(0)->Arg(1);

// Whole-map Bayes merge (algorithm 2 with 2.10) of two carpet maps at 5 cm.
void BM_WholeMapBayesMerge(benchmark::State& state) {
  const grid::FieldGeometry field;
  grid::OccupancyGridMap to(field.carpetGrid(0.05));
  grid::OccupancyGridMap from(field.carpetGrid(0.05));
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> p(0.2F, 0.8F);
  for (auto& c : from.cells()) {
    c.setValue(p(rng));
  }
  for (auto& c : to.cells()) {
    c.setValue(p(rng));
  }
  for (auto _ : state) {
    const grid::MergeStatus status = grid::mergeMaps(to, from, grid::MergeBayes{});
    benchmark::DoNotOptimize(status);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(to.cellCount()));
}
BENCHMARK(BM_WholeMapBayesMerge);

std::vector<float> probabilities() {
  std::vector<float> values(148 * 108);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> p(0.0F, 1.0F);
  for (float& v : values) {
    v = p(rng);
  }
  return values;
}

// Entropy of every cell of a 5 cm carpet map, exact (2.20, two log2) against the LUT (7.1).
void BM_EntropyExactLog2(benchmark::State& state) {
  const std::vector<float> values = probabilities();
  for (auto _ : state) {
    float sum = 0.0F;
    for (float v : values) {
      sum += grid::cellEntropy(v);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(values.size()));
}
BENCHMARK(BM_EntropyExactLog2);

void BM_EntropyLookupTable(benchmark::State& state) {
  const std::vector<float> values = probabilities();
  const grid::EntropyLookupTable& table = grid::EntropyLookupTable::instance();
  for (auto _ : state) {
    float sum = 0.0F;
    for (float v : values) {
      sum += table(v);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(values.size()));
}
BENCHMARK(BM_EntropyLookupTable);

}  // namespace

BENCHMARK_MAIN();
