// Scenario tests of the mapping pipeline on the simulated world (issue 3) against its ground
// truth: validity (7.2, figure 7.2) and accuracy (7.3, table 7.4) of the occupancy grid map
// against the sector model of 4.2 under the same percepts; moving obstacles, shading, falls.
#include "world/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "eval/mapped_robot.hpp"
#include "eval/mapping_experiments.hpp"
#include "grid/map_rendering.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "grid/sector_model.hpp"
#include "world/world.hpp"

namespace {

using grid::FrameStatus;

const std::filesystem::path kScenarios = GRIDGAZE_SCENARIO_DIR;
constexpr double kPi = std::numbers::pi;

// The bounds of these thesis scenarios were derived for the world's idealised camera (the
// errors the mapper's sensor model assumes, 6.1.6); the realistic camera of issue 15 (the
// world's default) adds sway, mounting error, misses and false points they do not allow for.
world::Scenario idealisedCamera(world::Scenario s) {
  s.parameters.camera = world::CameraParameters::idealised();
  return s;
}

// Where pictures of the runs go (for a human to look at; the tests check numbers).
std::filesystem::path pictureDir() {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "gridgaze-mapping-scenarios";
  std::filesystem::create_directories(dir);
  return dir;
}

// The robot mapped by both models, the head sweep and the ground-truth measures are the
// evaluation's (services/eval, issue 8), so that these tests and gridgaze-eval measure alike.
using eval::MappedRobot;
using eval::occupiedCellsOn;

void writeFigure(const MappedRobot& r, const std::string& name) {
  grid::writeImage(grid::renderFigure67(r.modeling(), grid::FigureOverlay{}, 3),
                   (pictureDir() / name).string());
}

// --- 7.2: three poles and a box -------------------------------------------------------------

TEST(MappingScenario, Figure7_2ThreePolesAndABoxWithoutPhantoms) {
  world::Scenario scenario = idealisedCamera(world::loadScenario(kScenarios / "figure-7.2.yaml"));
  ASSERT_GT(scenario.parameters.obstaclePerceptor.outlierRate, 0.0);  // outliers switched on
  // The objects span bearings from −45° to +25°: the head sweeps over them (60° image) at up to
  // 1.9 rad/s (±0.45 rad in 1.5 s), as a search sweep does; fast pans are what smears percepts
  // (4.2: "Position deviation caused by fast camera head movements"). 10 s, the first 3 s
  // learning, grid samples every 500 ms as in 7.3 (eval::runValidity).
  eval::ValidityOptions options;
  options.figurePath = (pictureDir() / "figure-7.2.png").string();
  const eval::ValidityResult v = eval::runValidity(scenario, options);
  for (const char* name : {"pole-1", "pole-2", "pole-3", "box-1"}) {
    std::cout << "[ figure 7.2 ] " << name << ": " << v.objectCells.at(name) << " occupied cells\n";
    EXPECT_GE(v.objectCells.at(name), 2) << name;
  }
  std::cout << "[ figure 7.2 ] after 10 s: " << v.gridOccupied << " occupied cells, "
            << v.gridPhantoms << " phantoms (> 0.3 m from every obstacle); grid samples with "
            << "phantoms " << v.gridPhantomSamples << "/" << v.samples
            << "; sector model frames with phantoms " << v.sectorPhantomFrames << "/" << v.frames
            << "; outliers injected " << v.outliersInjected << "; refused by the filter "
            << v.outliersFiltered << "\n";
  EXPECT_GT(v.outliersInjected, 0);
  EXPECT_EQ(v.gridPhantoms, 0);
  EXPECT_EQ(v.gridPhantomSamples, 0);
  EXPECT_GT(v.sectorPhantomFrames, 0);
}

// --- 7.3: accuracy for the three placements of table 7.4 ------------------------------------

// Table 7.4 experiment `number` (eval::runAccuracy): the robot stands, the head sweeps
// ±0.35 rad about the pole (a gaze control keeping it in view), 20 s; every 500 ms the error of
// every occupied cell and every sector representative whose nearest obstacle is the pole:
// distance to the pole's centre minus its radius (7.3). The bound is the camera model's (see
// services/eval/src/mapping_experiments.cpp).
eval::AccuracyResult accuracyExperiment(int number) {
  const world::Scenario scenario = idealisedCamera(world::loadScenario(
      kScenarios / ("table-7.4-experiment-" + std::to_string(number) + ".yaml")));
  eval::AccuracyOptions options;
  options.figurePath =
      (pictureDir() / ("table-7.4-experiment-" + std::to_string(number) + ".png")).string();
  const eval::AccuracyResult a = eval::runAccuracy(scenario, options);
  std::cout << "[ table 7.4 ] experiment " << number << " (pole at " << 1000.0 * a.relative.x()
            << ", " << 1000.0 * a.relative.y() << " mm): occupied cells: σ about the truth "
            << 1000.0 * a.occupied.rms() << " mm, about their mean " << 1000.0 * a.occupied.sigma()
            << " mm (mean " << 1000.0 * a.occupied.mean() << " mm, " << a.occupied.n
            << " cell samples); sector model: σ about the truth " << 1000.0 * a.sector.rms()
            << " mm, about the mean " << 1000.0 * a.sector.sigma() << " mm (mean "
            << 1000.0 * a.sector.mean() << " mm, " << a.sector.n << " samples); bound "
            << 1000.0 * a.bound << " mm\n";
  return a;
}

// Thesis table 7.5 for comparison (σ in occupied state): 33.0, 50.69, 192.55 mm; sector model
// 227.92, 227.2, 383.0 mm.
void expectAccurate(const eval::AccuracyResult& a) {
  EXPECT_GT(a.occupied.n, 40);  // the pole is in the map in most samples
  EXPECT_GT(a.sector.n, 20);
  EXPECT_LT(a.occupied.rms(), a.bound);
  EXPECT_LT(a.occupied.sigma(), a.bound);
}

TEST(MappingScenario, Table7_4AccuracyExperiment1) {
  const eval::AccuracyResult a = accuracyExperiment(1);
  expectAccurate(a);
  EXPECT_LT(a.occupied.rms(), a.sector.rms());
}

TEST(MappingScenario, Table7_4AccuracyExperiment2) {
  const eval::AccuracyResult a = accuracyExperiment(2);
  expectAccurate(a);
  EXPECT_LT(a.occupied.rms(), a.sector.rms());
}

// Here the pole lies 1.3° from the centre of its 10° sector, so the sector model's
// representative happens to be good; only the bound is checked.
TEST(MappingScenario, Table7_4AccuracyExperiment3) {
  expectAccurate(accuracyExperiment(3));
}

// --- Moving obstacles, shading, falls ---------------------------------------------------------

world::RobotSpec standingRobot(const std::string& name, int team, int id, double x, double y,
                               double theta, double tilt = 0.35) {
  world::RobotSpec r;
  r.name = name;
  r.team = team;
  r.id = id;
  r.placement.position = Eigen::Vector2d(x, y);
  r.placement.heading = theta;
  r.head = {0.0, tilt};
  return r;
}

TEST(MappingScenario, AMovingObstacleLeavesNoTrailAfterMaxAge) {
  // robot-1 stands at (−2, 0); an opponent walks a 1.6 m × 2.4 m rectangle about (0, 0). 30 s.
  world::Scenario scenario;
  scenario.name = "moving-obstacle";
  scenario.ball.placement.position = Eigen::Vector2d(-3.3, -2.4);
  scenario.robots.push_back(standingRobot("robot-1", 1, 1, -2.0, 0.0, 0.0));
  world::RobotSpec walker = standingRobot("walker", 2, 1, 0.8, 0.0, kPi / 2.0);
  walker.perceive = false;
  walker.motion.type = world::MotionType::RectangleAroundBall;
  walker.motion.centre = Eigen::Vector2d(0.0, 0.0);
  walker.motion.rectangleSize = Eigen::Vector2d(1.6, 2.4);
  scenario.robots.push_back(walker);
  world::validateScenario(scenario);

  for (const bool aging : {true, false}) {
    MappedRobot r(scenario, "robot-1");
    // The head watches the left half of the rectangle for 10 s, then looks to the right: what
    // the walker left on the left is out of view from then on and goes only by aging.
    r.parameterTable().set("do-aging", aging);
    const double maxAge = r.modeling().parameters().maxAge;
    const std::size_t walkerIndex = *r.world().findRobot("walker");
    const int walkerObject = r.world().robot(walkerIndex).object;
    const double walkerRadius = r.world().robot(walkerIndex).radius;
    std::vector<std::pair<double, Eigen::Vector2d>> track;  // time, walker centre
    int trailCells = 0;
    int phantomCells = 0;
    int mappedChecks = 0;
    int checks = 0;
    const int frames = static_cast<int>(30.0 / r.world().stepDuration());
    for (int i = 0; i < frames; ++i) {
      r.world().setGazeCommand(
          r.robot(), world::GazeCommand::headAngles(r.world().time() < 10.0 ? 0.5 : -0.9, 0.35));
      r.step();
      const double now = r.world().time();
      track.emplace_back(
          now, r.world().objects()[static_cast<std::size_t>(walkerObject)].footprint.centre);
      if (now < maxAge + 1.0 || i % 15 != 0) {
        continue;
      }
      // A trail cell: occupied, on ground the walker covered (within 0.1 m of its footprint)
      // longer than max-age (plus a frame) ago, and more than 0.3 m from where it has been since
      // and from every standing object. Occupied cells that the walker never came near are
      // phantoms (figure 7.2's concern), counted apart.
      ++checks;
      const grid::ObstacleGridMap& map = r.modeling().obstacleMap();
      const double recent = maxAge + r.world().stepDuration();
      bool walkerMapped = false;
      for (int y = 0; y < map.sizeY(); ++y) {
        for (int x = 0; x < map.sizeX(); ++x) {
          if (!map.cell(x, y).isOccupied()) {
            continue;
          }
          const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
          double nearestStatic = std::numeric_limits<double>::infinity();
          for (const world::WorldObject& o : r.world().objects()) {
            if (o.obstacle && o.id != walkerObject && o.id != r.world().robot(r.robot()).object) {
              nearestStatic = std::min(nearestStatic, o.footprint.contact(w).distance);
            }
          }
          double nearestRecent = std::numeric_limits<double>::infinity();
          double nearestOld = std::numeric_limits<double>::infinity();
          for (const auto& [t, centre] : track) {
            const double d = (w - centre).norm() - walkerRadius;
            double& nearest = now - t <= recent ? nearestRecent : nearestOld;
            nearest = std::min(nearest, d);
          }
          walkerMapped = walkerMapped || (w - track.back().second).norm() - walkerRadius < 0.1;
          if (std::min(nearestStatic, nearestRecent) > 0.3) {
            if (nearestOld <= 0.1) {
              ++trailCells;
            } else {
              ++phantomCells;
            }
          }
        }
      }
      mappedChecks += walkerMapped ? 1 : 0;
    }
    std::cout << "[ moving obstacle ] do-aging " << aging << ": " << trailCells
              << " trail cells older than max-age in " << checks << " checks (and " << phantomCells
              << " phantom cells); walker mapped in " << mappedChecks << "\n";
    EXPECT_GT(mappedChecks, checks / 4) << "the walker must be in the map while in view";
    if (aging) {
      EXPECT_EQ(trailCells, 0);
    } else {
      EXPECT_GT(trailCells, 0) << "without aging the test must see the trail";
    }
  }
}

TEST(MappingScenario, NothingIsMappedInTheShadowOfAnObstacle) {
  // A tall box (0.6 m > the camera's 0.5 m) 1.2 m ahead and a pole 2.6 m ahead right behind it
  // (the situation of figure 6.7's invisible pylon).
  world::Scenario scenario;
  scenario.parameters.camera = world::CameraParameters::idealised();
  scenario.name = "shading";
  scenario.ball.placement.position = Eigen::Vector2d(-3.3, -2.4);
  scenario.robots.push_back(standingRobot("robot-1", 1, 1, -2.0, 0.0, 0.0, 0.3));
  world::ObjectSpec box;
  box.kind = world::ObjectKind::Box;
  box.name = "box";
  box.placement.position = Eigen::Vector2d(-0.8, 0.0);
  box.size = Eigen::Vector2d(0.3, 0.6);
  box.height = 0.6;
  world::ObjectSpec pole;
  pole.kind = world::ObjectKind::Pole;
  pole.name = "hidden-pole";
  pole.placement.position = Eigen::Vector2d(0.6, 0.0);
  pole.radius = 0.05;
  pole.height = 0.6;
  scenario.objects = {box, pole};
  // A well-localized robot: the map is drawn with the pose estimate, the shadow is measured
  // with the truth, and a heading error of 0.09 rad (the default at the start, reliability 0.8)
  // would turn the one against the other by more than a cell at 2 m.
  scenario.parameters.localization.initialReliability = 1.0;
  scenario.parameters.localization.minPositionStdDev = 0.002;
  scenario.parameters.localization.maxPositionStdDev = 0.002;
  scenario.parameters.localization.minHeadingStdDev = 0.001;
  scenario.parameters.localization.maxHeadingStdDev = 0.001;
  world::validateScenario(scenario);

  MappedRobot r(scenario, "robot-1");
  for (int i = 0; i < static_cast<int>(5.0 / r.world().stepDuration()); ++i) {
    r.step();
  }
  writeFigure(r, "shading.png");
  const grid::ObstacleGridMap& map = r.modeling().obstacleMap();
  const world::Footprint& boxPrint = r.object("box").footprint;
  const world::Footprint& polePrint = r.object("hidden-pole").footprint;
  const Eigen::Vector2d eye = r.frame().truth.pose.position();
  EXPECT_GE(occupiedCellsOn(r.occupancyMap(), boxPrint), 4);
  EXPECT_EQ(occupiedCellsOn(r.occupancyMap(), polePrint), 0);
  // Deep shadow: cells beyond the box whose line of sight passes at least one cell deep
  // through it; none may have been updated.
  int deep = 0;
  int updated = 0;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
      if ((w - eye).norm() > 3.0 || boxPrint.contact(w).distance < 0.1) {
        continue;
      }
      bool deepInside = false;
      for (int k = 1; k < 100 && !deepInside; ++k) {
        deepInside = boxPrint.contact(eye + (w - eye) * (k / 100.0)).distance < -0.05;
      }
      if (!deepInside) {
        continue;
      }
      ++deep;
      updated += map.cell(x, y).getUpdateIndex() != grid::kNeverUpdated ? 1 : 0;
    }
  }
  std::cout << "[ shading ] " << deep << " cells in the deep shadow, " << updated
            << " of them updated\n";
  EXPECT_GT(deep, 50);
  EXPECT_EQ(updated, 0);
}

TEST(MappingScenario, NothingIsWrittenWhileFallenAndAgingGoesOn) {
  world::Scenario scenario = world::loadScenario(kScenarios / "table-7.4-experiment-1.yaml");
  scenario.robots.front().failures.fallTimes = {3.0};
  scenario.robots.front().failures.fallDuration = 4.0;
  MappedRobot r(scenario, "robot-1");
  const world::Footprint pole = r.object("pole").footprint;
  int fallenFrames = 0;
  int updatedAfter = 0;
  double poleBeforeFall = 0.0;
  double poleAtEndOfFall = 0.0;
  const auto poleMaximum = [&] {
    double best = 0.0;
    const grid::ObstacleGridMap& map = r.modeling().obstacleMap();
    for (int y = 0; y < map.sizeY(); ++y) {
      for (int x = 0; x < map.sizeX(); ++x) {
        if (pole.contact(map.cellCentreToWorld({x, y})).distance < 0.1) {
          best = std::max(best, static_cast<double>(map.cell(x, y).getValue()));
        }
      }
    }
    return best;
  };
  bool wasFallen = false;
  for (int i = 0; i < static_cast<int>(10.0 / r.world().stepDuration()); ++i) {
    r.step();
    const grid::FrameResult& result = r.lastResult();
    const bool fallen = r.frame().state.fallen || !r.frame().perceived;
    if (fallen) {
      if (!wasFallen) {
        poleBeforeFall = poleMaximum();
      }
      ++fallenFrames;
      EXPECT_EQ(result.status, FrameStatus::Suspended);
      int written = 0;
      for (const grid::CountGridCell& c : r.modeling().obstacleMap().cells()) {
        written += c.getUpdateIndex() == result.updateIndex ? 1 : 0;
      }
      EXPECT_EQ(written, 0) << "frame " << i;
      EXPECT_TRUE(result.aged);
      poleAtEndOfFall = poleMaximum();
    } else if (wasFallen || fallenFrames > 0) {
      updatedAfter += result.status == FrameStatus::Updated ? 1 : 0;
    }
    wasFallen = fallen;
  }
  std::cout << "[ fallen ] " << fallenFrames << " frames lying; pole p " << poleBeforeFall
            << " before, " << poleAtEndOfFall << " at the end of the fall\n";
  EXPECT_GT(fallenFrames, 60);
  EXPECT_GT(poleBeforeFall, 0.9);
  EXPECT_LT(poleAtEndOfFall, poleBeforeFall - 0.2);  // aged while lying
  EXPECT_GT(updatedAfter, 30);                       // mapping resumed after standing up
}

}  // namespace
