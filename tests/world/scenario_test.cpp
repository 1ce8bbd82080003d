// Scenario files: units converted at load, errors that name the key, unknown keys refused,
// every file in config/scenarios loads and runs, random placements follow the seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_helpers.hpp"

namespace world {
namespace {

const std::filesystem::path kScenarios = GRIDGAZE_SCENARIO_DIR;

std::string errorKey(const std::string& yaml) {
  try {
    parseScenario(yaml, "test.yaml");
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml: " + e.key()), std::string::npos) << e.what();
    return e.key();
  }
  return "<no error>";
}

TEST(Scenario, ConvertsMillimetresMillisecondsAndKeepsRadians) {
  const Scenario s = parseScenario(R"(
name: units
seed: 5
camera: {height: 480, max-distance: 4000}
ball: {position: [100, -200], kicks: [{time: 1500, velocity: [2000, 0]}]}
robots:
  - {name: r, pose: [1500, -250, 0.5], radius: 180,
     motion: {type: rectangle-around-ball, size: [2000, 1000], speed: 200},
     failures: {jump-times: [10000], fall-duration: 2500}}
objects:
  - {type: box, position: [1000, 500], size: [400, 200], heading: 0.3, height: 250}
)");
  EXPECT_EQ(s.name, "units");
  EXPECT_EQ(s.seed, 5U);
  EXPECT_DOUBLE_EQ(s.parameters.camera.height, 0.48);
  EXPECT_DOUBLE_EQ(s.parameters.camera.maxDistance, 4.0);
  EXPECT_DOUBLE_EQ(s.ball.placement.position->y(), -0.2);
  EXPECT_DOUBLE_EQ(s.ball.kicks.at(0).time, 1.5);
  EXPECT_DOUBLE_EQ(s.ball.kicks.at(0).velocity.x(), 2.0);
  const RobotSpec& r = s.robots.at(0);
  EXPECT_DOUBLE_EQ(r.placement.position->x(), 1.5);
  EXPECT_DOUBLE_EQ(r.placement.heading, 0.5);
  EXPECT_DOUBLE_EQ(r.radius, 0.18);
  EXPECT_EQ(r.motion.type, MotionType::RectangleAroundBall);
  EXPECT_DOUBLE_EQ(r.motion.rectangleSize.y(), 1.0);
  EXPECT_DOUBLE_EQ(r.motion.speed, 0.2);
  EXPECT_DOUBLE_EQ(r.failures.jumpTimes.at(0), 10.0);
  EXPECT_DOUBLE_EQ(r.failures.fallDuration, 2.5);
  EXPECT_EQ(s.objects.at(0).kind, ObjectKind::Box);
  EXPECT_DOUBLE_EQ(s.objects.at(0).size.x(), 0.4);
  EXPECT_DOUBLE_EQ(s.objects.at(0).placement.heading, 0.3);
}

TEST(Scenario, ErrorsNameTheKey) {
  EXPECT_EQ(errorKey("robotz: []"), "robotz");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0], motion: {type: standing, sped: 3}}]"),
            "robots[0].motion.sped");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0], radius: big}]"), "robots[0].radius");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0]}]"), "robots[0].pose");
  EXPECT_EQ(errorKey("robots: [{pose: [0, 0, 0]}]"), "robots[0].name");
  EXPECT_EQ(errorKey("robots: [{name: a}]"), "robots[0].pose");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0], motion: {type: dance}}]"),
            "robots[0].motion.type");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0]}, {name: a, id: 2, pose: [1, 0, 0]}]"),
            "robots[1].name");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0]}, {name: b, pose: [1, 0, 0]}]"),
            "robots[1].id");
  EXPECT_EQ(errorKey("objects: [{type: pole, position: [0, 0], relative-to: nobody}]"),
            "objects[0].relative-to");
  EXPECT_EQ(errorKey("objects: [{type: cone, position: [0, 0]}]"), "objects[0].type");
  EXPECT_EQ(errorKey("objects: [{type: pole, random-region: [0, 0, -1, 1]}]"),
            "objects[0].random-region");
  EXPECT_EQ(errorKey("objects: [{type: pole, position: [0, 0], size: [1, 1]}]"), "objects[0].size");
  EXPECT_EQ(errorKey("camera: {height: -500}"), "camera.height");
  EXPECT_EQ(errorKey("camera: 3"), "camera");
  EXPECT_EQ(errorKey("obstacle-perceptor: {scanlines: 0}"), "obstacle-perceptor.scanlines");
  EXPECT_EQ(errorKey("obstacle-perceptor: {outlier-rate: 1.5}"), "obstacle-perceptor.outlier-rate");
  EXPECT_EQ(errorKey("head-noise: {image-joint-offset-min: 40, image-joint-offset-max: 20}"),
            "head-noise.image-joint-offset-max");
  EXPECT_EQ(errorKey("ball: {kicks: [{time: 1000}]}"), "ball.kicks[0].velocity");
  EXPECT_EQ(errorKey("seed: -3"), "seed");
  EXPECT_EQ(errorKey("duration: .nan"), "duration");
  EXPECT_EQ(errorKey("robots: {name: a}"), "robots");
  EXPECT_EQ(errorKey("robots: [{name: a, pose: [0, 0, 0], perceive: maybe}]"),
            "robots[0].perceive");
  // Malformed YAML names the line.
  EXPECT_EQ(errorKey("robots:\n  - {name: a\n"), "line 3");
}

TEST(Scenario, EveryScenarioFileLoadsAndRuns) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") {
      continue;
    }
    ++files;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path());
    EXPECT_EQ(s.name, entry.path().stem().string());
    World w(s);
    for (int i = 0; i < 15; ++i) {
      w.step();
    }
    for (std::size_t r = 0; r < w.robotCount(); ++r) {
      if (w.robot(r).perceive) {
        EXPECT_TRUE(w.frame(r).perceived);
        EXPECT_EQ(w.frame(r).camera.scanlines.size(), 60U);
      }
    }
  }
  EXPECT_GE(files, 8);
}

TEST(Scenario, TeamFileHasThreePerceivingTeammatesAndScriptedOpponents) {
  const Scenario s = loadScenario(kScenarios / "team.yaml");
  World w(s);
  int teammates = 0;
  int opponents = 0;
  for (std::size_t r = 0; r < w.robotCount(); ++r) {
    if (w.robot(r).team == 1) {
      EXPECT_TRUE(w.robot(r).perceive);
      EXPECT_EQ(w.findRobot(1, w.robot(r).id), r);
      ++teammates;
    } else {
      EXPECT_FALSE(w.robot(r).perceive);
      ++opponents;
    }
  }
  EXPECT_EQ(teammates, 3);
  EXPECT_EQ(opponents, 3);
  EXPECT_GT(s.ball.velocity.norm(), 0.0);
}

TEST(Scenario, RelativePlacementsFollowTheRobot) {
  // Table 7.4, experiment 3: robot at (−1.5, 0) facing +x, pole at (+1.5, +1.0) from it.
  const World w(loadScenario(kScenarios / "table-7.4-experiment-3.yaml"));
  const WorldObject* pole = test::objectNamed(w, "pole");
  ASSERT_NE(pole, nullptr);
  EXPECT_NEAR(pole->footprint.centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(pole->footprint.centre.y(), 1.0, 1e-12);
  EXPECT_NEAR(pole->footprint.radius, 0.05, 1e-12);
  // And in a turned robot's frame: facing +y, (1.5, 1.0) ahead-left is (−1.0, 1.5) further on.
  Scenario s = test::standingRobot(true);
  s.robots[0].placement.heading = M_PI / 2.0;
  s.objects.push_back(test::poleRelative("p", "robot-1", 1.5, 1.0));
  const World turned(s);
  EXPECT_NEAR(test::objectNamed(turned, "p")->footprint.centre.x(), -2.0 - 1.0, 1e-12);
  EXPECT_NEAR(test::objectNamed(turned, "p")->footprint.centre.y(), 0.6 + 1.5, 1e-12);
}

TEST(Scenario, RandomPlacementsFollowTheSeedAndKeepClear) {
  const Scenario s = loadScenario(kScenarios / "experiment-1.yaml");
  const World a(s, 1);
  const World b(s, 1);
  const World c(s, 2);
  const Eigen::Vector2d pa = test::objectNamed(a, "obstacle")->footprint.centre;
  EXPECT_EQ(pa, test::objectNamed(b, "obstacle")->footprint.centre);
  EXPECT_EQ(a.ball().position, b.ball().position);
  EXPECT_NE(pa, test::objectNamed(c, "obstacle")->footprint.centre);
  EXPECT_NE(a.ball().position, c.ball().position);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const World w(s, seed);
    const WorldObject* obstacle = test::objectNamed(w, "obstacle");
    const Footprint ball =
        Footprint::circle(w.ball().position, w.scenario().parameters.ball.radius);
    EXPECT_TRUE(w.field().insideField(obstacle->footprint.centre));
    for (const WorldObject& o : w.objects()) {
      EXPECT_GE(separation(ball, o.footprint), 0.3 - 1e-9);
      if (o.id != obstacle->id) {
        EXPECT_GE(separation(obstacle->footprint, o.footprint), 0.3 - 1e-9);
      }
    }
  }
  // No room: a clear error naming the entry.
  Scenario crowded = s;
  crowded.objects[0].placement.randomRegion = Region{{-0.61, -0.01}, {-0.59, 0.01}};
  try {
    const World w(crowded);
    FAIL() << "placed on top of the robot";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "objects[0].random-region");
  }
}

}  // namespace
}  // namespace world
