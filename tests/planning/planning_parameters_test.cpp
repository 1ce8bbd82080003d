// Planning parameters (issue 19): config/planning.yaml holds every key with its documented
// default, lengths convert once at load (mm → m), a bad key, value or planner name is refused
// with its reason and leaves the parameters unchanged.
#include "grid/planning_parameters.hpp"

#include <gtest/gtest.h>

#include <set>

#include "grid/yaml_parameters.hpp"

namespace grid {
namespace {

const std::string kConfigFile = std::string(GRIDGAZE_CONFIG_DIR) + "/planning.yaml";

PlanningParameters allChanged() {
  PlanningParameters p;
  p.planner = PlanningParameters::Planner::PotentialField;
  p.robotRadius += 0.01;
  p.inflationMargin += 0.01;
  p.proximityCost += 1.0;
  p.unknownCost += 1.0;
  p.replanMargin += 0.1;
  p.goalTolerance += 0.01;
  p.repulsiveGain += 0.01;
  p.repulsiveRange += 0.01;
  return p;
}

TEST(PlanningParameters, ShippedFileHoldsEveryKeyAtItsDefault) {
  PlanningParameters loaded = allChanged();
  loadPlanningParameterFile(loaded, kConfigFile);
  const PlanningParameters d;
  EXPECT_EQ(loaded.planner, d.planner);
  EXPECT_DOUBLE_EQ(loaded.robotRadius, d.robotRadius);
  EXPECT_DOUBLE_EQ(loaded.inflationMargin, d.inflationMargin);
  EXPECT_DOUBLE_EQ(loaded.proximityCost, d.proximityCost);
  EXPECT_DOUBLE_EQ(loaded.unknownCost, d.unknownCost);
  EXPECT_DOUBLE_EQ(loaded.replanMargin, d.replanMargin);
  EXPECT_DOUBLE_EQ(loaded.goalTolerance, d.goalTolerance);
  EXPECT_DOUBLE_EQ(loaded.repulsiveGain, d.repulsiveGain);
  EXPECT_DOUBLE_EQ(loaded.repulsiveRange, d.repulsiveRange);
  // The table has exactly the numeric keys (8); with `planner`, nine keys in the file.
  PlanningParameters p;
  EXPECT_EQ(planningParameterTable(p).names().size(), 8U);
}

TEST(PlanningParameters, LengthsAreGivenInMillimetres) {
  PlanningParameters p;
  loadPlanningParameterText(p, "planning: {robot-radius: 250, planner: potential-field}");
  EXPECT_DOUBLE_EQ(p.robotRadius, 0.25);
  EXPECT_EQ(p.planner, PlanningParameters::Planner::PotentialField);
}

TEST(PlanningParameters, RefusesABadFileWholeWithEveryReason) {
  PlanningParameters p;
  try {
    loadPlanningParameterText(
        p, "planning: {planner: dijkstra, unknown-cost: 0.5, robot-radius: 300}");
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    ASSERT_EQ(e.problems().size(), 2U) << e.what();
    EXPECT_NE(std::string(e.what()).find("astar or potential-field"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unknown-cost"), std::string::npos);
  }
  const PlanningParameters d;
  EXPECT_DOUBLE_EQ(p.robotRadius, d.robotRadius);  // the good key was not applied either
  EXPECT_THROW(loadPlanningParameterText(p, "mapping: {}"), ParameterError);
  EXPECT_THROW(loadPlanningParameterText(p, "planning: {no-such-key: 1}"), ParameterError);
  EXPECT_EQ(plannerName(PlanningParameters::Planner::AStar), "astar");
  EXPECT_EQ(plannerFromName("potential-field"), PlanningParameters::Planner::PotentialField);
}

}  // namespace
}  // namespace grid
