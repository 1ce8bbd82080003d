// Team parameters: names, units, ranges, and config/team.yaml documenting the defaults.
#include "team/team_parameters.hpp"

#include <gtest/gtest.h>

#include "grid/yaml_parameters.hpp"

namespace team {
namespace {

TEST(TeamParameters, TableConvertsUnitsAndRefusesOutOfRange) {
  TeamParameters p;
  grid::ParameterTable t = teamParameterTable(p);
  EXPECT_FALSE(t.set("share-max-clock-skew", 250.0));  // ms
  EXPECT_DOUBLE_EQ(p.shareMaxClockSkew, 0.25);
  EXPECT_FALSE(t.set("opponent-min-area", 10000.0));  // mm²
  EXPECT_DOUBLE_EQ(p.opponentMinArea, 0.01);
  EXPECT_FALSE(t.set("ball-acceleration-std-dev", 300.0));  // mm/s²
  EXPECT_DOUBLE_EQ(p.ballAccelerationStdDev, 0.3);
  EXPECT_TRUE(t.set("share-rate", 0.0));  // the interval would be infinite
  EXPECT_DOUBLE_EQ(p.shareRate, 2.0);
  EXPECT_TRUE(t.set("share-zstd-level", std::int64_t{23}));
  EXPECT_TRUE(t.set("no-such-key", 1.0));
}

TEST(TeamParameters, ConfigFileHasEveryKeyAtItsDefault) {
  const TeamParameters defaults;
  TeamParameters loaded;
  // Start from other values so that a key missing in the file shows.
  loaded.shareRate = 5.0;
  loaded.shareDownsamplingFactor = 2;
  loaded.bandwidthBudget = 9999.0;
  loaded.opponentDiameter = 0.1;
  loaded.ballAccelerationStdDev = 2.0;
  grid::ParameterTable table = teamParameterTable(loaded);
  grid::loadParameterFile(table, std::string(GRIDGAZE_CONFIG_DIR) + "/team.yaml");
  TeamParameters copy = defaults;
  const grid::ParameterTable reference = teamParameterTable(copy);
  for (const std::string& name : reference.names()) {
    EXPECT_EQ(table.valueText(name), reference.valueText(name)) << name;
  }
}

}  // namespace
}  // namespace team
