// SectorModel (thesis 4.2, after [24]): the Darmstadt Dribblers' obstacle model that the grid
// maps replace, kept as the baseline of chapter 7's comparisons. The robot's surroundings are cut
// into sectors around the robot, each holding distance, confidence and a point (robot frame).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "grid/frames.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/percepts.hpp"

namespace grid {

// [24] is not available; what 4.2 leaves open is chosen here and named.
struct SectorModelParameters {
  // 36 sectors of 10°: six sectors across a 60° image, the coarseness 4.2 blames for
  // overestimated obstacles ("the shape of obstacles cannot be determined").
  int sectorCount = 36;
  // Confidence falls linearly from 1 to 0 in this time when the sector is out of view, the same
  // t_max as the grid's max-age so that both models forget equally fast.
  double maxAge = MappingParameters{}.maxAge;  // s
  // "Sectors within the field of view of the camera are aged five times faster".
  double inViewAgingFactor = 5.0;
  // Obstacle percepts farther than this are not entered (the grid's max-obstacle-distance).
  double maxDistance = MappingParameters{}.maxObstacleDistance;  // m

  // The sector model compared with a grid of these parameters: max-age and
  // max-obstacle-distance from them, the rest as default-constructed.
  static SectorModelParameters from(const MappingParameters& parameters);
};

struct Sector {
  // Distance to the nearest obstacle in the sector (m); infinity when unoccupied.
  double distance = std::numeric_limits<double>::infinity();
  // Trust in the sector's information, falling with the age of its percept, in [0, 1].
  double confidence = 0.0;
  // The percept that set the sector (robot frame), for the odometry transform of 4.2.
  Eigen::Vector2d point = Eigen::Vector2d::Zero();

  bool occupied() const { return confidence > 0.0; }
};

class SectorModel {
 public:
  explicit SectorModel(const SectorModelParameters& parameters = {});

  const SectorModelParameters& parameters() const { return params_; }

  // One iteration in 4.2's three phases:
  // 1. aging: confidence −= dt/maxAge, five times that for sectors whose point lies in the field
  //    of view (there is no free space, so an obstacle seen no more must vanish quickly); a
  //    sector reaching 0 is unoccupied;
  // 2. the odometry transform: every point is moved by `odometry` (robotNew_T_robotOld, the
  //    robot's motion since the last call) and re-sorted into the sector it now lies in, the
  //    nearer point winning;
  // 3. the update by the new obstacle percepts: a sector hit by obstacle percepts takes the
  //    nearest of them ("the space to the next obstacle") with confidence 1. Partial and free
  //    percepts say nothing here. No outlier filtering: that is the model's weakness (4.2).
  // Non-finite input is ignored.
  void update(const CameraFrame& frame, const Eigen::Isometry2d& odometry, double dt);
  // Without an image (phases 1 and 2 only, aged as out of view).
  void update(const Eigen::Isometry2d& odometry, double dt);

  std::span<const Sector> sectors() const { return sectors_; }
  int sectorOf(const Eigen::Vector2d& pointRobot) const;
  double sectorWidth() const;
  // Direction (rad, robot frame) of a sector's centre.
  double sectorCentre(int index) const;
  // The percepts the occupied sectors hold (robot frame), as kept for the odometry transform.
  std::vector<Eigen::Vector2d> obstaclePoints() const;
  // What the model tells its users: "a list of obstacle coordinates is generated from sector
  // model" for the potential-field path planner (4.2), one per occupied sector at its distance
  // in the direction of its centre (robot frame). These are the sectors' representatives of
  // 7.3, whose errors show the discretisation ("obstacle size getting overestimated").
  std::vector<Eigen::Vector2d> obstacleCoordinates() const;
  void reset();

 private:
  void process(const CameraFrame* frame, const Eigen::Isometry2d& odometry, double dt);

  SectorModelParameters params_;
  std::vector<Sector> sectors_;
  std::vector<Sector> scratch_;
};

// Whether a ground point (robot frame) lies in the projected field of view (convex polygon).
bool insideFieldOfView(const FieldOfView& fov, const Eigen::Vector2d& point);

}  // namespace grid
