// Table 6.1 parameters: config/mapping.yaml holds every key with its documented default, units
// convert once at load (mm → m, ms → s), bad values are refused with the key and range named.
#include "grid/mapping_parameters.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "grid/camera_sensor_model.hpp"
#include "grid/drawing_beam.hpp"
#include "grid/sector_model.hpp"
#include "grid/yaml_parameters.hpp"

namespace grid {
namespace {

const std::string kConfigFile = std::string(GRIDGAZE_CONFIG_DIR) + "/mapping.yaml";

// Every field moved off its default, so that loading the file must set each one.
MappingParameters allChanged() {
  MappingParameters p;
  p.addDynamicModel = !p.addDynamicModel;
  p.addObstaclesMap = !p.addObstaclesMap;
  p.addStaticModel = !p.addStaticModel;
  p.generateObstaclesMap = !p.generateObstaclesMap;
  p.generateOccupancyMap = !p.generateOccupancyMap;
  p.maxTeammodelAge += 1.0;
  p.clearBeforeUpdate = !p.clearBeforeUpdate;
  p.doAging = !p.doAging;
  p.filterMaxObstacleWithinDistance += 1.0;
  p.keepLastState = !p.keepLastState;
  p.maxAge += 1.0;
  p.maxBeamLength += 1.0;
  p.maxObstacleDistance += 1.0;
  p.resolution += 0.01;
  p.maxCount += 1.0;
  p.thesisOccupancy = !p.thesisOccupancy;
  p.priorCount += 1.0;
  p.maxTrustedDistance += 1.0;
  p.freeCount += 1.0;
  p.occupiedCount += 1.0;
  p.gaussianQuantile -= 0.1;
  p.minStdDev += 0.01;
  p.referenceStdDev += 0.01;
  p.minOccupiedCount += 0.1;
  p.poseSettleTime += 1.0;
  p.poseJumpDistance += 1.0;
  p.poseJumpAngle += 0.1;
  p.drawBall = !p.drawBall;
  p.teammateDiameter += 0.1;
  return p;
}

TEST(MappingParameters, TableHoldsEveryKeyOfTable6_1WithItsUnit) {
  MappingParameters p;
  const ParameterTable table = mappingParameterTable(p);
  const std::vector<std::pair<std::string, std::string>> table61{
      {"add-dynamic-model", "-"},
      {"add-obstacles-map", "-"},
      {"add-static-model", "-"},
      {"generate-obstacles-map", "-"},
      {"generate-occupancy-map", "-"},
      {"max-teammodel-age", "ms"},
      {"clear-before-update", "-"},
      {"do-aging", "-"},
      {"filter-max-obstacle-within-distance", "mm"},
      {"keep-last-state", "-"},
      {"max-age", "ms"},
      {"max-beam-length", "mm"},
      {"max-obstacle-distance", "mm"},
  };
  for (const auto& [name, unit] : table61) {
    ASSERT_TRUE(table.contains(name)) << name;
    EXPECT_EQ(table.info(name)->unit, unit) << name;
  }
}

TEST(MappingParameters, ConfigFileHoldsEveryKeyWithItsDocumentedDefault) {
  MappingParameters p = allChanged();
  ParameterTable table = mappingParameterTable(p);
  ASSERT_NO_THROW(loadParameterFile(table, kConfigFile, "mapping"));
  // Every key of the table is in the file (and the loader refuses any other).
  const YAML::Node file = YAML::LoadFile(kConfigFile)["mapping"];
  for (const std::string& name : table.names()) {
    EXPECT_TRUE(file[name]) << name << " missing in " << kConfigFile;
  }
  EXPECT_EQ(file.size(), table.names().size());
  const MappingParameters d;
  EXPECT_EQ(p.addDynamicModel, d.addDynamicModel);
  EXPECT_EQ(p.addObstaclesMap, d.addObstaclesMap);
  EXPECT_EQ(p.addStaticModel, d.addStaticModel);
  EXPECT_EQ(p.generateObstaclesMap, d.generateObstaclesMap);
  EXPECT_EQ(p.generateOccupancyMap, d.generateOccupancyMap);
  EXPECT_DOUBLE_EQ(p.maxTeammodelAge, d.maxTeammodelAge);
  EXPECT_EQ(p.clearBeforeUpdate, d.clearBeforeUpdate);
  EXPECT_EQ(p.doAging, d.doAging);
  EXPECT_DOUBLE_EQ(p.filterMaxObstacleWithinDistance, d.filterMaxObstacleWithinDistance);
  EXPECT_EQ(p.keepLastState, d.keepLastState);
  EXPECT_DOUBLE_EQ(p.maxAge, d.maxAge);
  EXPECT_DOUBLE_EQ(p.maxBeamLength, d.maxBeamLength);
  EXPECT_DOUBLE_EQ(p.maxObstacleDistance, d.maxObstacleDistance);
  EXPECT_DOUBLE_EQ(p.resolution, d.resolution);
  EXPECT_DOUBLE_EQ(p.maxCount, d.maxCount);
  EXPECT_EQ(p.thesisOccupancy, d.thesisOccupancy);
  EXPECT_DOUBLE_EQ(p.priorCount, d.priorCount);
  EXPECT_DOUBLE_EQ(p.maxTrustedDistance, d.maxTrustedDistance);
  EXPECT_DOUBLE_EQ(p.freeCount, d.freeCount);
  EXPECT_DOUBLE_EQ(p.occupiedCount, d.occupiedCount);
  EXPECT_DOUBLE_EQ(p.gaussianQuantile, d.gaussianQuantile);
  EXPECT_DOUBLE_EQ(p.minStdDev, d.minStdDev);
  EXPECT_DOUBLE_EQ(p.referenceStdDev, d.referenceStdDev);
  EXPECT_DOUBLE_EQ(p.minOccupiedCount, d.minOccupiedCount);
  EXPECT_DOUBLE_EQ(p.poseSettleTime, d.poseSettleTime);
  EXPECT_DOUBLE_EQ(p.poseJumpDistance, d.poseJumpDistance);
  EXPECT_DOUBLE_EQ(p.poseJumpAngle, d.poseJumpAngle);
  EXPECT_EQ(p.drawBall, d.drawBall);
  EXPECT_DOUBLE_EQ(p.teammateDiameter, d.teammateDiameter);
}

TEST(MappingParameters, ThesisUnitsAreConvertedToSiOnce) {
  MappingParameters p;
  ParameterTable table = mappingParameterTable(p);
  applyParameters(table, YAML::Load("{max-age: 2500, max-beam-length: 2000, "
                                    "filter-max-obstacle-within-distance: 150.5, "
                                    "max-teammodel-age: 100, do-aging: false}"));
  EXPECT_DOUBLE_EQ(p.maxAge, 2.5);
  EXPECT_DOUBLE_EQ(p.maxBeamLength, 2.0);
  EXPECT_DOUBLE_EQ(p.filterMaxObstacleWithinDistance, 0.1505);
  EXPECT_DOUBLE_EQ(p.maxTeammodelAge, 0.1);
  EXPECT_FALSE(p.doAging);
  EXPECT_EQ(table.valueText("max-age"), "2500");
}

// The message of a refused mapping, or "" when it was accepted.
std::string refusal(const std::string& yaml, MappingParameters& p) {
  ParameterTable table = mappingParameterTable(p);
  try {
    applyParameters(table, YAML::Load(yaml), "mapping.yaml");
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(MappingParameters, BadValuesAreRefusedWithTheKeyAndRangeNamed) {
  MappingParameters p;
  const MappingParameters defaults;
  std::string m = refusal("{max-age: -5}", p);
  EXPECT_NE(m.find("max-age"), std::string::npos) << m;
  EXPECT_NE(m.find("[1, 600000] ms"), std::string::npos) << m;
  m = refusal("{max-agee: 5000}", p);
  EXPECT_NE(m.find("unknown key 'max-agee'"), std::string::npos) << m;
  m = refusal("{do-aging: 3}", p);
  EXPECT_NE(m.find("do-aging"), std::string::npos) << m;
  EXPECT_NE(m.find("true or false"), std::string::npos) << m;
  m = refusal("{max-beam-length: fast}", p);
  EXPECT_NE(m.find("max-beam-length"), std::string::npos) << m;
  m = refusal("{gaussian-quantile: 1.5}", p);
  EXPECT_NE(m.find("gaussian-quantile"), std::string::npos) << m;
  EXPECT_NE(m.find("[0.01, 0.9999]"), std::string::npos) << m;
  m = refusal("{max-obstacle-distance: [1, 2]}", p);
  EXPECT_NE(m.find("max-obstacle-distance"), std::string::npos) << m;
  // All or nothing: a good key next to a bad one is not applied either.
  m = refusal("{max-beam-length: 1000, max-age: 0}", p);
  EXPECT_NE(m.find("max-age"), std::string::npos) << m;
  EXPECT_DOUBLE_EQ(p.maxBeamLength, defaults.maxBeamLength);
  EXPECT_DOUBLE_EQ(p.maxAge, defaults.maxAge);
}

TEST(MappingParameters, ABadFileIsRefusedWithItsKeyNamed) {
  const std::string path = ::testing::TempDir() + "/mapping-bad.yaml";
  {
    std::ofstream out(path);
    out << "mapping:\n  max-age: 5000\n  max-beam-length: -3\n";
  }
  MappingParameters p;
  ParameterTable table = mappingParameterTable(p);
  try {
    loadParameterFile(table, path, "mapping");
    FAIL() << "accepted a negative max-beam-length";
  } catch (const ParameterError& e) {
    ASSERT_EQ(e.problems().size(), 1U);
    EXPECT_NE(e.problems()[0].find("max-beam-length"), std::string::npos) << e.what();
    EXPECT_NE(e.problems()[0].find("[0, 20000] mm"), std::string::npos) << e.what();
  }
}

// The option structs derived from MappingParameters: a default-constructed one is the one
// derived from the default parameters, field by field, and each field comes from its key.
void expectSame(const CameraSensorModelParameters& a, const CameraSensorModelParameters& b) {
  EXPECT_EQ(a.filterMaxObstacleWithinDistance, b.filterMaxObstacleWithinDistance);
  EXPECT_EQ(a.maxBeamLength, b.maxBeamLength);
  EXPECT_EQ(a.maxObstacleDistance, b.maxObstacleDistance);
  EXPECT_EQ(a.maxTrustedDistance, b.maxTrustedDistance);
  EXPECT_EQ(a.freeCount, b.freeCount);
  EXPECT_EQ(a.occupiedCount, b.occupiedCount);
  EXPECT_EQ(a.gaussianQuantile, b.gaussianQuantile);
  EXPECT_EQ(a.minStdDev, b.minStdDev);
  EXPECT_EQ(a.referenceStdDev, b.referenceStdDev);
  EXPECT_EQ(a.minOccupiedCount, b.minOccupiedCount);
}

TEST(DerivedFromMappingParameters, CameraSensorModelParameters) {
  expectSame(CameraSensorModelParameters{}, CameraSensorModelParameters::from(MappingParameters{}));
  const MappingParameters p = allChanged();
  CameraSensorModelParameters expected;
  expected.filterMaxObstacleWithinDistance = p.filterMaxObstacleWithinDistance;
  expected.maxBeamLength = p.maxBeamLength;
  expected.maxObstacleDistance = p.maxObstacleDistance;
  expected.maxTrustedDistance = p.maxTrustedDistance;
  expected.freeCount = static_cast<float>(p.freeCount);
  expected.occupiedCount = static_cast<float>(p.occupiedCount);
  expected.gaussianQuantile = p.gaussianQuantile;
  expected.minStdDev = p.minStdDev;
  expected.referenceStdDev = p.referenceStdDev;
  expected.minOccupiedCount = static_cast<float>(p.minOccupiedCount);
  expectSame(CameraSensorModelParameters::from(p), expected);
}

TEST(DerivedFromMappingParameters, BeamParameters) {
  const BeamParameters defaults;
  const BeamParameters derived = BeamParameters::from(MappingParameters{});
  EXPECT_EQ(defaults.robotPosition, derived.robotPosition);
  EXPECT_EQ(defaults.maxTrustedDistance, derived.maxTrustedDistance);
  EXPECT_EQ(defaults.isObstacle, derived.isObstacle);
  EXPECT_EQ(defaults.freeValue, derived.freeValue);
  EXPECT_EQ(defaults.occupiedValue, derived.occupiedValue);
  const MappingParameters p = allChanged();
  const BeamParameters changed = BeamParameters::from(p);
  EXPECT_EQ(changed.maxTrustedDistance, p.maxTrustedDistance);
  EXPECT_EQ(changed.freeValue, -static_cast<float>(p.freeCount));
  EXPECT_EQ(changed.occupiedValue, static_cast<float>(p.occupiedCount));
}

TEST(DerivedFromMappingParameters, SectorModelParameters) {
  const SectorModelParameters defaults;
  const SectorModelParameters derived = SectorModelParameters::from(MappingParameters{});
  EXPECT_EQ(defaults.sectorCount, derived.sectorCount);
  EXPECT_EQ(defaults.maxAge, derived.maxAge);
  EXPECT_EQ(defaults.inViewAgingFactor, derived.inViewAgingFactor);
  EXPECT_EQ(defaults.maxDistance, derived.maxDistance);
  const MappingParameters p = allChanged();
  const SectorModelParameters changed = SectorModelParameters::from(p);
  EXPECT_EQ(changed.maxAge, p.maxAge);
  EXPECT_EQ(changed.maxDistance, p.maxObstacleDistance);
}

TEST(DerivedFromMappingParameters, CountGridCellMaxCount) {
  EXPECT_EQ(MappingParameters{}.maxCount, CountGridCell::kDefaultMaxCount);
  EXPECT_EQ(CountGridCell{}.maxCount(), CountGridCell::kDefaultMaxCount);
}

}  // namespace
}  // namespace grid
