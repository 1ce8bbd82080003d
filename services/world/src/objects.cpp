#include "world/objects.hpp"

namespace world {

std::string_view toString(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::Robot:
      return "robot";
    case ObjectKind::Pole:
      return "pole";
    case ObjectKind::Pylon:
      return "pylon";
    case ObjectKind::Box:
      return "box";
    case ObjectKind::GoalPost:
      return "goal-post";
    case ObjectKind::Goal:
      return "goal";
    case ObjectKind::FieldPole:
      return "field-pole";
  }
  return "unknown";
}

std::vector<WorldObject> fieldObjects(const grid::FieldGeometry& field,
                                      const FieldObjectParameters& parameters) {
  std::vector<WorldObject> objects;
  const grid::FieldDimensions& dims = field.dimensions();
  for (const grid::GoalBox& goal : field.goals()) {
    WorldObject left;
    left.name = goal.name + "-left-post";
    left.kind = ObjectKind::GoalPost;
    left.footprint = Footprint::circle(goal.leftPost, dims.goalPostRadius);
    left.height = parameters.goalHeight;
    objects.push_back(left);
    WorldObject right = left;
    right.name = goal.name + "-right-post";
    right.footprint = Footprint::circle(goal.rightPost, dims.goalPostRadius);
    objects.push_back(right);
    WorldObject box;
    box.name = goal.name;
    box.kind = ObjectKind::Goal;
    box.footprint = Footprint::rectangle(goal.centre, goal.size, 0.0);
    box.height = parameters.goalHeight;
    objects.push_back(box);
  }
  for (const grid::Landmark& pole : field.poles()) {
    WorldObject object;
    object.name = pole.name;
    object.kind = ObjectKind::FieldPole;
    object.footprint = Footprint::circle(pole.position, dims.poleRadius);
    object.height = parameters.poleHeight;
    objects.push_back(object);
  }
  return objects;
}

}  // namespace world
