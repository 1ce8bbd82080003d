#include "grid/field_geometry.hpp"

#include <cmath>

namespace grid {

FieldGeometry::FieldGeometry(const FieldDimensions& dimensions) : dims_(dimensions) {}

Eigen::Vector2d FieldGeometry::carpetSize() const {
  return {dims_.fieldLength + 2.0 * dims_.borderStripWidth,
          dims_.fieldWidth + 2.0 * dims_.borderStripWidth};
}

Eigen::Vector2d FieldGeometry::carpetOrigin() const {
  return -0.5 * carpetSize();
}

GridMapBase FieldGeometry::carpetGrid(double resolution) const {
  return GridMapBase::covering(carpetOrigin(), carpetSize(), resolution);
}

bool FieldGeometry::insideField(const Eigen::Vector2d& world) const {
  return std::abs(world.x()) <= 0.5 * dims_.fieldLength &&
         std::abs(world.y()) <= 0.5 * dims_.fieldWidth;
}

bool FieldGeometry::insideCarpet(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d half = 0.5 * carpetSize();
  return std::abs(world.x()) <= half.x() && std::abs(world.y()) <= half.y();
}

std::vector<Landmark> FieldGeometry::poles() const {
  const double y = 0.5 * dims_.fieldWidth + dims_.poleDistanceToField;
  return {{LandmarkKind::Pole, "pole-left", {0.0, y}},
          {LandmarkKind::Pole, "pole-right", {0.0, -y}}};
}

std::vector<Landmark> FieldGeometry::lineCrossings() const {
  const double x = 0.5 * dims_.fieldLength - dims_.penaltyMarkDistance;
  return {{LandmarkKind::PenaltyMark, "penalty-mark-own", {-x, 0.0}},
          {LandmarkKind::KickOffPoint, "kick-off-point", {0.0, 0.0}},
          {LandmarkKind::PenaltyMark, "penalty-mark-opponent", {x, 0.0}}};
}

std::vector<Landmark> FieldGeometry::landmarks() const {
  std::vector<Landmark> all = poles();
  const std::vector<Landmark> crossings = lineCrossings();
  all.insert(all.end(), crossings.begin(), crossings.end());
  return all;
}

std::vector<GoalBox> FieldGeometry::goals() const {
  const double lineX = 0.5 * dims_.fieldLength;
  const double halfWidth = 0.5 * dims_.goalWidth;
  const double centreX = lineX + 0.5 * dims_.goalDepth;
  return {{"goal-own",
           {-centreX, 0.0},
           {dims_.goalDepth, dims_.goalWidth},
           {-lineX, -halfWidth},
           {-lineX, halfWidth}},
          {"goal-opponent",
           {centreX, 0.0},
           {dims_.goalDepth, dims_.goalWidth},
           {lineX, halfWidth},
           {lineX, -halfWidth}}};
}

}  // namespace grid
