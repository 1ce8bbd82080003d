// gridgaze-demo: builds an ObstacleGridMap from a fan of beams that hit two poles, draws the
// obstacle percepts as Gaussians, composes it with the StaticMapObjectList and writes a PNG.
// The smallest end-to-end use of libgrid (thesis 6.1.4, 6.2); services/run-team runs the team.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "grid/drawing_beam.hpp"
#include "grid/drawing_gaussian.hpp"
#include "grid/map_object.hpp"

namespace {

// Where a ray from `origin` along `direction` first meets a circle, if it does.
std::optional<double> rayHitsCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                    const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d oc = origin - centre;
  const double b = oc.dot(direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) {
    return std::nullopt;
  }
  const double t = -b - std::sqrt(discriminant);
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

cv::Mat toImage(const grid::OccupancyGridMap& map) {
  cv::Mat image(map.sizeY(), map.sizeX(), CV_8UC1);
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      // Row 0 of the image is the top: the map's largest y.
      image.at<unsigned char>(map.sizeY() - 1 - y, x) =
          static_cast<unsigned char>(255.0F * (1.0F - map.cell(x, y).getValue()));
    }
  }
  cv::Mat scaled;
  cv::resize(image, scaled, cv::Size(), 4.0, 4.0, cv::INTER_NEAREST);
  return scaled;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 2 && std::string(argv[1]) == "--out" ? argv[2] : "out/demo";
  std::filesystem::create_directories(out);

  const grid::FieldGeometry field;
  grid::ObstacleGridMap obstacles(field.carpetGrid(0.05));
  const Eigen::Vector2d robot(-1.0, 0.0);
  const std::vector<Eigen::Vector2d> poles = {{0.5, 0.3}, {1.0, -0.6}};
  constexpr double kPoleRadius = 0.1;
  constexpr double kMaxRange = 3.0;

  // 30 frames of 60 beams over ±40°, as a camera sweeping over two poles would give them.
  for (int frame = 0; frame < 30; ++frame) {
    grid::DrawOptions options;
    options.updateIndex = obstacles.beginFrame();
    for (int i = 0; i < 60; ++i) {
      const double angle = (-40.0 + 80.0 * i / 59.0 + 0.3 * (frame % 3)) * std::numbers::pi / 180;
      const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      double range = kMaxRange;
      bool hit = false;
      for (const Eigen::Vector2d& pole : poles) {
        if (auto t = rayHitsCircle(robot, direction, pole, kPoleRadius); t && *t < range) {
          range = *t;
          hit = true;
        }
      }
      const Eigen::Vector2d end = robot + range * direction;
      if (hit) {
        grid::GaussianParameters g{end, Eigen::Matrix2d::Identity() * 0.0025, 0.95};
        grid::drawGaussian(obstacles, g, 1.0F, grid::MergeCount{}, options);
      }
      grid::BeamParameters beam;
      beam.robotPosition = robot;
      beam.maxTrustedDistance = 4.0;
      beam.isObstacle = hit;
      grid::drawBeam(obstacles, robot + 0.2 * direction, end, beam, grid::MergeCount{}, options);
    }
    obstacles.ageNotUpdated(1.0F / 30.0F, 2.0F);
  }

  grid::OccupancyGridMap occupancy(field.carpetGrid(0.05));
  occupancy.copyValuesFrom(obstacles);
  grid::StaticMapObjectList(field).drawInto(occupancy);

  const std::string path = out + "/demo-occupancy.png";
  if (!cv::imwrite(path, toImage(occupancy))) {
    std::cerr << "gridgaze-demo: could not write " << path << "\n";
    return 1;
  }
  int occupied = 0;
  for (const auto& c : obstacles.cells()) {
    occupied += c.isOccupied() ? 1 : 0;
  }
  std::cout << "gridgaze-demo: " << occupied << " occupied cells in the ObstacleGridMap; wrote "
            << path << "\n";
  return occupied > 0 ? 0 : 1;
}
