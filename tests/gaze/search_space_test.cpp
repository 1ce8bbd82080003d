// Search space and movement costs (6.26-6.33) at hand-computed points, the angle wrap of 6.31,
// the fast per-cell weight against the exact one, and body exclusion (8.1).
#include "gaze/search_space.hpp"

#include <gtest/gtest.h>

#include <random>

#include "gaze/body_exclusion.hpp"
#include "grid/camera_model.hpp"

namespace gaze {
namespace {

constexpr double kTol = 1e-9;

// The limits the property tests below were written for (β_cost 2.5 rad: most of the surroundings
// count).
constexpr SearchLimits kWideLimits{4.0, 2.6, 3.5, 2.5};

TEST(SearchSpace, OmegaIsTheClampOf629) {
  EXPECT_NEAR(omega(0.0, 4.0), 1.0, kTol);
  EXPECT_NEAR(omega(1.0, 4.0), 0.75, kTol);  // 1 − 1/4
  EXPECT_NEAR(omega(4.0, 4.0), 0.0, kTol);
  EXPECT_NEAR(omega(5.0, 4.0), 0.0, kTol);  // min(1, 5/4) = 1
}

// d_space = 4 m, β_space = 2 rad, d_cost = 2 m, β_cost = 1.5 rad; the robot at the origin facing
// +x, the current focus 1 m straight ahead (‖c‖ = 1, β_c = 0).
SearchSpace handSpace() {
  return SearchSpace({4.0, 2.0, 2.0, 1.5}, grid::Pose2{}, Eigen::Vector2d(1.0, 0.0));
}

TEST(SearchSpace, WeightsAtHandComputedPoints) {
  const SearchSpace space = handSpace();
  // (2, 0): w_d,space = 1 − 2/4 = 0.5, w_β,space = 1, w_d,cost = 1 − |2 − 1|/2 = 0.5,
  // w_β,cost = 1 ⇒ w = 0.25.
  CellWeights w = space.evaluate({2.0, 0.0});
  EXPECT_NEAR(w.spaceDistance, 0.5, kTol);
  EXPECT_NEAR(w.spaceAngle, 1.0, kTol);
  EXPECT_NEAR(w.space, 0.5, kTol);
  EXPECT_NEAR(w.costDistance, 0.5, kTol);
  EXPECT_NEAR(w.costAngle, 1.0, kTol);
  EXPECT_NEAR(w.total, 0.25, kTol);
  // (1, −1): d = √2 = 1.414214, bearing −π/4 = −0.785398.
  //   w_d,space = 1 − 1.414214/4 = 0.646447;  w_β,space = 1 − 0.785398/2 = 0.607301
  //   w_space = 0.392588
  //   w_d,cost = 1 − 0.414214/2 = 0.792893;    w_β,cost = 1 − 0.785398/1.5 = 0.476401
  //   w_cost = 0.377735;  w = 0.392588·0.377735 = 0.148294
  w = space.evaluate({1.0, -1.0});
  EXPECT_NEAR(w.spaceDistance, 0.646447, 1e-6);
  EXPECT_NEAR(w.spaceAngle, 0.607301, 1e-6);
  EXPECT_NEAR(w.space, 0.392588, 1e-6);
  EXPECT_NEAR(w.costDistance, 0.792893, 1e-6);
  EXPECT_NEAR(w.costAngle, 0.476401, 1e-6);
  EXPECT_NEAR(w.cost, 0.377735, 1e-6);
  EXPECT_NEAR(w.total, 0.148294, 1e-6);
  // (0, 1): bearing π/2 = 1.570796 > β_cost ⇒ w_β,cost = 0, whatever the rest.
  w = space.evaluate({0.0, 1.0});
  EXPECT_NEAR(w.spaceAngle, 1.0 - 1.570796 / 2.0, 1e-6);  // 0.214602
  EXPECT_EQ(w.costAngle, 0.0);
  EXPECT_EQ(w.total, 0.0);
  // Beyond d_space.
  EXPECT_EQ(space.weight({4.5, 0.0}), 0.0);
}

TEST(SearchSpace, TurnAngleIsWrappedBeforeTheAbsoluteValue) {
  // Focus at bearing 3.0 rad (behind, to the left), the point at bearing −3.0 rad: the raw
  // difference −6.0 wraps to 2π − 6 = 0.283185 ⇒ w_β,cost = 1 − 0.283185/1.5 = 0.811210.
  // Unwrapped it would be 1 − min(1, 6/1.5) = 0.
  const SearchSpace space({4.0, 2.0, 2.0, 1.5}, grid::Pose2{},
                          Eigen::Vector2d(std::cos(3.0), std::sin(3.0)));
  const CellWeights w = space.evaluate({std::cos(-3.0), std::sin(-3.0)});
  EXPECT_NEAR(w.costAngle, 0.811210, 1e-6);
  EXPECT_NEAR(w.costDistance, 1.0, 1e-9);
  EXPECT_NEAR(
      space.weightNoBody(static_cast<float>(std::cos(-3.0)), static_cast<float>(std::sin(-3.0))),
      w.spaceDistance * w.spaceAngle * w.costAngle, 1e-5);
}

TEST(SearchSpace, PointsAreTakenRelativeToTheRobot) {
  // Robot at (1, 2) facing +y: the world point (1, 4) is 2 m straight ahead.
  const SearchSpace space({4.0, 2.0, 2.0, 1.5}, grid::Pose2{1.0, 2.0, M_PI / 2},
                          Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(space.weightWorld({1.0, 4.0}), 0.25, 1e-9);
  EXPECT_NEAR(space.outerRadius(), 3.0, 1e-12);  // min(4, 1 + 2)
}

TEST(SearchSpace, FastAtan2IsWithin2e5OfTheLibrary) {
  double worst = 0.0;
  for (int i = -200; i <= 200; ++i) {
    for (int j = -200; j <= 200; ++j) {
      const float y = 0.037F * static_cast<float>(i);
      const float x = 0.041F * static_cast<float>(j);
      worst = std::max(worst, std::abs(static_cast<double>(fastAtan2(y, x)) -
                                       std::atan2(static_cast<double>(y), static_cast<double>(x))));
    }
  }
  EXPECT_LT(worst, 2e-5);
}

TEST(SearchSpace, FastWeightAgreesWithTheExactOne) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const grid::CameraParameters camera;
  const BodyExclusion body = BodyExclusion::shoulders(1.2, 0.75, camera);
  const SearchSpace space(kWideLimits, grid::Pose2{0.3, -0.2, 0.7}, Eigen::Vector2d(0.8, 0.9),
                          &body);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const double exact = space.weight(p);
    const double fast = space.weightFast(static_cast<float>(p.x()), static_cast<float>(p.y()));
    ASSERT_NEAR(fast, exact, 1e-4) << p.transpose();
  }
}

TEST(BodyExclusion, GroundTestMatchesTheAnglesLookAtGives) {
  const grid::CameraModel camera;
  const BodyExclusion body = BodyExclusion::shoulders(1.2, 0.75, camera.parameters());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int excluded = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const bool byAngles = body.excludes(camera.lookAt(p));
    const bool byGround = body.excludesGround(static_cast<float>(p.norm()),
                                              static_cast<float>(std::atan2(p.y(), p.x())));
    ASSERT_EQ(byAngles, byGround) << p.transpose();
    excluded += byAngles ? 1 : 0;
  }
  EXPECT_GT(excluded, 100);  // the shoulders are there: close beside and behind the robot
  // Hand check: tilt ≥ 0.75 rad means d ≤ 0.5/tan(0.75) = 0.536 m; pan ≥ 1.2 rad.
  EXPECT_TRUE(body.excludesGround(0.5F, 1.3F));
  EXPECT_FALSE(body.excludesGround(0.56F, 1.3F));
  EXPECT_FALSE(body.excludesGround(0.5F, 1.1F));
  EXPECT_TRUE(body.excludesGround(0.3F, -2.5F));  // behind: pan clamps to −1.9
  EXPECT_TRUE(body.excludes({1.5, 1.0}));
  EXPECT_FALSE(body.excludes({1.5, 0.5}));
  // The weight of an excluded point is 0, its neighbour outside keeps its weight.
  const SearchSpace space(kWideLimits, grid::Pose2{}, Eigen::Vector2d(0.5, 0.5), &body);
  EXPECT_EQ(space.weight({0.5 * std::cos(1.3), 0.5 * std::sin(1.3)}), 0.0);
  EXPECT_GT(space.weight({0.6 * std::cos(1.3), 0.6 * std::sin(1.3)}), 0.0);
  EXPECT_TRUE(BodyExclusion().empty());
}

}  // namespace
}  // namespace gaze
