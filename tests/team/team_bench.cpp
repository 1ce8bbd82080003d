// Team sharing benchmark (issue 7, thesis 8.1's accuracy/traffic trade-off): bytes per share,
// bytes per second, compression ratio and the fused map's accuracy are printed first; then
// Google Benchmark times encode, decode, fuse and draw per share. Reported, never asserted.
// Run: build/bin/team_bench   (add --benchmark_filter=none for the report alone)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <numbers>

#include "synthetic_world.hpp"
#include "team/bandwidth.hpp"
#include "team/team_fusion.hpp"

namespace {

using team::testing::Disc;

const grid::GridMapBase& carpet() {
  static const grid::GridMapBase geometry = grid::FieldGeometry().carpetGrid(0.05);
  return geometry;
}

// Three robots of one team among the realistic obstacles, each sweeping its head ±60° for 3 s.
struct Robot {
  std::uint16_t id;
  Eigen::Vector2d position;
  double heading;
};
const Robot kRobots[] = {{1, {-1.5, 0.3}, 0.0},
                         {2, {1.6, -0.6}, std::numbers::pi},
                         {3, {0.2, 1.9}, -std::numbers::pi / 2.0}};

const std::vector<grid::ObstacleGridMap>& robotMaps() {
  static const std::vector<grid::ObstacleGridMap> maps = [] {
    std::vector<grid::ObstacleGridMap> m;
    // The robots are obstacles to each other as well.
    std::vector<Disc> world = team::testing::realisticObstacles();
    for (const Robot& r : kRobots) {
      world.push_back({r.position, 0.2});
    }
    for (const Robot& r : kRobots) {
      std::vector<Disc> others;
      for (const Disc& d : world) {
        if ((d.centre - r.position).norm() > 1e-9) {
          others.push_back(d);
        }
      }
      m.emplace_back(carpet());
      team::testing::sweep(m.back(), r.position, r.heading, 120.0 * std::numbers::pi / 180.0, 90,
                           others);
    }
    return m;
  }();
  return maps;
}

team::ShareSender senderOf(const Robot& r, double time) {
  team::ShareSender s;
  s.team = 1;
  s.robot = r.id;
  s.sourceTime = time;
  s.pose = {r.position.x(), r.position.y(), r.heading};
  s.localizationReliability = 0.95;
  return s;
}

team::FusionSettings settingsOf(std::uint16_t robot) {
  const team::TeamParameters defaults;
  return team::FusionSettings::from(defaults, grid::MappingParameters{}, 1, robot);
}

void report() {
  const team::TeamParameters defaults;
  const auto& maps = robotMaps();
  std::printf("Team share report (realistic map: 148 x 108 cells of 5 cm, robot 1's sweep)\n");
  std::printf("%-10s %6s %6s %6s %8s %8s %9s %9s\n", "encoding", "factor", "zstd", "cells",
              "payload", "sample", "ratio", "B/s@2Hz");
  const std::size_t floatMap = carpet().cellCount() * sizeof(float);
  for (const bool fine : {false, true}) {
    for (const int factor : {2, 4, 8}) {
      for (const int level : {3, 19}) {
        team::ShareEncoder encoder(
            fine ? team::ShareEncoding::Uint8Zstd : team::ShareEncoding::Levels11Zstd, level);
        const team::TeamShare s = encoder.encode(maps[0], factor, senderOf(kRobots[0], 1.0));
        const std::size_t cells = std::size_t{s.width} * s.height;
        std::printf("%-10s %6d %6d %6zu %8zu %8zu %8.1fx %9.0f\n", fine ? "uint8" : "levels11",
                    factor, level, cells, s.payload.size(), s.wireSize(),
                    static_cast<double>(cells) / static_cast<double>(s.payload.size()),
                    2.0 * static_cast<double>(s.wireSize()));
      }
    }
  }
  // At the defaults, for each robot's map.
  team::ShareEncoder encoder(team::ShareEncoding::Levels11Zstd, defaults.shareZstdLevel);
  std::printf("\nDefaults (factor %d, 11 levels, zstd %d, %.0f Hz, budget %.0f B/s):\n",
              defaults.shareDownsamplingFactor, defaults.shareZstdLevel, defaults.shareRate,
              defaults.bandwidthBudget);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const team::TeamShare s =
        encoder.encode(maps[i], defaults.shareDownsamplingFactor, senderOf(kRobots[i], 1.0));
    team::BandwidthController bandwidth(team::BandwidthSettings::from(defaults), carpet());
    bandwidth.recordSent(0.0, defaults.shareDownsamplingFactor, s.wireSize());
    const team::SharePlan plan = bandwidth.plan();
    std::printf(
        "  robot %u: payload %zu B, sample %zu B, %.0f B/s at %.1f Hz (%.2f %% of 1 Mbit/s); "
        "%.0fx smaller than the raw 1-octet grid, %.0fx than the 5 cm float map; plan: factor "
        "%d at %.2f Hz\n",
        kRobots[i].id, s.payload.size(), s.wireSize(),
        defaults.shareRate * static_cast<double>(s.wireSize()), defaults.shareRate,
        100.0 * defaults.shareRate * static_cast<double>(s.wireSize()) / 125000.0,
        static_cast<double>(std::size_t{s.width} * s.height) /
            static_cast<double>(s.payload.size()),
        static_cast<double>(floatMap) / static_cast<double>(s.payload.size()), plan.factor,
        plan.rate);
  }

  // Accuracy against ground truth: robot 1 alone and fused with robots 2 and 3.
  std::vector<Disc> world = team::testing::realisticObstacles();
  for (const Robot& r : kRobots) {
    if (r.id != 1) {
      world.push_back({r.position, 0.2});  // robot 1 does not see itself
    }
  }
  const std::vector<std::uint8_t> truth = team::testing::truth(carpet(), world);
  std::printf(
      "\nAccuracy of robot 1's OccupancyGridMap (class right / cells; ground truth = "
      "cell centre inside an obstacle):\n");
  for (const double fraction : {0.5, 1.0}) {
    for (const int factor : {2, 4, 8}) {
      team::FusionSettings settings = settingsOf(1);
      settings.evidenceFraction = fraction;
      team::TeamFusion fusion(settings, carpet());
      grid::DynamicMapObjectList list;
      for (std::size_t i = 1; i < maps.size(); ++i) {
        team::ShareEncoder e;
        fusion.receive(e.encode(maps[i], factor, senderOf(kRobots[i], 1.0)), 1.1, list);
      }
      fusion.refresh(1.1, list);
      grid::OccupancyGridMap own(carpet());
      own.copyValuesFrom(maps[0]);
      grid::OccupancyGridMap fused(carpet());
      fused.copyValuesFrom(maps[0]);
      list.drawInto(fused);
      const std::vector<std::uint8_t> seenByOwn = team::testing::knownCells(own);
      std::vector<std::uint8_t> seenByAny(seenByOwn.size(), 0);
      std::vector<std::uint8_t> seenByOthersOnly(seenByOwn.size(), 0);
      std::size_t nOwn = 0;
      std::size_t nAny = 0;
      std::size_t nOthers = 0;
      for (std::size_t c = 0; c < seenByAny.size(); ++c) {
        for (const auto& m : maps) {
          if (m.cells()[c].isFree() || m.cells()[c].isOccupied()) {
            seenByAny[c] = 1;
          }
        }
        seenByOthersOnly[c] = seenByAny[c] != 0 && seenByOwn[c] == 0 ? 1 : 0;
        nOwn += seenByOwn[c];
        nAny += seenByAny[c];
        nOthers += seenByOthersOnly[c];
      }
      std::printf(
          "  factor %d, evidence fraction %.1f: own cells (%zu): alone %.4f, fused %.4f | "
          "cells only teammates see (%zu): alone %.4f, fused %.4f | all seen cells (%zu): "
          "alone %.4f, fused %.4f\n",
          factor, fraction, nOwn, team::testing::accuracy(own, truth, seenByOwn),
          team::testing::accuracy(fused, truth, seenByOwn), nOthers,
          team::testing::accuracy(own, truth, seenByOthersOnly),
          team::testing::accuracy(fused, truth, seenByOthersOnly), nAny,
          team::testing::accuracy(own, truth, seenByAny),
          team::testing::accuracy(fused, truth, seenByAny));
    }
  }
  std::printf("\n");
  std::fflush(stdout);
}

team::DecodeContext context(double now) {
  team::DecodeContext c;
  c.team = 1;
  c.robot = 1;
  c.now = now;
  c.maxAge = 3.0;
  c.receiver = &carpet();
  return c;
}

// Down-sampling, quantisation and zstd of robot 2's map at the defaults.
void BM_Encode(benchmark::State& state) {
  team::ShareEncoder encoder(team::ShareEncoding::Levels11Zstd, static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const team::TeamShare s = encoder.encode(robotMaps()[1], 4, senderOf(kRobots[1], 1.0));
    bytes = s.wireSize();
    benchmark::DoNotOptimize(s.payload.data());
  }
  state.counters["bytes_per_share"] = static_cast<double>(bytes);
}
BENCHMARK(BM_Encode)->ArgName("zstd_level")->Arg(3)->Arg(19)->Unit(benchmark::kMicrosecond);

// Every check, zstd decompression and de-quantisation of one share.
void BM_Decode(benchmark::State& state) {
  team::ShareEncoder encoder;
  const team::TeamShare s = encoder.encode(robotMaps()[1], 4, senderOf(kRobots[1], 1.0));
  team::ShareDecoder decoder;
  const team::DecodeContext c = context(1.1);
  for (auto _ : state) {
    team::DecodeResult r = decoder.decode(s, c);
    benchmark::DoNotOptimize(r.share);
  }
}
BENCHMARK(BM_Decode)->Unit(benchmark::kMicrosecond);

// A received share end to end: decode, up-sample to 5 cm, upsert into the DynamicMapObjectList.
void BM_DecodeAndFuse(benchmark::State& state) {
  team::ShareEncoder encoder;
  team::TeamShare s = encoder.encode(robotMaps()[1], 4, senderOf(kRobots[1], 1.0));
  team::TeamFusion fusion(settingsOf(1), carpet());
  grid::DynamicMapObjectList list;
  double t = 1.0;
  for (auto _ : state) {
    t += 1e-6;  // each share newer than the last, so none is refused as out of order
    s.sourceTime = t;
    const team::FusionResult r = fusion.receive(s, t, list);
    benchmark::DoNotOptimize(r.reason);
  }
}
BENCHMARK(BM_DecodeAndFuse)->Unit(benchmark::kMicrosecond);

// The per-frame cost of a fused share: the team evidence added in log-odds to the
// OccupancyGridMap (drawInto of the list holding it and the teammate's pose).
void BM_DrawShareIntoOccupancyMap(benchmark::State& state) {
  team::ShareEncoder encoder;
  const team::TeamShare s = encoder.encode(robotMaps()[1], 4, senderOf(kRobots[1], 1.0));
  team::TeamFusion fusion(settingsOf(1), carpet());
  grid::DynamicMapObjectList list;
  fusion.receive(s, 1.1, list);
  grid::OccupancyGridMap base(carpet());
  base.copyValuesFrom(robotMaps()[0]);
  grid::OccupancyGridMap map(base);
  int merged = 0;
  for (auto _ : state) {
    state.PauseTiming();
    map = base;
    state.ResumeTiming();
    merged = list.drawInto(map);
    benchmark::ClobberMemory();
  }
  state.counters["cells_merged"] = merged;
}
BENCHMARK(BM_DrawShareIntoOccupancyMap)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  report();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
