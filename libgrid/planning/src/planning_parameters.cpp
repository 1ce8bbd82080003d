#include "grid/planning_parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <vector>

#include "grid/yaml_parameters.hpp"

namespace grid {

std::string plannerName(PlanningParameters::Planner planner) {
  return planner == PlanningParameters::Planner::AStar ? "astar" : "potential-field";
}

std::optional<PlanningParameters::Planner> plannerFromName(const std::string& name) {
  if (name == "astar") {
    return PlanningParameters::Planner::AStar;
  }
  if (name == "potential-field") {
    return PlanningParameters::Planner::PotentialField;
  }
  return std::nullopt;
}

ParameterTable planningParameterTable(PlanningParameters& p) {
  constexpr double kMm = 0.001;  // mm → m
  ParameterTable t;
  t.addNumber("robot-radius", &p.robotRadius, "mm", kMm, 0.0, 2000.0,
              "cells closer than this to an occupied cell are blocked");
  // A zero margin is allowed: no proximity cost (the division by it is skipped).
  t.addNumber("inflation-margin", &p.inflationMargin, "mm", kMm, 0.0, 5000.0,
              "distance beyond robot-radius over which the proximity cost falls to 0");
  t.addNumber("proximity-cost", &p.proximityCost, "-", 1.0, 0.0, 100.0,
              "extra cost per metre at the edge of a blocked region");
  // At least 1, the cost of a free cell: A*'s heuristic assumes no cell is cheaper than free.
  t.addNumber("unknown-cost", &p.unknownCost, "-", 1.0, 1.0, 100.0,
              "cost per metre of an unknown cell (free: 1)");
  t.addNumber("replan-margin", &p.replanMargin, "[0;1]", 1.0, 0.0, 1.0,
              "a new path replaces the previous one only when cheaper by this fraction");
  t.addNumber("goal-tolerance", &p.goalTolerance, "mm", kMm, 0.0, 5000.0,
              "goal movement that drops the previous path; arrival distance");
  t.addNumber("repulsive-gain", &p.repulsiveGain, "mm", kMm, 0.0, 100000.0,
              "potential-field repulsion at the blocked edge (metres of path)");
  // Not 0: the repulsion divides by it.
  t.addNumber("repulsive-range", &p.repulsiveRange, "mm", kMm, 1.0, 10000.0,
              "clearance beyond robot-radius where the repulsion ends");
  return t;
}

namespace {

void applyPlanning(PlanningParameters& parameters, const YAML::Node& root,
                   const std::string& section, const std::string& source) {
  YAML::Node mapping = root;
  std::string where = source;
  if (!section.empty()) {
    if (!root.IsMap() || !root[section]) {
      throw ParameterError({source + ": missing section '" + section + "'"});
    }
    mapping = root[section];
    where = source + " [" + section + "]";
  }
  if (!mapping.IsMap()) {
    throw ParameterError({where + ": expected a mapping of parameter names to values"});
  }
  // Work on a copy, so that a refused file leaves `parameters` as it was.
  PlanningParameters candidate = parameters;
  std::vector<std::string> problems;
  YAML::Node numeric(YAML::NodeType::Map);
  for (const auto& item : mapping) {
    if (item.first.IsScalar() && item.first.Scalar() == "planner") {
      const auto planner =
          item.second.IsScalar() ? plannerFromName(item.second.Scalar()) : std::nullopt;
      if (!planner) {
        problems.push_back(where + ": 'planner' must be astar or potential-field");
      } else {
        candidate.planner = *planner;
      }
      continue;
    }
    numeric[item.first] = item.second;
  }
  ParameterTable table = planningParameterTable(candidate);
  try {
    applyParameters(table, numeric, where);
  } catch (const ParameterError& e) {
    problems.insert(problems.end(), e.problems().begin(), e.problems().end());
  }
  if (!problems.empty()) {
    throw ParameterError(problems);
  }
  parameters = candidate;
}

}  // namespace

void loadPlanningParameterFile(PlanningParameters& parameters, const std::string& path,
                               const std::string& section) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ParameterError({path + ": " + e.what()});
  }
  applyPlanning(parameters, root, section, path);
}

void loadPlanningParameterText(PlanningParameters& parameters, const std::string& text,
                               const std::string& section, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterError({source + ": " + e.what()});
  }
  applyPlanning(parameters, root, section, source);
}

}  // namespace grid
