// Table 6.2 in the ParameterTable and in config/gaze.yaml: names, units, SI conversion, ranges,
// all-or-nothing loading.
#include "gaze/gaze_parameters.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace gaze
