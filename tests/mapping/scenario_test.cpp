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

#include "grid/map_rendering.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "grid/sector_model.hpp"
#include "world/world.hpp"

namespace {

using grid::CellIndex;
using grid::FrameStatus;
using grid::ObstacleMapModeling;
using grid::SectorModel;

const std::filesystem::path kScenarios = GRIDGAZE_SCENARIO_DIR;
constexpr double kPi = std::numbers::pi;

// Where pictures of the runs go (for a human to look at; the tests check numbers).
std::filesystem::path pictureDir() {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "gridgaze-mapping-scenarios";
  std::filesystem::create_directories(dir);
  return dir;
}

// One robot of a world, mapped by ObstacleMapModeling and, under the same percepts, by the
// sector model (odometry from the true motion: its best case, 4.2).
class MappedRobot {
 public:
  MappedRobot(const world::Scenario& scenario, const std::string& robotName)
      : world_(scenario),
        robot_(*world_.findRobot(robotName)),
        modeling_(world_.field(), world_.camera()) {}

  world::World& world() { return world_; }
  ObstacleMapModeling& modeling() { return modeling_; }
  SectorModel& sectors() { return sectors_; }
  std::size_t robot() const { return robot_; }
  const world::RobotFrame& frame() const { return world_.frame(robot_); }
  int outliersInjected() const { return outliersInjected_; }
  const grid::FrameResult& lastResult() const { return last_; }

  // One camera frame: world step, then both models.
  void step() {
    world_.step();
    const world::RobotFrame& f = world_.frame(robot_);
    last_ = f.perceived ? modeling_.update(f.camera, f.state) : modeling_.update(f.state);
    const Eigen::Isometry2d truth = f.truth.pose.transform();
    const Eigen::Isometry2d odometry =
        havePose_ ? Eigen::Isometry2d(truth.inverse() * lastTruth_) : Eigen::Isometry2d::Identity();
    const double dt = havePose_ ? world_.stepDuration() : 0.0;
    if (f.perceived) {
      sectors_.update(f.camera, odometry, dt);
    } else {
      sectors_.update(odometry, dt);
    }
    lastTruth_ = truth;
    havePose_ = true;
    for (const world::ScanlineTruth& s : f.truth.scanlines) {
      outliersInjected_ += s.outlier ? 1 : 0;
    }
  }

  // Signed distance (m) from a world point to the nearest obstacle of the truth other than the
  // mapping robot itself; `nearest` gets that object's id.
  double distanceToObstacles(const Eigen::Vector2d& p, int* nearest = nullptr) const {
    const int self = world_.robot(robot_).object;
    double best = std::numeric_limits<double>::infinity();
    for (const world::WorldObject& o : world_.objects()) {
      if (!o.obstacle || o.id == self) {
        continue;
      }
      const double d = o.footprint.contact(p).distance;
      if (d < best) {
        best = d;
        if (nearest != nullptr) {
          *nearest = o.id;
        }
      }
    }
    return best;
  }

  const world::WorldObject& object(const std::string& name) const {
    for (const world::WorldObject& o : world_.objects()) {
      if (o.name == name) {
        return o;
      }
    }
    throw std::runtime_error("no object " + name);
  }

  // Sector representatives (the obstacle coordinates the sector model gives its users, 4.2) in
  // world coordinates, placed with the true robot pose: the sector model is robot centric, its
  // errors are its own.
  std::vector<Eigen::Vector2d> sectorPointsInWorld() const {
    std::vector<Eigen::Vector2d> points;
    const Eigen::Isometry2d t = frame().truth.pose.transform();
    for (const Eigen::Vector2d& p : sectors_.obstacleCoordinates()) {
      points.push_back(t * p);
    }
    return points;
  }

  void writeFigure(const std::string& name) const {
    grid::writeImage(grid::renderFigure67(modeling_, grid::FigureOverlay{}, 3),
                     (pictureDir() / name).string());
  }

 private:
  world::World world_;
  std::size_t robot_;
  ObstacleMapModeling modeling_;
  SectorModel sectors_;
  grid::FrameResult last_;
  bool havePose_ = false;
  Eigen::Isometry2d lastTruth_ = Eigen::Isometry2d::Identity();
  int outliersInjected_ = 0;
};

// A smooth pan sweep about `centre` (rad) of amplitude `amplitude` and period `period` (s),
// as a gaze control scanning a region would command it.
void sweepHead(MappedRobot& r, double centre, double amplitude, double period, double tilt) {
  const double t = r.world().time();
  r.world().setGazeCommand(
      r.robot(),
      world::GazeCommand::headAngles(centre + amplitude * std::sin(2.0 * kPi * t / period), tilt));
}

struct GridCheck {
  int occupied = 0;
  int phantoms = 0;  // occupied cells farther than 0.3 m from every obstacle
};

GridCheck checkGrid(const MappedRobot& r, const grid::OccupancyGridMap& map) {
  GridCheck c;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      if (!map.cell(x, y).isOccupied()) {
        continue;
      }
      ++c.occupied;
      if (r.distanceToObstacles(map.cellCentreToWorld({x, y})) > 0.3) {
        ++c.phantoms;
      }
    }
  }
  return c;
}

int sectorPhantoms(const MappedRobot& r) {
  int n = 0;
  for (const Eigen::Vector2d& p : r.sectorPointsInWorld()) {
    n += r.distanceToObstacles(p) > 0.3 ? 1 : 0;
  }
  return n;
}

// Occupied cells (p > 0.55) of the OccupancyGridMap whose centre lies within 0.1 m of a
// footprint: the object is "in the map".
int occupiedCellsOn(const grid::OccupancyGridMap& map, const world::Footprint& footprint) {
  int n = 0;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      if (map.cell(x, y).isOccupied() &&
          footprint.contact(map.cellCentreToWorld({x, y})).distance <= 0.1) {
        ++n;
      }
    }
  }
  return n;
}

// --- 7.2: three poles and a box -------------------------------------------------------------

TEST(MappingScenario, Figure7_2ThreePolesAndABoxWithoutPhantoms) {
  world::Scenario scenario = world::loadScenario(kScenarios / "figure-7.2.yaml");
  ASSERT_GT(scenario.parameters.obstaclePerceptor.outlierRate, 0.0);  // outliers switched on
  MappedRobot r(scenario, "robot-1");
  // The objects span bearings from −45° to +25°: the head sweeps over them (60° image) at up to
  // 1.9 rad/s (±0.45 rad in 1.5 s), as a search sweep does; fast pans are what smears percepts
  // (4.2: "Position deviation caused by fast camera head movements").
  int gridPhantomSamples = 0;
  int samples = 0;
  int sectorPhantomFrames = 0;
  int frames = 0;
  const int total = static_cast<int>(10.0 / r.world().stepDuration());
  for (int i = 0; i < total; ++i) {
    sweepHead(r, -0.25, 0.45, 1.5, 0.4);
    r.step();
    if (r.world().time() < 3.0) {
      continue;  // the first two sweeps: both models are still learning
    }
    ++frames;
    sectorPhantomFrames += sectorPhantoms(r) > 0 ? 1 : 0;
    if (i % 15 == 0) {  // every 500 ms as in 7.3
      ++samples;
      gridPhantomSamples += checkGrid(r, r.modeling().occupancyMap()).phantoms > 0 ? 1 : 0;
    }
  }
  r.writeFigure("figure-7.2.png");
  const grid::OccupancyGridMap& map = r.modeling().occupancyMap();
  for (const char* name : {"pole-1", "pole-2", "pole-3", "box-1"}) {
    const int n = occupiedCellsOn(map, r.object(name).footprint);
    std::cout << "[ figure 7.2 ] " << name << ": " << n << " occupied cells\n";
    EXPECT_GE(n, 2) << name;
  }
  const GridCheck g = checkGrid(r, map);
  const grid::SensorUpdateStats& sensor = r.modeling().counters().sensor;
  std::cout << "[ figure 7.2 ] after 10 s: " << g.occupied << " occupied cells, " << g.phantoms
            << " phantoms (> 0.3 m from every obstacle); grid samples with phantoms "
            << gridPhantomSamples << "/" << samples << "; sector model frames with phantoms "
            << sectorPhantomFrames << "/" << frames << "; outliers injected "
            << r.outliersInjected() << "; refused by the filter " << sensor.outliersFiltered
            << ", hidden " << sensor.hidden << ", too uncertain " << sensor.uncertain << "\n";
  EXPECT_GT(r.outliersInjected(), 0);
  EXPECT_EQ(g.phantoms, 0);
  EXPECT_EQ(gridPhantomSamples, 0);
  EXPECT_GT(sectorPhantomFrames, 0);
}

// --- 7.3: accuracy for the three placements of table 7.4 ------------------------------------

struct Spread {
  int n = 0;
  double sum = 0.0;
  double sumSquares = 0.0;
  void add(double e) {
    ++n;
    sum += e;
    sumSquares += e * e;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
  // Standard deviation about the mean.
  double sigma() const {
    return n > 1 ? std::sqrt(std::max(0.0, sumSquares / n - mean() * mean())) : 0.0;
  }
  // Deviation about the truth (error 0): what 7.3's "standard deviation σ of all recorded
  // errors" measures when the errors are distances to the real obstacle; it includes a bias
  // such as the sector model's (its representative sits in the sector's centre direction).
  double rms() const { return n > 0 ? std::sqrt(sumSquares / n) : 0.0; }
};

struct Accuracy {
  Spread grid;    // occupied cells
  Spread sector;  // sector representatives
  double bound = 0.0;
};

// Table 7.4 experiment `number`: the robot stands, the head sweeps ±0.35 rad about the pole
// (a gaze control keeping it in view), 20 s; every 500 ms the error of every occupied cell and
// every sector representative whose nearest obstacle is the pole: distance to the pole's centre
// minus its radius (7.3).
Accuracy accuracyExperiment(int number) {
  const world::Scenario scenario = world::loadScenario(
      kScenarios / ("table-7.4-experiment-" + std::to_string(number) + ".yaml"));
  MappedRobot r(scenario, "robot-1");
  const world::WorldObject& pole = r.object("pole");
  const Eigen::Vector2d centre = pole.footprint.centre;
  const double radius = pole.footprint.radius;
  const grid::Pose2 start = scenario.robots.front().placement.position
                                ? grid::Pose2{scenario.robots.front().placement.position->x(),
                                              scenario.robots.front().placement.position->y(),
                                              scenario.robots.front().placement.heading}
                                : grid::Pose2{};
  const Eigen::Vector2d relative = centre - start.position();
  const double bearing = std::atan2(relative.y(), relative.x()) - start.theta;
  const double tilt = std::atan2(world::WorldParameters{}.camera.height, relative.norm());
  Accuracy a;
  // The bound. An occupied cell's centre lies within the drawn part of some percept's Gaussian:
  // at most sqrt(2 ln(1/min-occupied-count)) = 1.79 σ_radial from a base point (peak 1 for a
  // head at rest, σ₁σ₂ < σ_ref²), and a base point lies on the pole's surface; the cell centre
  // adds at most half a cell diagonal (35 mm). σ_radial is the camera model's for the world's
  // tilt deviation (servo plus base-point detection, head_measurement.hpp), at least
  // min-std-dev. Every error is within this, so their deviation is too.
  const grid::MappingParameters mapping;
  const double tiltStdDev = std::hypot(scenario.parameters.headNoise.tiltStdDev,
                                       scenario.parameters.obstaclePerceptor.basePointStdDev);
  const double sigmaRadial =
      std::max(mapping.minStdDev, r.world().camera().groundStdDev(relative, 0.0, tiltStdDev).x());
  a.bound =
      std::sqrt(2.0 * std::log(mapping.occupiedCount / mapping.minOccupiedCount)) * sigmaRadial +
      0.5 * std::sqrt(2.0) * mapping.resolution;
  const int frames = static_cast<int>(20.0 / r.world().stepDuration());
  for (int i = 0; i < frames; ++i) {
    sweepHead(r, bearing, 0.35, 3.0, tilt);
    r.step();
    if (r.world().time() < 2.0 || i % 15 != 0) {
      continue;
    }
    const grid::OccupancyGridMap& map = r.modeling().occupancyMap();
    for (int y = 0; y < map.sizeY(); ++y) {
      for (int x = 0; x < map.sizeX(); ++x) {
        if (!map.cell(x, y).isOccupied()) {
          continue;
        }
        const Eigen::Vector2d w = map.cellCentreToWorld({x, y});
        int nearest = -1;
        r.distanceToObstacles(w, &nearest);
        if (nearest == pole.id) {
          a.grid.add((w - centre).norm() - radius);
        }
      }
    }
    for (const Eigen::Vector2d& p : r.sectorPointsInWorld()) {
      int nearest = -1;
      r.distanceToObstacles(p, &nearest);
      if (nearest == pole.id) {
        a.sector.add((p - centre).norm() - radius);
      }
    }
  }
  r.writeFigure("table-7.4-experiment-" + std::to_string(number) + ".png");
  std::cout << "[ table 7.4 ] experiment " << number << " (pole at " << 1000.0 * relative.x()
            << ", " << 1000.0 * relative.y() << " mm): occupied cells: σ about the truth "
            << 1000.0 * a.grid.rms() << " mm, about their mean " << 1000.0 * a.grid.sigma()
            << " mm (mean " << 1000.0 * a.grid.mean() << " mm, " << a.grid.n
            << " cell samples); sector model: σ about the truth " << 1000.0 * a.sector.rms()
            << " mm, about the mean " << 1000.0 * a.sector.sigma() << " mm (mean "
            << 1000.0 * a.sector.mean() << " mm, " << a.sector.n << " samples); bound "
            << 1000.0 * a.bound << " mm\n";
  return a;
}

// Thesis table 7.5 for comparison (σ in occupied state): 33.0, 50.69, 192.55 mm; sector model
// 227.92, 227.2, 383.0 mm.
void expectAccurate(const Accuracy& a) {
  EXPECT_GT(a.grid.n, 40);  // the pole is in the map in most samples
  EXPECT_GT(a.sector.n, 20);
  EXPECT_LT(a.grid.rms(), a.bound);
  EXPECT_LT(a.grid.sigma(), a.bound);
}

TEST(MappingScenario, Table7_4AccuracyExperiment1) {
  const Accuracy a = accuracyExperiment(1);
  expectAccurate(a);
  EXPECT_LT(a.grid.rms(), a.sector.rms());
}

TEST(MappingScenario, Table7_4AccuracyExperiment2) {
  const Accuracy a = accuracyExperiment(2);
  expectAccurate(a);
  EXPECT_LT(a.grid.rms(), a.sector.rms());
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
    r.modeling().parameterTable().set("do-aging", aging);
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
  r.writeFigure("shading.png");
  const grid::ObstacleGridMap& map = r.modeling().obstacleMap();
  const world::Footprint& boxPrint = r.object("box").footprint;
  const world::Footprint& polePrint = r.object("hidden-pole").footprint;
  const Eigen::Vector2d eye = r.frame().truth.pose.position();
  EXPECT_GE(occupiedCellsOn(r.modeling().occupancyMap(), boxPrint), 4);
  EXPECT_EQ(occupiedCellsOn(r.modeling().occupancyMap(), polePrint), 0);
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
