// PlanningStage (issue 19, item 2): the goal from --plan-goal's text, the ball as goal only while
// valid enough, hysteresis counted (planned, kept), a refused plan reported with its reason and
// counted, live parameter changes reaching the planner.
#include "pipeline/planning_stage.hpp"

#include <gtest/gtest.h>

namespace pipeline {
namespace {

constexpr double kRes = 0.05;

// 40 × 40 free cells of 5 cm with mapTworld = identity: cell (x, y) centred at
// ((x + 0.5) · 0.05, (y + 0.5) · 0.05) m.
grid::OccupancyGridMap freeMap() {
  grid::OccupancyGridMap map(40, 40, kRes, Eigen::Isometry2d::Identity());
  for (grid::GridCellBase& c : map.cells()) {
    c.setValue(0.2F);
  }
  return map;
}

grid::RobotState robotAt(double x, double y) {
  grid::RobotState r;
  r.pose = {x, y, 0.0};
  return r;
}

grid::BallModel ballAt(double x, double y, double validity) {
  grid::BallModel b;
  b.position = {x, y};
  b.validity = validity;
  return b;
}

std::uint64_t statistic(const PlanningStage& stage, const std::string& name) {
  for (const Statistic& s : stage.statistics()) {
    if (s.name == name) {
      return s.value;
    }
  }
  ADD_FAILURE() << "no statistic " << name;
  return 0;
}

TEST(PlanGoal, ParsesBallOrAFieldPosition) {
  EXPECT_EQ(parsePlanGoal("ball")->kind, PlanGoal::Kind::Ball);
  const auto p = parsePlanGoal("1.5,-2");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, PlanGoal::Kind::Position);
  EXPECT_DOUBLE_EQ(p->position.x(), 1.5);
  EXPECT_DOUBLE_EQ(p->position.y(), -2.0);
  for (const char* bad : {"1.5", "x,y", "1,2,3", "1;2", "nan,1", ""}) {
    std::string error;
    EXPECT_FALSE(parsePlanGoal(bad, &error)) << bad;
    EXPECT_NE(error.find("expected 'ball' or 'x,y'"), std::string::npos) << bad;
  }
}

// Robot at (0.225, 0.225) m = cell (4, 4), ball at (1.725, 0.225) m = cell (34, 4): an open
// straight path of 30 cells = 1.5 m.
TEST(PlanningStage, PlansToTheBallWhileItIsValidAndKeepsThePath) {
  const grid::OccupancyGridMap map = freeMap();
  PlanningStage stage(PlanningStageParameters{});
  PlanningInputs in;
  in.robot = robotAt(0.225, 0.225);
  in.ball = ballAt(1.725, 0.225, 0.9);
  EXPECT_EQ(stage.step(in).path, nullptr);  // no map this step: no plan
  in.map = &map;
  const PlanningOutputs first = stage.step(in);
  ASSERT_NE(first.path, nullptr);
  EXPECT_EQ(first.path->status, grid::PlanStatus::Planned);
  EXPECT_NEAR(first.path->length, 1.5, 1e-9);
  EXPECT_EQ(stage.step(in).path->status, grid::PlanStatus::Kept);
  // A ball below min-ball-validity (0.3) is no goal: the stage says so (the robot stops).
  in.ball = ballAt(1.725, 0.225, 0.2);
  const PlanningOutputs lost = stage.step(in);
  ASSERT_NE(lost.path, nullptr);
  EXPECT_EQ(lost.path->status, grid::PlanStatus::NoGoal);
  EXPECT_TRUE(lost.path->waypoints.empty());
  EXPECT_EQ(statistic(stage, "plans"), 2U);
  EXPECT_EQ(statistic(stage, "plans_replaced"), 1U);
  EXPECT_EQ(statistic(stage, "plans_kept"), 1U);
  EXPECT_EQ(statistic(stage, "plans_failed"), 0U);
}

TEST(PlanningStage, RefusedPlanIsReportedWithItsReasonAndCounted) {
  grid::OccupancyGridMap map = freeMap();
  map.cell(30, 30).setValue(0.9F);
  PlanningStageParameters p;
  p.goal = *parsePlanGoal("1.525,1.525");  // cell (30, 30), the occupied one
  PlanningStage stage(p);
  PlanningInputs in;
  in.map = &map;
  in.robot = robotAt(0.225, 0.225);
  const PlanningOutputs out = stage.step(in);
  ASSERT_NE(out.path, nullptr);
  EXPECT_EQ(out.path->status, grid::PlanStatus::GoalBlocked);
  ASSERT_EQ(out.rejections.size(), 1U);
  EXPECT_EQ(out.rejections[0].reason, "plan_goal_blocked");
  EXPECT_NE(out.rejections[0].detail.find("goal (1.525, 1.525) m"), std::string::npos);
  EXPECT_EQ(statistic(stage, "plans_failed"), 1U);
  EXPECT_FLOAT_EQ(map.cell(30, 30).getValue(), 0.9F);  // the map is read only

  in.robot.pose.x = std::nan("");
  EXPECT_EQ(stage.step(in).rejections[0].reason, "plan_bad_input");
}

TEST(PlanningStage, LiveParameterChangeReachesThePlanner) {
  PlanningStage stage(
      loadPlanningStageParameters(std::string(GRIDGAZE_CONFIG_DIR) + "/planning.yaml"));
  EXPECT_DOUBLE_EQ(stage.planner().parameters().robotRadius, 0.2);
  EXPECT_FALSE(stage.parameterTable().set("robot-radius", 100.0));
  EXPECT_DOUBLE_EQ(stage.planner().parameters().robotRadius, 0.1);
  EXPECT_TRUE(stage.parameterTable().set("robot-radius", -1.0));  // refused with its reason
  EXPECT_DOUBLE_EQ(stage.planner().parameters().robotRadius, 0.1);
}

}  // namespace
}  // namespace pipeline
