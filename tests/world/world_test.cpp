// The World as a whole: determinism (same scenario and seed, bit-identical outputs), the
// robot's own body never perceived, percepts within the camera's reach, the truth grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "test_helpers.hpp"

namespace world {
namespace {

const std::filesystem::path kScenarios = GRIDGAZE_SCENARIO_DIR;

bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y());
}

// Every output of every perceiving robot, compared bit by bit.
bool sameFrames(const World& a, const World& b) {
  for (std::size_t r = 0; r < a.robotCount(); ++r) {
    const RobotFrame& x = a.frame(r);
    const RobotFrame& y = b.frame(r);
    if (x.camera.scanlines.size() != y.camera.scanlines.size() ||
        x.landmarks.size() != y.landmarks.size() ||
        x.ballPercept.has_value() != y.ballPercept.has_value()) {
      return false;
    }
    for (std::size_t i = 0; i < x.camera.scanlines.size(); ++i) {
      const grid::ScanlinePercept& p = x.camera.scanlines[i];
      const grid::ScanlinePercept& q = y.camera.scanlines[i];
      if (p.kind != q.kind || !same(p.start, q.start) || !same(p.point, q.point)) {
        return false;
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      if (!same(x.camera.fieldOfView.corners[i], y.camera.fieldOfView.corners[i])) {
        return false;
      }
    }
    const grid::HeadState& h = x.camera.head;
    const grid::HeadState& k = y.camera.head;
    if (!same(h.pan, k.pan) || !same(h.tilt, k.tilt) || !same(h.panStdDev, k.panStdDev) ||
        !same(h.tiltStdDev, k.tiltStdDev) || !same(x.state.pose.x, y.state.pose.x) ||
        !same(x.state.pose.y, y.state.pose.y) || !same(x.state.pose.theta, y.state.pose.theta) ||
        !same(x.state.localizationReliability, y.state.localizationReliability) ||
        !same(x.ballModel.position, y.ballModel.position) ||
        !same(x.ballModel.validity, y.ballModel.validity) ||
        !same(x.truth.pose.x, y.truth.pose.x)) {
      return false;
    }
    if (x.ballPercept && !same(x.ballPercept->position, y.ballPercept->position)) {
      return false;
    }
  }
  return same(a.ball().position, b.ball().position);
}

TEST(World, SameScenarioAndSeedGiveBitIdenticalPercepts) {
  const Scenario s = loadScenario(kScenarios / "team.yaml");
  World a(s, 42);
  World b(s, 42);
  World c(s, 43);
  bool everDiffers = false;
  for (int i = 0; i < 150; ++i) {
    // The same gaze commands to both.
    const GazeCommand command = GazeCommand::headAngles(std::sin(0.1 * i), 0.4);
    for (World* w : {&a, &b, &c}) {
      w->setGazeCommand(0, command);
      w->setGazeCommand(1, GazeCommand::worldPoint(w->frame(1).ballModel.position));
      w->step();
    }
    ASSERT_TRUE(sameFrames(a, b)) << "frame " << i;
    everDiffers = everDiffers || !sameFrames(a, c);
  }
  EXPECT_TRUE(everDiffers) << "another seed should give other noise";
}

TEST(World, OwnBodyIsNeverPerceivedAndPerceptsStayInReach) {
  World w(loadScenario(kScenarios / "team.yaml"));
  const double reach = w.camera().parameters().maxDistance;
  int obstacles = 0;
  for (int i = 0; i < 300; ++i) {
    for (std::size_t r = 0; r < w.robotCount(); ++r) {
      // Look down at the feet now and then: the own body would fill the image bottom.
      w.setGazeCommand(r,
                       GazeCommand::headAngles(0.5 * std::sin(0.05 * i), i % 60 < 30 ? 1.2 : 0.4));
    }
    w.step();
    for (std::size_t r = 0; r < w.robotCount(); ++r) {
      const RobotFrame& f = w.frame(r);
      if (!f.perceived) {
        continue;
      }
      ASSERT_EQ(f.truth.scanlines.size(), f.camera.scanlines.size());
      for (std::size_t k = 0; k < f.camera.scanlines.size(); ++k) {
        EXPECT_NE(f.truth.scanlines[k].object, w.robot(r).object);
        const grid::ScanlinePercept& p = f.camera.scanlines[k];
        EXPECT_TRUE(p.point.allFinite() && p.start.allFinite());
        EXPECT_LE(p.point.norm(), reach + 1e-9);
        obstacles += p.kind == grid::PerceptClass::Obstacle ? 1 : 0;
      }
      EXPECT_TRUE(std::isfinite(f.state.pose.x) && f.ballModel.position.allFinite());
      EXPECT_GE(f.state.localizationReliability, 0.0);
      EXPECT_LE(f.state.localizationReliability, 1.0);
    }
  }
  EXPECT_GT(obstacles, 100);
}

TEST(World, TruthGridCoversEveryFootprintAtAnyResolution) {
  const World w(loadScenario(kScenarios / "figure-7.2.yaml"));
  double area = 0.0;
  for (const WorldObject& o : w.objects()) {
    area += o.footprint.area();
  }
  for (const double resolution : {0.1, 0.05, 0.02}) {
    const TruthGrid grid = w.truthGrid(resolution, {8, true, true});
    double covered = 0.0;
    for (const auto& cell : grid.cells()) {
      covered += cell.getValue() * resolution * resolution;
    }
    // Each post stands on a corner of its goal box: a quarter of it overlaps the box.
    const double postOverlap = 4.0 * 0.25 * M_PI * 0.05 * 0.05;
    EXPECT_NEAR(covered, area - postOverlap, 0.01 * area) << "resolution " << resolution;
  }
  // The box of figure 7.2 is in it where it stands, and a robot only when asked for.
  const WorldObject* box = test::objectNamed(w, "box-1");
  TruthGrid grid = w.truthGrid(0.05);  // GridMap::find has no const overload
  EXPECT_FLOAT_EQ(grid.find(box->footprint.centre)->getValue(), 1.0F);
  const Eigen::Vector2d robot =
      w.objects()[static_cast<std::size_t>(w.robot(0).object)].footprint.centre;
  EXPECT_FLOAT_EQ(grid.find(robot)->getValue(), 1.0F);
  TruthGrid withoutRobots = w.truthGrid(0.05, {4, false, true});
  EXPECT_FLOAT_EQ(withoutRobots.find(robot)->getValue(), 0.0F);
}

TEST(World, HiddenPylonOfFigureSixSixIsNeverSeen) {
  World w(loadScenario(kScenarios / "figure-6.6.yaml"));
  const int hidden = test::objectNamed(w, "pylon-hidden")->id;
  const int near = test::objectNamed(w, "pylon-near")->id;
  const std::size_t r = *w.findRobot("robot-1");
  // Look along the line of sight at both, from the near pylon's foot to beyond the hidden one.
  int nearSeen = 0;
  for (int i = 0; i < 90; ++i) {
    const double distance = 1.0 + 3.0 * (i % 30) / 30.0;
    w.setGazeCommand(r, GazeCommand::robotPoint({distance, 0.0}));
    w.step();
    for (const ScanlineTruth& t : w.frame(r).truth.scanlines) {
      EXPECT_NE(t.object, hidden);
      nearSeen += t.object == near ? 1 : 0;
    }
  }
  EXPECT_GT(nearSeen, 100);
}

}  // namespace
}  // namespace world
