// Entropy map generation plus gaze choice per frame (7.1, table 7.3: 9.9 ms mean on the DD2010's
// Atom) on a realistic mid-game map at 5 cm (148 × 108 cells), default parameters: the whole
// ActiveGazeControl::update — object entropy, the map pass with particles, FOVE for every
// candidate, the choice. The robot turns and walks a little every frame and the head follows the
// target at once, so that search space, particles and candidates change as in a game and a new
// target is chosen every target-dwell-time (about 4 a second, each leaving an inhibition mark).
// Run: cmake --build build --target gaze_bench && taskset -c 1 build/bin/gaze_bench
// (min/median/max microseconds per frame are reported as counters; wall clock, so a max on a
// shared machine includes preemption). x_plain_pass: the frame's median as a multiple of one plain
// streaming LUT pass over the same grid timed after each frame (issue 22: ≤ 10 for a frame,
// ≤ 3 for BM_EntropyMapPass).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "gaze/active_gaze_control.hpp"
#include "grid/entropy.hpp"
#include "grid/field_geometry.hpp"
#include "grid/map_object.hpp"
#include "test_maps.hpp"

namespace {

double median(std::vector<double>& micros) {
  std::sort(micros.begin(), micros.end());
  return micros[micros.size() / 2];
}

void report(benchmark::State& state, std::vector<double>& micros) {
  std::sort(micros.begin(), micros.end());
  state.counters["min_us"] = micros.front();
  state.counters["median_us"] = micros[micros.size() / 2];
  state.counters["max_us"] = micros.back();
}

// The yardstick of issue 22: one plain streaming pass of the ObstacleGridMap through the entropy
// LUT (read the cell's p, write H(p)), the least an entropy map pass must do. Timed after every
// frame in the same process, so that "pass / plain" holds however fast the machine is today.
class PlainLutPass {
 public:
  explicit PlainLutPass(const grid::ObstacleGridMap& map) : map_(map), out_(map.cellCount()) {}
  double timeMicros() {
    const grid::EntropyLookupTable& lut = grid::EntropyLookupTable::instance();
    const auto start = std::chrono::steady_clock::now();
    const auto cells = map_.cells();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      out_[i] = lut(cells[i].getValue());
    }
    benchmark::DoNotOptimize(out_.data());
    benchmark::ClobberMemory();
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::micro>(stop - start).count();
  }

 private:
  const grid::ObstacleGridMap& map_;
  std::vector<float> out_;
};

// Median of the plain pass and the frame's median as a multiple of it.
void reportPlain(benchmark::State& state, double frameMedian, std::vector<double>& plain) {
  const double p = median(plain);
  state.counters["plain_lut_pass_us"] = p;
  state.counters["x_plain_pass"] = frameMedian / p;
}

void run(benchmark::State& state, bool lookupTable, bool fove, int particles,
         double dwell = gaze::GazeParameters{}.targetDwellTime,
         double block = gaze::GazeParameters{}.particleBlockSize) {
  const grid::ObstacleGridMap map = gaze::test::realisticMap();
  const grid::FieldGeometry field;
  const grid::StaticMapObjectList statics(field);
  grid::DynamicMapObjectList dynamics;
  auto estimator = std::make_shared<const grid::MapObjectEntropyEstimatorGaussian>();
  grid::MapObjectModel mate;
  mate.position = Eigen::Vector2d(-1.5, 1.0);
  mate.size = Eigen::Vector2d(0.4, 0.4);
  mate.confidence = 0.6;
  dynamics.add(grid::makeGuid(grid::MapObjectKind::Teammate, 2),
               {grid::MapObjectKind::Teammate, "mate", mate, nullptr, estimator});
  const grid::CameraModel camera;
  gaze::GazeParameters params;
  params.entropyLookupTable = lookupTable;
  params.useFove = fove;
  params.numberOfParticles = particles;
  params.targetDwellTime = dwell;
  params.particleBlockSize = block;
  gaze::ActiveGazeControl control(map, camera, params);
  gaze::GazeInput in;
  in.obstacles = &map;
  in.staticObjects = &statics;
  in.dynamicObjects = &dynamics;
  in.robot.localizationReliability = 0.7;  // landmark entropy on
  in.ball.position = Eigen::Vector2d(1.2, -0.5);
  in.ball.validity = 0.6;  // ball entropy on
  std::vector<double> micros;
  micros.reserve(1 << 16);
  PlainLutPass plainPass(map);
  std::vector<double> plain;
  plain.reserve(1 << 16);
  int frame = 0;
  for (auto _ : state) {
    in.time = frame / 30.0;
    in.robot.pose = grid::Pose2{0.3 * std::sin(0.01 * frame), 0.2 * std::cos(0.013 * frame),
                                0.8 * std::sin(0.02 * frame)};
    in.head.pan = control.decision().target.angles.pan;  // the head follows at once
    in.head.tilt = frame == 0 ? 0.45 : control.decision().target.angles.tilt;
    const auto start = std::chrono::steady_clock::now();
    const gaze::GazeDecision& d = control.update(in);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(d.target.world);
    micros.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    plain.push_back(plainPass.timeMicros());
    ++frame;
  }
  report(state, micros);
  reportPlain(state, state.counters["median_us"], plain);
  state.counters["inhibition_marks"] = static_cast<double>(control.inhibition().marks().size());
  state.counters["candidates"] = static_cast<double>(control.decision().candidates.size());
}

void BM_GazeFrame(benchmark::State& state) {
  run(state, true, true, 10);
}
// A new target in every frame (and so a new inhibition mark: 32 live, the buffer's capacity).
void BM_GazeFrameChoiceEveryFrame(benchmark::State& state) {
  run(state, true, true, 10, 0.0);
}
// Every cell offered to the particles (particle-block-size 0), as the thesis does.
void BM_GazeFrameEveryCell(benchmark::State& state) {
  run(state, true, true, 10, gaze::GazeParameters{}.targetDwellTime, 0.0);
}
void BM_GazeFrameExactEntropy(benchmark::State& state) {
  run(state, false, true, 10);
}
void BM_GazeFrameWithoutFove(benchmark::State& state) {
  run(state, true, false, 10);
}
void BM_GazeFrame30Particles(benchmark::State& state) {
  run(state, true, true, 30);
}

// The map pass alone (6.3.1 + 6.3.3, no objects, no FOVE).
void BM_EntropyMapPass(benchmark::State& state) {
  const grid::ObstacleGridMap map = gaze::test::realisticMap();
  gaze::EntropyGridMap entropy(map);
  gaze::EntropySources sources;
  sources.obstacles = &map;
  gaze::EntropyMapOptions options;
  options.addDynamicModel = false;
  options.addStaticModel = false;
  // β_cost 2.5 rad, wider than cost-max-pan-angle: the limits of the figures measured so far.
  const gaze::SearchSpace space(gaze::SearchLimits{4.0, 2.6, 3.5, 2.5}, grid::Pose2{0.1, 0.2, 0.3},
                                Eigen::Vector2d(1.0, 0.3));
  std::vector<double> micros;
  micros.reserve(1 << 16);
  PlainLutPass plainPass(map);
  std::vector<double> plain;
  plain.reserve(1 << 16);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    entropy.build(sources, options, space, gaze::ParticleOptions{});
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(entropy.particles().particles().data());
    micros.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    plain.push_back(plainPass.timeMicros());
  }
  report(state, micros);
  reportPlain(state, state.counters["median_us"], plain);
}

}  // namespace

BENCHMARK(BM_GazeFrame)->MinTime(2.0);
BENCHMARK(BM_GazeFrameChoiceEveryFrame)->MinTime(1.0);
BENCHMARK(BM_GazeFrameEveryCell)->MinTime(1.0);
BENCHMARK(BM_GazeFrameExactEntropy)->MinTime(1.0);
BENCHMARK(BM_GazeFrameWithoutFove)->MinTime(1.0);
BENCHMARK(BM_GazeFrame30Particles)->MinTime(1.0);
BENCHMARK(BM_EntropyMapPass)->MinTime(1.0);
BENCHMARK_MAIN();
