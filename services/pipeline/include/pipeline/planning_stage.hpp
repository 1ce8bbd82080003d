// PlanningStage (issue 19, item 2; thesis 8): plans the robot's path on its OccupancyGridMap
// from its pose estimate to a goal (the ball, or a field position), without DDS. The mapper runs
// it each time it composes the OccupancyGridMap (occupancy-rate), on the map it just composed;
// the previous path is kept by the planner's hysteresis (grid::PathPlanner).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/maps.hpp"
#include "grid/parameter_table.hpp"
#include "grid/path_planner.hpp"
#include "grid/percepts.hpp"
#include "grid/planning_parameters.hpp"
#include "pipeline/stage_report.hpp"

namespace pipeline {

// Where the robot wants to go: to the ball (its newest model, while valid enough) or to a fixed
// field position (world coordinates, m).
struct PlanGoal {
  enum class Kind { Ball, Position };
  Kind kind = Kind::Ball;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};
// "ball" or "x,y" (m, world), as --plan-goal gives it; nothing with `error` set when the text is
// neither.
std::optional<PlanGoal> parsePlanGoal(const std::string& text, std::string* error = nullptr);

struct PlanningStageParameters {
  grid::PlanningParameters planning;  // config/planning.yaml, section "planning"
  PlanGoal goal;
  // A ball model below this validity is no goal (the robot does not walk to a ball it has lost;
  // the path is dropped). 0.3: the validity a ball keeps about 2 s after it was last seen at the
  // team ball's decay (team.yaml team-ball-validity-decay-time), when it may have rolled 1 m.
  double minBallValidity = 0.3;  // [0;1]
};

// Loads config/planning.yaml (all or nothing; grid::ParameterError names every bad key); an
// empty path keeps the defaults.
PlanningStageParameters loadPlanningStageParameters(const std::string& planningYaml);

struct PlanningInputs {
  const grid::OccupancyGridMap* map = nullptr;  // the map just composed; null: no plan now
  grid::RobotState robot;                       // the frame's pose estimate
  std::optional<grid::BallModel> ball;          // for PlanGoal::Kind::Ball
};

struct PlanningOutputs {
  // The plan of this step (its status says whether it holds a path; NoGoal without a goal,
  // e.g. the ball lost), or null when there was no map this step.
  const grid::PlannedPath* path = nullptr;
  std::span<const Rejection> rejections;
};

class PlanningStage {
 public:
  explicit PlanningStage(const PlanningStageParameters& parameters);

  PlanningOutputs step(const PlanningInputs& inputs);

  // Live parameters of config/planning.yaml's numeric keys; a change takes effect at the next
  // step and drops the previous path.
  grid::ParameterTable& parameterTable() { return table_; }
  const PlanningStageParameters& parameters() const { return params_; }
  const grid::PathPlanner& planner() const { return planner_; }
  // Counters for the service's status: plans, plans_kept, plans_replaced, plans_failed.
  std::vector<Statistic> statistics() const;

 private:
  PlanningStageParameters params_;
  grid::ParameterTable table_;
  grid::PathPlanner planner_;
  Rejections rejections_;
  grid::PlannedPath noGoal_;
  std::uint64_t plans_ = 0;
  std::uint64_t kept_ = 0;
  std::uint64_t replaced_ = 0;
  std::uint64_t failed_ = 0;
  bool hadGoal_ = false;
};

}  // namespace pipeline
