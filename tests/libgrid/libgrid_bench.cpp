// libgrid benchmarks (issue "Foundation", issue 22): beam drawing, whole-map Bayes merge, entropy
// LUT. The *Yardsticks benchmarks carry their own baselines (issue 22 item 1): in every iteration
// they run ours and each baseline on the same rays or grid, interleaved, so that the ratios they
// report as counters (ours / baseline, rates) hold on a machine whose speed swings by 3× from one
// minute to the next. Reported, never asserted. Run: taskset -c 1 build/bin/libgrid_bench
#include <benchmark/benchmark.h>
#include <octomap/octomap.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

// ---- Yardsticks (issue 22 item 1) ----

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The baseline of the issue: a 2-D log-odds grid with integer Bresenham, written plainly (one
// float per cell, a bounds test and the textbook error update per cell), OctoMap's default
// increments (miss 0.4, hit 0.7) and clamping bounds.
class PlainLogOddsGrid {
 public:
  PlainLogOddsGrid(int sizeX, int sizeY, double resolution, Eigen::Vector2d origin)
      : sizeX_(sizeX),
        sizeY_(sizeY),
        resolution_(resolution),
        origin_(origin),
        cells_(static_cast<std::size_t>(sizeX) * static_cast<std::size_t>(sizeY), 0.0F) {}

  // Cells from start to end, all free but the end (occupied when `hit`). Returns the cells
  // updated.
  int insertRay(const Eigen::Vector2d& start, const Eigen::Vector2d& end, bool hit) {
    int x0 = static_cast<int>(std::floor((start.x() - origin_.x()) / resolution_));
    int y0 = static_cast<int>(std::floor((start.y() - origin_.y()) / resolution_));
    const int x1 = static_cast<int>(std::floor((end.x() - origin_.x()) / resolution_));
    const int y1 = static_cast<int>(std::floor((end.y() - origin_.y()) / resolution_));
    const int dx = std::abs(x1 - x0);
    const int dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1;
    const int sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    int updated = 0;
    while (true) {
      const bool last = x0 == x1 && y0 == y1;
      if (x0 >= 0 && y0 >= 0 && x0 < sizeX_ && y0 < sizeY_) {
        float& l = cells_[static_cast<std::size_t>(y0) * static_cast<std::size_t>(sizeX_) +
                          static_cast<std::size_t>(x0)];
        l = std::clamp(l + (last && hit ? kHit : kMiss), kMin, kMax);
        ++updated;
      }
      if (last) {
        break;
      }
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x0 += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y0 += sy;
      }
    }
    return updated;
  }
  // Whole-map merge: log odds add (2.13 with p0 = 0.5), clamped.
  void merge(const PlainLogOddsGrid& other) {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      cells_[i] = std::clamp(cells_[i] + other.cells_[i], kMin, kMax);
    }
  }
  std::vector<float>& cells() { return cells_; }

 private:
  static constexpr float kHit = 0.8472979F;    // log(0.7 / 0.3)
  static constexpr float kMiss = -0.4054651F;  // log(0.4 / 0.6)
  static constexpr float kMin = -6.906755F;    // log(0.001 / 0.999)
  static constexpr float kMax = 6.906755F;
  int sizeX_;
  int sizeY_;
  double resolution_;
  Eigen::Vector2d origin_;
  std::vector<float> cells_;
};

struct Ray {
  Eigen::Vector2d start;
  Eigen::Vector2d end;
};

// 3 m rays as in BM_Beam3mIntoCountCells; `perFrame` rays share their start (one robot position
// per frame, as a camera frame's scanlines do, and as insertPointCloud takes them).
std::vector<Ray> rays3m(int count, int perFrame) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  std::vector<Ray> rays(static_cast<std::size_t>(count));
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int i = 0; i < count; ++i) {
    if (i % perFrame == 0) {
      s = Eigen::Vector2d(offset(rng), offset(rng));
    }
    const double a = angle(rng);
    rays[static_cast<std::size_t>(i)] = {s, s + 3.0 * Eigen::Vector2d(std::cos(a), std::sin(a))};
  }
  return rays;
}

void ratioCounters(benchmark::State& state, const char* unit, double items, double ours,
                   double plain, double octo) {
  state.counters[std::string("ours_M") + unit + "_per_s"] = items / ours * 1e-6;
  state.counters[std::string("plain_M") + unit + "_per_s"] = items / plain * 1e-6;
  state.counters[std::string("octomap_M") + unit + "_per_s"] = items / octo * 1e-6;
  // Rate ratios: ours / baseline (> 1: we are faster).
  state.counters["x_plain"] = plain / ours;
  state.counters["x_octomap"] = octo / ours;
}

// 3 m beams into CountGridCells (ours, drawBeam with MergeCount) against the plain log-odds grid
// and OctoMap 1.9 at 5 cm, interleaved per iteration on the same 4096 rays. frames = 0: every ray
// on its own (no UpdateIndex) and OctoMap's insertRay; frames = 1: 60 rays per frame with
// UpdateIndex (ours) and insertPointCloud (OctoMap, one voxel update per frame), the plain grid
// ray by ray either way. Counters: each one's rate in M rays/s and ours as a multiple of each
// (x_plain: the goal is ≥ 0.5; x_octomap: ≥ 25).
void BM_BeamYardsticks(benchmark::State& state) {
  const bool frames = state.range(0) != 0;
  constexpr int kRays = 4096;
  constexpr int kPerFrame = 60;
  const std::vector<Ray> rays = rays3m(kRays, kPerFrame);
  const grid::FieldGeometry field;
  grid::ObstacleGridMap map(field.carpetGrid(0.05));
  const Eigen::Vector2d origin = map.worldTmap().translation();
  PlainLogOddsGrid plain(map.sizeX(), map.sizeY(), map.resolution(), origin);
  octomap::OcTree tree(map.resolution());
  const auto z = static_cast<float>(0.5 * map.resolution());
  grid::BeamParameters beam;
  beam.maxTrustedDistance = 4.0;
  beam.isObstacle = true;
  grid::DrawOptions options;
  octomap::Pointcloud cloud;
  double ours = 0.0;
  double base = 0.0;
  double octo = 0.0;
  long long cells = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (int i = 0; i < kRays; ++i) {
      if (frames && i % kPerFrame == 0) {
        options.updateIndex = map.beginFrame();
      }
      const Ray& r = rays[static_cast<std::size_t>(i)];
      beam.robotPosition = r.start;
      cells += drawBeam(map, r.start, r.end, beam, grid::MergeCount{}, options).cellsUpdated;
    }
    auto t1 = Clock::now();
    int plainCells = 0;
    for (const Ray& r : rays) {
      plainCells += plain.insertRay(r.start, r.end, true);
    }
    benchmark::DoNotOptimize(plainCells);
    auto t2 = Clock::now();
    if (frames) {
      for (int f = 0; f < kRays; f += kPerFrame) {
        cloud.clear();
        const int n = std::min(kPerFrame, kRays - f);
        for (int i = f; i < f + n; ++i) {
          const Ray& r = rays[static_cast<std::size_t>(i)];
          cloud.push_back(static_cast<float>(r.end.x()), static_cast<float>(r.end.y()), z);
        }
        const Ray& r = rays[static_cast<std::size_t>(f)];
        tree.insertPointCloud(cloud, octomap::point3d(static_cast<float>(r.start.x()),
                                                      static_cast<float>(r.start.y()), z));
      }
    } else {
      for (const Ray& r : rays) {
        tree.insertRay(
            octomap::point3d(static_cast<float>(r.start.x()), static_cast<float>(r.start.y()), z),
            octomap::point3d(static_cast<float>(r.end.x()), static_cast<float>(r.end.y()), z));
      }
    }
    auto t3 = Clock::now();
    ours += seconds(t0, t1);
    base += seconds(t1, t2);
    octo += seconds(t2, t3);
  }
  const double n = static_cast<double>(state.iterations()) * kRays;
  state.SetItemsProcessed(static_cast<long long>(n));
  ratioCounters(state, "rays", n, ours, base, octo);
  state.counters["cells_per_ray"] = static_cast<double>(cells) / n;
}
BENCHMARK(BM_BeamYardsticks)->ArgName("frames")->Arg(0)->Arg(1)->MinTime(2.0);

// Whole-map Bayes merge of two 5 cm carpet maps (ours: algorithm 2 with 2.10 on GridCellBase)
// against the plain log-odds grid's add and OctoMap merging one tree into another the way its
// users do (every leaf of the source updated into the target by its log odds, lazily, then the
// inner nodes once), interleaved per iteration. Counters in M cells/s and ours as a multiple.
void BM_MergeYardsticks(benchmark::State& state) {
  const grid::FieldGeometry field;
  grid::OccupancyGridMap to(field.carpetGrid(0.05));
  grid::OccupancyGridMap from(field.carpetGrid(0.05));
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> p(0.2F, 0.8F);
  PlainLogOddsGrid plainTo(to.sizeX(), to.sizeY(), to.resolution(), Eigen::Vector2d::Zero());
  PlainLogOddsGrid plainFrom(to.sizeX(), to.sizeY(), to.resolution(), Eigen::Vector2d::Zero());
  octomap::OcTree treeTo(to.resolution());
  octomap::OcTree treeFrom(to.resolution());
  const auto z = static_cast<float>(0.5 * to.resolution());
  for (int y = 0; y < to.sizeY(); ++y) {
    for (int x = 0; x < to.sizeX(); ++x) {
      const std::size_t i = to.linearIndex(x, y);
      const float a = p(rng);
      const float b = p(rng);
      from.cells()[i].setValue(a);
      to.cells()[i].setValue(b);
      plainFrom.cells()[i] = grid::logOdds(a);
      plainTo.cells()[i] = grid::logOdds(b);
      const octomap::point3d at(static_cast<float>((x + 0.5) * to.resolution()),
                                static_cast<float>((y + 0.5) * to.resolution()), z);
      treeFrom.setNodeValue(at, grid::logOdds(a), true);
      treeTo.setNodeValue(at, grid::logOdds(b), true);
    }
  }
  treeFrom.updateInnerOccupancy();
  treeTo.updateInnerOccupancy();
  double ours = 0.0;
  double base = 0.0;
  double octo = 0.0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    const grid::MergeStatus status = grid::mergeMaps(to, from, grid::MergeBayes{});
    benchmark::DoNotOptimize(status);
    benchmark::ClobberMemory();
    auto t1 = Clock::now();
    plainTo.merge(plainFrom);
    benchmark::DoNotOptimize(plainTo.cells().data());
    benchmark::ClobberMemory();
    auto t2 = Clock::now();
    for (auto it = treeFrom.begin_leafs(), end = treeFrom.end_leafs(); it != end; ++it) {
      treeTo.updateNode(it.getKey(), it->getLogOdds(), true);
    }
    treeTo.updateInnerOccupancy();
    auto t3 = Clock::now();
    ours += seconds(t0, t1);
    base += seconds(t1, t2);
    octo += seconds(t2, t3);
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(to.cellCount());
  state.SetItemsProcessed(static_cast<long long>(n));
  ratioCounters(state, "cells", n, ours, base, octo);
}
BENCHMARK(BM_MergeYardsticks)->MinTime(2.0);

// The entropy LUT (7.1) against the exact 2.20 (two std::log2), interleaved on the same cells,
// as the entropy map uses them: one pass writing H(p) per cell. x_log2 is the LUT's speed as a
// multiple of std::log2's (goal ≥ 8). (BM_EntropyLookupTable above sums instead, which a chain of
// float additions, 3 cycles each, bounds at about 4× std::log2 however fast the table is.)
void BM_EntropyLutYardstick(benchmark::State& state) {
  const std::vector<float> values = probabilities();
  std::vector<float> out(values.size());
  const grid::EntropyLookupTable& table = grid::EntropyLookupTable::instance();
  double lut = 0.0;
  double exact = 0.0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < values.size(); ++i) {
      out[i] = table(values[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    auto t1 = Clock::now();
    for (std::size_t i = 0; i < values.size(); ++i) {
      out[i] = grid::cellEntropy(values[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    auto t2 = Clock::now();
    lut += seconds(t0, t1);
    exact += seconds(t1, t2);
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(values.size());
  state.counters["lut_Mcells_per_s"] = n / lut * 1e-6;
  state.counters["log2_Mcells_per_s"] = n / exact * 1e-6;
  state.counters["x_log2"] = exact / lut;
}
BENCHMARK(BM_EntropyLutYardstick)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
