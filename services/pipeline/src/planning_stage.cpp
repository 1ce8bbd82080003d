#include "pipeline/planning_stage.hpp"

#include <cmath>
#include <sstream>

namespace pipeline {

std::optional<PlanGoal> parsePlanGoal(const std::string& text, std::string* error) {
  if (text == "ball") {
    return PlanGoal{};
  }
  std::istringstream in(text);
  double x = 0.0;
  double y = 0.0;
  char comma = 0;
  if (in >> x >> comma >> y && comma == ',' && (in >> std::ws).eof() && std::isfinite(x) &&
      std::isfinite(y)) {
    return PlanGoal{PlanGoal::Kind::Position, {x, y}};
  }
  if (error != nullptr) {
    *error = "plan goal '" + text + "': expected 'ball' or 'x,y' (field position in m)";
  }
  return std::nullopt;
}

PlanningStageParameters loadPlanningStageParameters(const std::string& planningYaml) {
  PlanningStageParameters p;
  if (!planningYaml.empty()) {
    grid::loadPlanningParameterFile(p.planning, planningYaml, "planning");
  }
  return p;
}

PlanningStage::PlanningStage(const PlanningStageParameters& parameters)
    : params_(parameters),
      table_(grid::planningParameterTable(params_.planning)),
      planner_(params_.planning) {
  // The table writes into params_.planning; the planner takes the change (and forgets its
  // path, which the old costs chose).
  table_.onChange([this](const std::string&) { planner_.setParameters(params_.planning); });
}

PlanningOutputs PlanningStage::step(const PlanningInputs& inputs) {
  rejections_.clear();
  PlanningOutputs out;
  if (inputs.map == nullptr) {
    return out;
  }
  std::optional<Eigen::Vector2d> goal;
  if (params_.goal.kind == PlanGoal::Kind::Position) {
    goal = params_.goal.position;
  } else if (inputs.ball && inputs.ball->validity >= params_.minBallValidity) {
    goal = inputs.ball->position;
  }
  if (!goal) {
    if (hadGoal_) {
      planner_.reset();  // the ball is lost: a path to where it was is no plan to keep
    }
    hadGoal_ = false;
    noGoal_.status = grid::PlanStatus::NoGoal;
    out.path = &noGoal_;
    return out;
  }
  hadGoal_ = true;
  if (inputs.robot.poseJumped) {
    planner_.reset();  // the old path was planned from a pose the robot never had
  }
  const grid::PlannedPath& path = planner_.plan(*inputs.map, inputs.robot.pose.position(), *goal);
  ++plans_;
  if (path.status == grid::PlanStatus::Kept) {
    ++kept_;
  } else if (path.status == grid::PlanStatus::Planned) {
    ++replaced_;
  } else if (!grid::hasPath(path.status)) {  // GoalReached has one
    ++failed_;
    std::string key = "plan_" + grid::planStatusName(path.status);
    for (char& c : key) {
      c = c == '-' ? '_' : c;
    }
    std::ostringstream detail;
    detail << "robot (" << inputs.robot.pose.x << ", " << inputs.robot.pose.y << ") m, goal ("
           << goal->x() << ", " << goal->y() << ") m";
    rejections_.add(key, detail.str());
  }
  out.path = &path;
  out.rejections = rejections_.list();
  return out;
}

std::vector<Statistic> PlanningStage::statistics() const {
  return {{"plans", plans_},
          {"plans_kept", kept_},
          {"plans_replaced", replaced_},
          {"plans_failed", failed_}};
}

}  // namespace pipeline
