// One robot of the simulated world mapped by the deployed MappingStage (6.1, 6.2; alone, no
// team) and, under the same percepts, by the sector model of 4.2: the pair that chapter 7's
// validity (7.2) and accuracy (7.3) experiments compare, with the ground-truth measures they use.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/map_audit.hpp"
#include "grid/obstacle_map_modeling.hpp"
#include "grid/sector_model.hpp"
#include "pipeline/mapping_stage.hpp"
#include "world/scenario.hpp"
#include "world/world.hpp"

namespace eval {

// The sector model gets the robot's true motion as odometry: its best case (4.2), so that its
// errors are its own discretisation's.
class MappedRobot {
 public:
  // `seed` 0: the scenario's.
  MappedRobot(const world::Scenario& scenario, const std::string& robotName, std::uint64_t seed = 0,
              const grid::MappingParameters& mapping = grid::MappingParameters{});

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  const grid::ObstacleMapModeling& modeling() const { return stage_.modeling(); }
  pipeline::MappingStage& stage() { return stage_; }
  // Table 6.1, live (as gridgaze-param changes it).
  grid::ParameterTable& parameterTable() { return *stage_.parameterTables().front(); }
  // The OccupancyGridMap composed from the current state (6.2).
  const grid::OccupancyGridMap& occupancyMap() { return stage_.composeOccupancyMap(); }
  grid::SectorModel& sectors() { return sectors_; }
  std::size_t robot() const { return robot_; }
  const world::RobotFrame& frame() const { return world_.frame(robot_); }
  int outliersInjected() const { return outliersInjected_; }
  // The sensor model's refusals of true base points over the frames so far (map_audit.hpp).
  const FilterAudit& filterAudit() const { return filters_; }
  const grid::FrameResult& lastResult() const { return last_; }

  // One camera frame: world step, then both models.
  void step();

  // Signed distance (m) from a world point to the nearest obstacle of the truth other than the
  // mapping robot itself; `nearest` gets that object's id.
  double distanceToObstacles(const Eigen::Vector2d& p, int* nearest = nullptr) const;
  // Throws std::runtime_error when there is no object of that name.
  const world::WorldObject& object(const std::string& name) const;

  // Sector representatives (the obstacle coordinates the sector model gives its users, 4.2) in
  // world coordinates, placed with the true robot pose: the sector model is robot centric.
  std::vector<Eigen::Vector2d> sectorPointsInWorld() const;

 private:
  world::World world_;
  std::size_t robot_;
  pipeline::MappingStage stage_;
  grid::SectorModel sectors_;
  grid::FrameResult last_;
  bool havePose_ = false;
  Eigen::Isometry2d lastTruth_ = Eigen::Isometry2d::Identity();
  int outliersInjected_ = 0;
  FilterAudit filters_;
};

// A smooth pan sweep about `centre` (rad) of amplitude `amplitude` and period `period` (s), as a
// gaze control scanning a region would command it.
void sweepHead(MappedRobot& r, double centre, double amplitude, double period, double tilt);

// A phantom: an occupied cell (p > 0.55) or sector representative farther than kPhantomDistance
// (or kStrictPhantomDistance, map_audit.hpp) from every obstacle of the truth (7.2: "no phantom
// obstacle should be provided in the model").
MapCheck checkGrid(const MappedRobot& r, const grid::OccupancyGridMap& map);
int sectorPhantoms(const MappedRobot& r, double distance = kPhantomDistance);
// Occupied cells of the map whose centre lies within 0.1 m of a footprint: the object is "in
// the map".
int occupiedCellsOn(const grid::OccupancyGridMap& map, const world::Footprint& footprint);

}  // namespace eval
