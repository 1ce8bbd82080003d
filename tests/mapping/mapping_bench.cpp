// Per-frame cost of the mapping pipeline (issue 4; the thesis' table 7.3 gives 3.8 ms mean for
// the occupancy grid map on a 1.6 GHz Atom): ObstacleGridMap update through the camera sensor
// model plus aging, OccupancyGridMap composition, and both, at the default 5 cm on the carpet
// (148 × 108 cells) with 60 scanlines per frame. Each benchmark reports the min/median/max of
// the single frames it timed as counters (µs). Reported, never asserted.
// Run: build/bin/mapping_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "grid/camera_model.hpp"
#include "grid/field_geometry.hpp"
#include "grid/obstacle_map_modeling.hpp"

namespace {

constexpr int kScanlines = 60;
constexpr double kFrameTime = 1.0 / 30.0;

// A standing robot at (−1.5, 0.3) sweeping its head (±0.6 rad in 4 s) over five poles of 10 cm
// radius: percepts as a scanline perceptor would give them (first pole hit along each scanline's
// ground line, else free up to the upper image edge).
struct Scene {
  grid::Pose2 pose{-1.5, 0.3, 0.1};
  std::vector<Eigen::Vector2d> poles{{-0.3, 0.8}, {0.2, -0.2}, {0.9, 0.9}, {0.4, -1.0}, {1.4, 0.1}};
  double radius = 0.1;
};

std::optional<double> firstHit(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d f = a - centre;
  const double qa = d.squaredNorm();
  const double qb = 2.0 * f.dot(d);
  const double qc = f.squaredNorm() - radius * radius;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (qa <= 0.0 || disc < 0.0) {
    return std::nullopt;
  }
  const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
  if (t < 0.0 || t > 1.0) {
    return std::nullopt;
  }
  return t;
}

std::vector<grid::CameraFrame> makeFrames(const Scene& scene, int count) {
  const grid::CameraModel camera;
  const Eigen::Isometry2d robotTworld = scene.pose.transform().inverse();
  std::vector<grid::CameraFrame> frames;
  for (int k = 0; k < count; ++k) {
    const double t = k * kFrameTime;
    grid::CameraFrame f;
    f.time = t;
    f.head.pan = 0.6 * std::sin(2.0 * std::numbers::pi * t / 4.0);
    f.head.tilt = 0.4;
    f.head.panVelocity =
        0.6 * 2.0 * std::numbers::pi / 4.0 * std::cos(2.0 * std::numbers::pi * t / 4.0);
    f.head.panStdDev = 0.005 + 0.03 * std::abs(f.head.panVelocity);
    f.head.tiltStdDev = 0.0045;
    const grid::PanTilt head{f.head.pan, f.head.tilt};
    f.fieldOfView = camera.fieldOfView(head);
    for (int i = 0; i < kScanlines; ++i) {
      const double u = -1.0 + (2.0 * i + 1.0) / kScanlines;
      grid::ScanlinePercept p;
      p.start = camera.groundPointClipped(head, u, -1.0);
      const Eigen::Vector2d top = camera.groundPointClipped(head, u, 1.0);
      double best = 2.0;
      for (const Eigen::Vector2d& pole : scene.poles) {
        if (const auto hit = firstHit(p.start, top, robotTworld * pole, scene.radius)) {
          best = std::min(best, *hit);
        }
      }
      p.kind = best <= 1.0 ? grid::PerceptClass::Obstacle : grid::PerceptClass::Free;
      p.point = best <= 1.0 ? Eigen::Vector2d(p.start + best * (top - p.start)) : top;
      f.scanlines.push_back(p);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

// Percentiles of the single frames a benchmark timed, as counters in µs.
void report(benchmark::State& state, std::vector<double>& microseconds) {
  if (microseconds.empty()) {
    return;
  }
  std::sort(microseconds.begin(), microseconds.end());
  state.counters["min_us"] = microseconds.front();
  state.counters["median_us"] = microseconds[microseconds.size() / 2];
  state.counters["max_us"] = microseconds.back();
}

// Teammates and the ball in the DynamicMapObjectList, as in a game.
void addModels(grid::ObstacleMapModeling& m, double time) {
  m.updateTeammate(2, grid::Pose2{-2.5, -1.0, 0.0}, time, 0.8);
  m.updateTeammate(3, grid::Pose2{1.0, 1.5, 0.0}, time, 0.6);
  m.updateBall(
      grid::BallModel{time, {0.5, 0.5}, {0.0, 0.0}, Eigen::Matrix2d::Identity() * 0.01, 0.9});
}

// `prepare` (untimed: copying the next frame's input) then `body` (timed) per iteration.
template <class Prepare, class Body>
void timedFrames(benchmark::State& state, Prepare&& prepare, Body&& body) {
  std::vector<double> times;
  times.reserve(1 << 16);
  for (auto _ : state) {
    state.PauseTiming();
    prepare();
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    body();
    const auto stop = std::chrono::steady_clock::now();
    if (times.size() < times.capacity()) {
      times.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
  }
  report(state, times);
}

// The ObstacleGridMap part: camera sensor model (60 scanlines) and aging of all cells.
void BM_ObstacleGridMapUpdate(benchmark::State& state) {
  const Scene scene;
  const std::vector<grid::CameraFrame> frames = makeFrames(scene, 120);
  grid::MappingParameters parameters;
  parameters.generateOccupancyMap = false;
  grid::ObstacleMapModeling m(grid::FieldGeometry{}, grid::CameraModel{}, parameters);
  grid::RobotState robot;
  robot.pose = scene.pose;
  robot.localizationReliability = 0.9;
  std::size_t k = 0;
  double time = 0.0;
  grid::CameraFrame frame;
  timedFrames(
      state,
      [&] {
        frame = frames[k++ % frames.size()];
        time += kFrameTime;
        frame.time = time;
        robot.time = time;
      },
      [&] { benchmark::DoNotOptimize(m.update(frame, robot)); });
  state.counters["cells_updated"] =
      static_cast<double>(m.counters().sensor.cellsFree + m.counters().sensor.cellsOccupied) /
      static_cast<double>(std::max<std::uint64_t>(m.counters().updated, 1));
}
BENCHMARK(BM_ObstacleGridMapUpdate);

// The OccupancyGridMap part: copy of the ObstacleGridMap, DynamicMapObjectList by Bayes,
// StaticMapObjectList written over it.
void BM_OccupancyGridMapComposition(benchmark::State& state) {
  const Scene scene;
  const std::vector<grid::CameraFrame> frames = makeFrames(scene, 120);
  grid::ObstacleMapModeling m;
  grid::RobotState robot;
  robot.pose = scene.pose;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    robot.time = frames[k].time;
    m.update(frames[k], robot);
  }
  addModels(m, robot.time);
  timedFrames(
      state, [] {}, [&] { m.composeOccupancyMap(); });
  benchmark::DoNotOptimize(m.occupancyMap().cells().data());
}
BENCHMARK(BM_OccupancyGridMapComposition);

// Both, as ObstacleMapModeling::update runs them per camera frame: the target is
// ≤ 0.15 ms median here.
void BM_FrameUpdateAndComposition(benchmark::State& state) {
  const Scene scene;
  const std::vector<grid::CameraFrame> frames = makeFrames(scene, 120);
  grid::ObstacleMapModeling m;
  grid::RobotState robot;
  robot.pose = scene.pose;
  robot.localizationReliability = 0.9;
  std::size_t k = 0;
  double time = 0.0;
  grid::CameraFrame frame;
  timedFrames(
      state,
      [&] {
        frame = frames[k++ % frames.size()];
        time += kFrameTime;
        frame.time = time;
        robot.time = time;
        addModels(m, time);
      },
      [&] { benchmark::DoNotOptimize(m.update(frame, robot)); });
}
BENCHMARK(BM_FrameUpdateAndComposition);

}  // namespace

BENCHMARK_MAIN();
