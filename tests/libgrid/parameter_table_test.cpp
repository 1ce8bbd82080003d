// Parameter validation shared by the YAML files and live parameter changes.
#include "grid/parameter_table.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "grid/yaml_parameters.hpp"

namespace grid {
namespace {

struct Example {
  bool doAging = true;
  double maxAge = 2.0;  // s
  int particles = 5;
  ParameterTable table() {
    ParameterTable t;
    t.addSwitch("do-aging", &doAging, "enables aging");
    t.addNumber("max-age", &maxAge, "ms", 0.001, 1.0, 60000.0, "max age of non-updated cells");
    t.addInteger("number-of-particles", &particles, 1, 100, "number of particles");
    return t;
  }
};

TEST(ParameterTable, ConvertsThesisUnitsToSi) {
  Example e;
  ParameterTable t = e.table();
  EXPECT_FALSE(t.set("max-age", 2500.0));
  EXPECT_DOUBLE_EQ(e.maxAge, 2.5);
  EXPECT_EQ(*t.valueText("max-age"), "2500");
  EXPECT_FALSE(t.setFromString("do-aging", "false"));
  EXPECT_FALSE(e.doAging);
  EXPECT_FALSE(t.set("number-of-particles", std::int64_t{8}));
  EXPECT_EQ(e.particles, 8);
}

TEST(ParameterTable, RefusesUnknownWrongTypeAndOutOfRangeNamingTheKey) {
  Example e;
  ParameterTable t = e.table();
  const auto unknown = t.set("max-agee", 1.0);
  ASSERT_TRUE(unknown);
  EXPECT_NE(unknown->find("max-agee"), std::string::npos);
  const auto range = t.set("max-age", 0.5);
  ASSERT_TRUE(range);
  EXPECT_NE(range->find("max-age"), std::string::npos);
  EXPECT_NE(range->find("[1, 60000] ms"), std::string::npos) << *range;
  EXPECT_DOUBLE_EQ(e.maxAge, 2.0);  // unchanged
  const auto type = t.setFromString("number-of-particles", "many");
  ASSERT_TRUE(type);
  EXPECT_NE(type->find("integer in [1, 100]"), std::string::npos) << *type;
  EXPECT_TRUE(t.set("do-aging", 1.0));
  EXPECT_TRUE(t.setFromString("max-age", "nan"));
}

TEST(YamlParameters, AppliesAllOrNothingAndListsEveryProblem) {
  Example e;
  ParameterTable t = e.table();
  applyParameters(t, YAML::Load("{max-age: 3000, do-aging: false}"));
  EXPECT_DOUBLE_EQ(e.maxAge, 3.0);
  EXPECT_FALSE(e.doAging);
  try {
    applyParameters(t, YAML::Load("{max-age: 0.5, number-of-particles: 4, colour: red}"), "f.yaml");
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& error) {
    ASSERT_EQ(error.problems().size(), 2U);
    EXPECT_NE(std::string(error.what()).find("unknown key 'colour'"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("out of range for 'max-age'"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(e.maxAge, 3.0);  // nothing applied
  EXPECT_EQ(e.particles, 5);
  EXPECT_THROW(applyParameters(t, YAML::Load("{do-aging: [1, 2]}")), ParameterError);
  EXPECT_THROW(applyParameters(t, YAML::Load("{do-aging: maybe}")), ParameterError);
}

}  // namespace
}  // namespace grid
