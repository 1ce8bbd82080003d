#include "eval/mapped_robot.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "eval/world_pipeline.hpp"

namespace eval {

namespace {
world::World makeWorld(const world::Scenario& scenario, std::uint64_t seed) {
  return seed != 0 ? world::World(scenario, seed) : world::World(scenario);
}
}  // namespace

MappedRobot::MappedRobot(const world::Scenario& scenario, const std::string& robotName,
                         std::uint64_t seed, const grid::MappingParameters& mapping)
    : world_(makeWorld(scenario, seed)),
      robot_([&] {
        const std::optional<std::size_t> r = world_.findRobot(robotName);
        if (!r) {
          throw std::runtime_error("scenario " + scenario.name + " has no robot " + robotName);
        }
        return *r;
      }()),
      stage_(
          [&] {
            pipeline::MappingStageParameters p;
            p.mapping = mapping;
            p.shareWithTeam = false;
            return p;
          }(),
          {static_cast<std::uint16_t>(world_.robot(robot_).team),
           static_cast<std::uint16_t>(world_.robot(robot_).id)}) {}

void MappedRobot::step() {
  world_.step();
  const world::RobotFrame& f = world_.frame(robot_);
  last_ = stage_.step(mappingInputsOf(f)).frame;
  if (f.perceived && last_.status == grid::FrameStatus::Updated) {
    filters_.add(stage_.modeling().sensorModel().lastDecisions(), f.truth.scanlines);
  }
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

double MappedRobot::distanceToObstacles(const Eigen::Vector2d& p, int* nearest) const {
  return eval::distanceToObstacles(world_.objects(), world_.robot(robot_).object, p, nearest);
}

const world::WorldObject& MappedRobot::object(const std::string& name) const {
  for (const world::WorldObject& o : world_.objects()) {
    if (o.name == name) {
      return o;
    }
  }
  throw std::runtime_error("no object " + name);
}

std::vector<Eigen::Vector2d> MappedRobot::sectorPointsInWorld() const {
  std::vector<Eigen::Vector2d> points;
  const Eigen::Isometry2d t = frame().truth.pose.transform();
  for (const Eigen::Vector2d& p : sectors_.obstacleCoordinates()) {
    points.push_back(t * p);
  }
  return points;
}

void sweepHead(MappedRobot& r, double centre, double amplitude, double period, double tilt) {
  const double t = r.world().time();
  r.world().setGazeCommand(
      r.robot(), world::GazeCommand::headAngles(
                     centre + amplitude * std::sin(2.0 * std::numbers::pi * t / period), tilt));
}

MapCheck checkGrid(const MappedRobot& r, const grid::OccupancyGridMap& map) {
  return checkMap(map, r.world().objects(), r.world().robot(r.robot()).object);
}

int sectorPhantoms(const MappedRobot& r, double distance) {
  int n = 0;
  for (const Eigen::Vector2d& p : r.sectorPointsInWorld()) {
    n += r.distanceToObstacles(p) > distance ? 1 : 0;
  }
  return n;
}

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

}  // namespace eval
