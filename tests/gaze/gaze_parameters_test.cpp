// Table 6.2 in the ParameterTable and in config/gaze.yaml: names, units, SI conversion, ranges,
// all-or-nothing loading.
#include "gaze/gaze_parameters.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gaze/entropy_grid_map.hpp"
#include "gaze/head_behaviors.hpp"
#include "gaze/inhibition_of_return.hpp"
#include "gaze/search_space.hpp"
#include "grid/yaml_parameters.hpp"

namespace gaze {
namespace {

TEST(GazeParameters, TableHasTheThesisNamesAndUnits) {
  GazeParameters p;
  grid::ParameterTable t;
  addGazeParameters(t, p);
  const std::pair<const char*, const char*> table62[] = {
      {"add-dynamic-model", "-"},
      {"add-obstacles-map", "-"},
      {"add-static-model", "-"},
      {"generate-entropy-map", "-"},
      {"simulator-mode", "-"},
      {"number-of-particles", "-"},
      {"particle-start-max-dist", "mm"},
      {"cost-max-pan-angle", "rad"},
      {"cost-max-tilt-dist", "mm"},
      {"min-particle-dist", "mm"},
      {"particle-weight-threshold", "[0;1]"},
      {"priority-ball", "[0;1]"},
      {"priority-landmarks", "[0;1]"},
      {"priority-teammodel", "[0;1]"},
      {"search-max-viewpoint-dist", "mm"},
      {"search-opening-angle", "rad"},
  };
  for (const auto& [name, unit] : table62) {
    const grid::ParameterInfo* info = t.info(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_EQ(info->unit, unit) << name;
  }
  // mm in, metres inside.
  EXPECT_FALSE(t.set("min-particle-dist", 250.0));
  EXPECT_DOUBLE_EQ(p.minParticleDist, 0.25);
  EXPECT_FALSE(t.set("ior-max-age", 2000.0));
  EXPECT_DOUBLE_EQ(p.iorMaxAge, 2.0);
  // Out of range: refused with the key and range, the value kept.
  const auto error = t.set("priority-landmarks", 1.2);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("priority-landmarks"), std::string::npos) << *error;
  EXPECT_DOUBLE_EQ(p.priorityLandmarks, 0.5);
  // x_max ≠ 0 (6.29).
  EXPECT_TRUE(t.set("search-max-viewpoint-dist", 0.0));
  EXPECT_TRUE(t.set("cost-max-pan-angle", 0.0));
}

TEST(GazeParameters, ConfigFileHoldsTheDocumentedDefaults) {
  const std::string path = std::string(GRIDGAZE_CONFIG_DIR) + "/gaze.yaml";
  const GazeParameters loaded = loadGazeParameters(path);
  const GazeParameters defaults;
  GazeParameters a = loaded;
  GazeParameters b = defaults;
  grid::ParameterTable ta;
  grid::ParameterTable tb;
  addGazeParameters(ta, a);
  addGazeParameters(tb, b);
  // Every key is in the file, and every value equals the code's default.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& name : ta.names()) {
    EXPECT_NE(text.find("\n" + name + ":"), std::string::npos) << name << " missing in gaze.yaml";
    EXPECT_EQ(ta.valueText(name), tb.valueText(name)) << name;
  }
}

class TempFile {
 public:
  explicit TempFile(const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("gaze_params_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
               "_" + std::to_string(counter_++) + ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(GazeParameters, BadFilesAreRefusedAsAWhole) {
  const TempFile bad("number-of-particles: 5\npriority-ball: 2\nno-such-key: 1\n");
  try {
    loadGazeParameters(bad.path());
    FAIL() << "accepted a bad file";
  } catch (const grid::ParameterError& e) {
    ASSERT_EQ(e.problems().size(), 2U);
    const std::string all = std::string(e.what());
    EXPECT_NE(all.find("priority-ball"), std::string::npos) << all;
    EXPECT_NE(all.find("no-such-key"), std::string::npos) << all;
  }
  const TempFile good("gaze:\n  number-of-particles: 5\n  min-particle-dist: 300\n");
  const GazeParameters p = loadGazeParameters(good.path(), "gaze");
  EXPECT_EQ(p.numberOfParticles, 5);
  EXPECT_DOUBLE_EQ(p.minParticleDist, 0.3);
  const TempFile inconsistent("ball-lost-validity: 0.9\nball-recovered-validity: 0.5\n");
  EXPECT_THROW(loadGazeParameters(inconsistent.path()), grid::ParameterError);
}

// The option structs derived from GazeParameters: a default-constructed one is the one derived
// from the default parameters, field by field, and each field comes from its own key.

// Every field the option structs read moved off its default, each to a different value.
GazeParameters allChanged() {
  GazeParameters p;
  p.addDynamicModel = !p.addDynamicModel;
  p.addObstaclesMap = !p.addObstaclesMap;
  p.addStaticModel = !p.addStaticModel;
  p.entropyLookupTable = !p.entropyLookupTable;
  p.simulatorMode = !p.simulatorMode;
  p.priorityBall = 0.11;
  p.priorityLandmarks = 0.12;
  p.priorityTeammodel = 0.13;
  p.priorityOpponents = 0.14;
  p.numberOfParticles = 21;
  p.minParticleDist = 0.22;
  p.particleStartMaxDist = 0.23;
  p.particleWeightThreshold = 0.24;
  p.ballParticleMinValidity = 0.25;
  p.frontParticleDistance = 0.26;
  p.particleBlockSize = 0.27;
  p.searchMaxViewpointDist = 3.1;
  p.searchOpeningAngle = 3.2;
  p.costMaxTiltDist = 3.3;
  p.costMaxPanAngle = 3.4;
  p.localizationLostReliability = 0.41;
  p.localizationRecoveredReliability = 0.42;
  p.ballLostValidity = 0.43;
  p.ballRecoveredValidity = 0.44;
  p.iorEntropy = 0.51;
  p.iorMaxAge = 5.2;
  p.iorRadius = 0.53;
  return p;
}

void expectSame(const EntropyMapOptions& a, const EntropyMapOptions& b) {
  EXPECT_EQ(a.addObstaclesMap, b.addObstaclesMap);
  EXPECT_EQ(a.addStaticModel, b.addStaticModel);
  EXPECT_EQ(a.addDynamicModel, b.addDynamicModel);
  EXPECT_EQ(a.useLookupTable, b.useLookupTable);
  EXPECT_EQ(a.simulatorMode, b.simulatorMode);
  EXPECT_EQ(a.priorityBall, b.priorityBall);
  EXPECT_EQ(a.priorityLandmarks, b.priorityLandmarks);
  EXPECT_EQ(a.priorityTeammodel, b.priorityTeammodel);
  EXPECT_EQ(a.priorityOpponents, b.priorityOpponents);
}

TEST(DerivedFromGazeParameters, EntropyMapOptions) {
  expectSame(EntropyMapOptions{}, EntropyMapOptions::from(GazeParameters{}));
  const GazeParameters p = allChanged();
  expectSame(EntropyMapOptions::from(p),
             {p.addObstaclesMap, p.addStaticModel, p.addDynamicModel, p.entropyLookupTable,
              p.simulatorMode, p.priorityBall, p.priorityLandmarks, p.priorityTeammodel,
              p.priorityOpponents});
}

void expectSame(const ParticleOptions& a, const ParticleOptions& b) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.minDistance, b.minDistance);
  EXPECT_EQ(a.startMaxDistance, b.startMaxDistance);
  EXPECT_EQ(a.weightThreshold, b.weightThreshold);
  EXPECT_EQ(a.ballMinValidity, b.ballMinValidity);
  EXPECT_EQ(a.frontDistance, b.frontDistance);
  EXPECT_EQ(a.blockSize, b.blockSize);
}

TEST(DerivedFromGazeParameters, ParticleOptions) {
  expectSame(ParticleOptions{}, ParticleOptions::from(GazeParameters{}));
  const GazeParameters p = allChanged();
  expectSame(
      ParticleOptions::from(p),
      {p.numberOfParticles, p.minParticleDist, p.particleStartMaxDist, p.particleWeightThreshold,
       p.ballParticleMinValidity, p.frontParticleDistance, p.particleBlockSize});
}

void expectSame(const SearchLimits& a, const SearchLimits& b) {
  EXPECT_EQ(a.maxDistance, b.maxDistance);
  EXPECT_EQ(a.openingAngle, b.openingAngle);
  EXPECT_EQ(a.costMaxDistance, b.costMaxDistance);
  EXPECT_EQ(a.costMaxAngle, b.costMaxAngle);
}

TEST(DerivedFromGazeParameters, SearchLimits) {
  expectSame(SearchLimits{}, SearchLimits::from(GazeParameters{}));
  const GazeParameters p = allChanged();
  expectSame(SearchLimits::from(p), {p.searchMaxViewpointDist, p.searchOpeningAngle,
                                     p.costMaxTiltDist, p.costMaxPanAngle});
}

void expectSame(const FallbackThresholds& a, const FallbackThresholds& b) {
  EXPECT_EQ(a.localizationLost, b.localizationLost);
  EXPECT_EQ(a.localizationRecovered, b.localizationRecovered);
  EXPECT_EQ(a.ballLost, b.ballLost);
  EXPECT_EQ(a.ballRecovered, b.ballRecovered);
}

TEST(DerivedFromGazeParameters, FallbackThresholds) {
  expectSame(FallbackThresholds{}, FallbackThresholds::from(GazeParameters{}));
  const GazeParameters p = allChanged();
  expectSame(FallbackThresholds::from(p),
             {p.localizationLostReliability, p.localizationRecoveredReliability, p.ballLostValidity,
              p.ballRecoveredValidity});
}

void expectSame(const InhibitionParameters& a, const InhibitionParameters& b) {
  EXPECT_EQ(a.entropy, b.entropy);
  EXPECT_EQ(a.maxAge, b.maxAge);
  EXPECT_EQ(a.radius, b.radius);
}

TEST(DerivedFromGazeParameters, InhibitionParameters) {
  expectSame(InhibitionParameters{}, InhibitionParameters::from(GazeParameters{}));
  const GazeParameters p = allChanged();
  expectSame(InhibitionParameters::from(p), {p.iorEntropy, p.iorMaxAge, p.iorRadius});
}

}  // namespace
}  // namespace gaze
