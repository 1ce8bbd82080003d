// RoboCup KidSize soccer field of thesis 2.2, table 2.1: field, goals, goal areas, penalty marks,
// centre circle, border strip, poles; and the carpet that the grid maps cover (6.1.1).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "grid/frames.hpp"
#include "grid/grid_map.hpp"

namespace grid {

// The ball of the 2010 KidSize rules, an orange hockey ball of about 8 cm. The one statement of
// its size: the mapping's ball object, the gaze's and the simulated world's ball derive from it.
inline constexpr double kBallDiameter = 0.08;  // m

// Table 2.1 in metres (the thesis gives centimetres). Pole and goal-post radii are not in the
// table: 0.1 m poles are the KidSize landmark poles of 2010 (20 cm diameter), 0.05 m posts.
struct FieldDimensions {
  double fieldLength = 6.0;           // A
  double fieldWidth = 4.0;            // B
  double goalDepth = 0.5;             // C "goal length": depth of the goal behind the goal line
  double goalWidth = 1.5;             // D
  double goalAreaLength = 0.6;        // E
  double goalAreaWidth = 3.0;         // F
  double penaltyMarkDistance = 1.8;   // G, from the goal line
  double centreCircleDiameter = 1.2;  // I
  double borderStripWidth = 0.7;      // J
  double poleDistanceToField = 0.4;   // K, from the touch line
  double poleRadius = 0.1;
  double goalPostRadius = 0.05;
  double lineWidth = 0.05;
};

// Kinds of static objects of the field.
enum class LandmarkKind { Pole, PenaltyMark, KickOffPoint };

struct Landmark {
  LandmarkKind kind;
  std::string name;
  Eigen::Vector2d position;  // world frame
};

// A goal as a rectangle: the box between the posts and the back of the net (world frame).
struct GoalBox {
  std::string name;
  Eigen::Vector2d centre;
  Eigen::Vector2d size;  // x: depth, y: width
  Eigen::Vector2d leftPost;
  Eigen::Vector2d rightPost;
};

class FieldGeometry {
 public:
  explicit FieldGeometry(const FieldDimensions& dimensions = {});

  const FieldDimensions& dimensions() const { return dims_; }
  // Field plus border strip on every side (7.4 m × 5.4 m by default).
  Eigen::Vector2d carpetSize() const;
  // World coordinates of the carpet corner that is the map origin C_m.
  Eigen::Vector2d carpetOrigin() const;
  // The grid geometry covering the carpet at `resolution` metres per cell.
  GridMapBase carpetGrid(double resolution) const;

  bool insideField(const Eigen::Vector2d& world) const;
  bool insideCarpet(const Eigen::Vector2d& world) const;

  // Two poles at the centre line, K beyond each touch line.
  std::vector<Landmark> poles() const;
  // Line crossings used as landmarks: both penalty marks and the kick-off point.
  std::vector<Landmark> lineCrossings() const;
  std::vector<Landmark> landmarks() const;
  // Own goal (x < 0) first, then the opponent goal.
  std::vector<GoalBox> goals() const;

 private:
  FieldDimensions dims_;
};

}  // namespace grid
