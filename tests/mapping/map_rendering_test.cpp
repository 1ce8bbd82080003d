// Pictures (figure 6.7 analogue) and the map_server export, written to a temporary directory and
// checked for size and pixels.
#include "grid/map_rendering.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "grid/map_server_export.hpp"
#include "grid/obstacle_map_modeling.hpp"

namespace grid {
namespace {

std::filesystem::path tempDir() {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "gridgaze-mapping";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(MapRendering, GreyValuesAndOrientation) {
  // 3 × 2 cells of 0.1 m from (0, 0); values row-major, x fastest.
  const GridMapBase geometry(3, 2, 0.1, Eigen::Isometry2d::Identity());
  const std::vector<float> values{0.0F, 0.5F, 1.0F, 0.25F, std::nanf(""), 2.0F};
  const MapImage image = renderValues(values, geometry, GreyScale{}, 2);
  ASSERT_EQ(image.image().cols, 6);
  ASSERT_EQ(image.image().rows, 4);
  // Cell (0, 0) is at the bottom left: rows 2-3, columns 0-1.
  const auto at = [&](int col, int row) { return image.image().at<cv::Vec3b>(row, col); };
  EXPECT_EQ(at(0, 3), cv::Vec3b(255, 255, 255));  // p = 0: free, white
  EXPECT_EQ(at(2, 3), cv::Vec3b(128, 128, 128));  // p = 0.5: lround(127.5) = 128
  EXPECT_EQ(at(5, 2), cv::Vec3b(0, 0, 0));        // p = 1: black
  EXPECT_EQ(at(0, 0), cv::Vec3b(191, 191, 191));  // cell (0, 1), p = 0.25: lround(191.25)
  EXPECT_EQ(at(2, 1), cv::Vec3b(255, 0, 255));    // NaN: magenta
  EXPECT_EQ(at(4, 0), cv::Vec3b(0, 0, 0));        // 2 clamps to black
  // World (0, 0), the corner of cell (0, 0), is the bottom-left pixel corner.
  const cv::Point2d corner = image.toPixel({0.0, 0.0});
  EXPECT_DOUBLE_EQ(corner.x, 0.0);
  EXPECT_DOUBLE_EQ(corner.y, 4.0);
  EXPECT_DOUBLE_EQ(image.toPixels(0.1), 2.0);
  // An entropy-like scale: 1 bit black, 0 white.
  const MapImage entropy = renderValues(values, geometry, GreyScale{1.0F, 0.0F}, 1);
  EXPECT_EQ(entropy.image().at<cv::Vec3b>(1, 2), cv::Vec3b(0, 0, 0));
}

TEST(MapRendering, OverlaysLandWhereTheWorldPointIs) {
  const GridMapBase geometry(40, 40, 0.1, Eigen::Isometry2d::Identity());
  MapImage image = renderValues(std::vector<float>(1600, 0.5F), geometry, GreyScale{}, 1);
  drawPoint(image, {1.05, 3.05}, cv::Scalar(0, 0, 255), 1);  // cell (10, 30): row 40 − 30.5
  EXPECT_EQ(image.image().at<cv::Vec3b>(10, 11)[2], 255);
  // y = 0.12 m is 1.2 cells up: pixel row 40 − 1.2 = 38.8, drawn in row 39.
  drawRay(image, {0.05, 0.12}, {3.95, 0.12}, cv::Scalar(0, 255, 0));
  EXPECT_GT(image.image().at<cv::Vec3b>(39, 20)[1], 200);
  const std::array<Eigen::Vector2d, 3> triangle{
      Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(3.0, 2.0), Eigen::Vector2d(2.0, 3.0)};
  drawPolygon(image, triangle, cv::Scalar(255, 0, 0), 1);
  EXPECT_GT(image.image().at<cv::Vec3b>(20, 25)[0], 200);  // on the edge y = 2
  drawRobot(image, Pose2{1.0, 1.0, 0.0}, 0.2);
  EXPECT_GT(image.image().at<cv::Vec3b>(30, 11)[2], 200);  // the heading line
  drawCircle(image, {2.0, 2.0}, 0.5, cv::Scalar(0, 255, 255));
  EXPECT_GT(image.image().at<cv::Vec3b>(20, 15)[1], 200);  // 5 pixels left of the centre
}

// A modeling after a few frames: an obstacle at (1.025, 0.025), a teammate, the robot at the
// centre looking ahead.
void observe(ObstacleMapModeling& m, FieldOfView& fov) {
  const CameraModel camera;
  fov = camera.fieldOfView({0.0, 0.4});
  m.updateTeammate(2, Pose2{-1.0, 1.0, 0.0}, 0.0, 0.9);
  for (int i = 0; i < 5; ++i) {
    CameraFrame f;
    f.time = i / 30.0;
    f.fieldOfView = fov;
    for (int k = -10; k <= 10; ++k) {
      const double angle = 0.02 * k;
      const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
      if (std::abs(k) <= 1) {
        f.scanlines.push_back({PerceptClass::Obstacle, 0.6 * dir, 1.025 * dir});
      } else {
        f.scanlines.push_back({PerceptClass::Free, 0.6 * dir, 2.5 * dir});
      }
    }
    RobotState s;
    s.time = f.time;
    m.update(f, s);
  }
}

TEST(MapRendering, Figure6_7PanelsSideBySide) {
  ObstacleMapModeling m;
  FieldOfView fov;
  observe(m, fov);
  ASSERT_NE(m.lastFieldOfView(), nullptr);
  EXPECT_EQ(m.lastFieldOfView()->corners[2], fov.corners[2]);
  FigureOverlay overlay;        // the modeling's last field of view
  overlay.perceptRays = false;  // checked below, they would cover the cells looked at
  const cv::Mat figure = renderFigure67(m, overlay, 3);
  // Four panels of 148·3 × 108·3 pixels and three gutters of 4.
  ASSERT_EQ(figure.cols, 4 * 444 + 3 * 4);
  ASSERT_EQ(figure.rows, 324);
  const std::string path = (tempDir() / "figure-6.7.png").string();
  ASSERT_TRUE(writeImage(figure, path));
  const cv::Mat read = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_EQ(read.cols, figure.cols);
  ASSERT_EQ(read.rows, figure.rows);
  // Pixel centre of a cell in panel k: x = k·448 + 3·i + 1, y = 3·(107 − j) + 1.
  const auto pixel = [&](int panel, int i, int j) {
    return read.at<cv::Vec3b>(3 * (107 - j) + 1, panel * 448 + 3 * i + 1);
  };
  // (a) ObstacleGridMap: the obstacle cell (94, 54) (centre (1.025, 0.025), next to the
  // percepts) is black, an unseen cell mid-grey.
  EXPECT_LT(pixel(0, 94, 54)[0], 40);
  EXPECT_EQ(pixel(0, 20, 10), cv::Vec3b(128, 128, 128));
  // (b) StaticMapObjectList: the own goal is black; (c) dynamic list: the teammate is dark;
  // the obstacle is in neither.
  EXPECT_EQ(pixel(1, 5, 54), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(pixel(1, 94, 54), cv::Vec3b(128, 128, 128));
  EXPECT_LT(pixel(2, 54, 74)[0], 60);  // teammate cell (−1.025, 1.025)
  EXPECT_EQ(pixel(2, 5, 54), cv::Vec3b(128, 128, 128));
  // (d) OccupancyGridMap: all of them.
  EXPECT_LT(pixel(3, 94, 54)[0], 40);
  EXPECT_EQ(pixel(3, 5, 54), cv::Vec3b(0, 0, 0));
  EXPECT_LT(pixel(3, 54, 74)[0], 60);
  // The robot overlay (red) sits at the centre of every panel.
  bool red = false;
  for (int dy = -8; dy <= 8 && !red; ++dy) {
    for (int dx = -8; dx <= 8 && !red; ++dx) {
      const cv::Vec3b v = read.at<cv::Vec3b>(162 + dy, 3 * 448 + 222 + dx);
      red = v[2] > 200 && v[0] < 80 && v[1] < 80;
    }
  }
  EXPECT_TRUE(red);

  // With the percept rays: green beams (5.2's colours) appear in panels (a) and (d) only.
  overlay.perceptRays = true;
  const cv::Mat rays = renderFigure67(m, overlay, 3);
  ASSERT_TRUE(writeImage(rays, (tempDir() / "figure-6.7-rays.png").string()));
  const auto greenPixels = [&](int panel) {
    int n = 0;
    for (int y = 0; y < rays.rows; ++y) {
      for (int x = panel * 448; x < panel * 448 + 444; ++x) {
        const cv::Vec3b v = rays.at<cv::Vec3b>(y, x);
        n += (v[1] > 150 && v[0] < 140 && v[2] < 140) ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_GT(greenPixels(0), 100);
  EXPECT_GT(greenPixels(3), 100);
  EXPECT_EQ(greenPixels(1), 0);
  EXPECT_EQ(greenPixels(2), 0);
}

TEST(MapServerExport, PgmAndYamlAsMapServerReadsThem) {
  ObstacleMapModeling m;
  FieldOfView fov;
  observe(m, fov);
  const std::filesystem::path yamlPath = tempDir() / "occupancy.yaml";
  ASSERT_FALSE(saveMapServer(m.occupancyMap(), yamlPath));

  std::ifstream yaml(yamlPath);
  std::stringstream text;
  text << yaml.rdbuf();
  EXPECT_NE(text.str().find("image: occupancy.pgm\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("resolution: 0.05\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("origin: [-3.7, -2.7, 0]\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("occupied_thresh: 0.55\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("free_thresh: 0.45\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("negate: 0\n"), std::string::npos) << text.str();

  // Read back by map_server's own rules: every cell gets gridgaze's classification (100
  // occupied, 0 free, -1 unknown), except within one grey level of a threshold.
  const auto loaded = loadMapServer(yamlPath);
  ASSERT_TRUE(std::holds_alternative<MapServerMap>(loaded)) << std::get<std::string>(loaded);
  const MapServerMap& read = std::get<MapServerMap>(loaded);
  EXPECT_EQ(read.width, 148);
  EXPECT_EQ(read.height, 108);
  EXPECT_DOUBLE_EQ(read.resolution, 0.05);
  EXPECT_DOUBLE_EQ(read.originX, -3.7);
  EXPECT_DOUBLE_EQ(read.originY, -2.7);
  int checked = 0;
  int occupied = 0;
  int free = 0;
  for (int j = 0; j < 108; ++j) {
    for (int i = 0; i < 148; ++i) {
      const float p = m.occupancyMap().cell(i, j).getValue();
      if (std::abs(p - 0.55F) < 1.0F / 255.0F || std::abs(p - 0.45F) < 1.0F / 255.0F) {
        continue;
      }
      const std::int8_t expected = p > kOccupiedThreshold ? 100 : p < kFreeThreshold ? 0 : -1;
      ASSERT_EQ(read.at(i, j), expected) << i << ", " << j << ": p = " << p;
      occupied += expected == 100 ? 1 : 0;
      free += expected == 0 ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
  EXPECT_GT(occupied, 0);
  EXPECT_GT(free, 100);
  EXPECT_EQ(mapServerPixel(0.5F), 128);  // (255 − 128)/255 = 0.498: unknown
  EXPECT_EQ(mapServerPixel(1.0F), 0);
  EXPECT_EQ(mapServerPixel(0.0F), 255);
  // A directory that does not exist is reported, not thrown.
  EXPECT_TRUE(saveMapServer(m.occupancyMap(), tempDir() / "missing" / "x.yaml"));
}

// map_server's rules on a hand-made 4 × 1 image, pixels 0, 100, 200, 255 (occupancy 1 − v/255 =
// 1, 0.608, 0.216, 0; negate: v/255 = 0, 0.392, 0.784, 1), thresholds 0.65 and 0.25:
//   trinary: 100, -1, 0, 0    negate: 0, -1, 100, 100
//   scale:   100, rint((0.6078 − 0.25)/0.4 · 100) = rint(89.46) = 89, 0, 0
//   raw:     round(255 · v/255) = v within 0..100: 0, 100, -1, -1
TEST(MapServerExport, LoaderFollowsMapServersRules) {
  const cv::Mat image = (cv::Mat_<unsigned char>(1, 4) << 0, 100, 200, 255);
  ASSERT_TRUE(cv::imwrite((tempDir() / "rules.pgm").string(), image));
  const auto load = [&](const std::string& mode, int negate) {
    const std::filesystem::path yaml = tempDir() / ("rules-" + mode + ".yaml");
    std::ofstream(yaml) << "image: rules.pgm\nmode: " << mode
                        << "\nresolution: 0.1\norigin: [1.0, -2.0, 0.5]\nnegate: " << negate
                        << "\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
    const auto loaded = loadMapServer(yaml);
    EXPECT_TRUE(std::holds_alternative<MapServerMap>(loaded));
    return std::get<MapServerMap>(loaded).data;
  };
  EXPECT_EQ(load("trinary", 0), (std::vector<std::int8_t>{100, -1, 0, 0}));
  EXPECT_EQ(load("trinary", 1), (std::vector<std::int8_t>{0, -1, 100, 100}));
  EXPECT_EQ(load("scale", 0), (std::vector<std::int8_t>{100, 89, 0, 0}));
  EXPECT_EQ(load("raw", 0), (std::vector<std::int8_t>{0, 100, -1, -1}));
  // A YAML without what map_server requires, or naming no image, is refused with the reason.
  std::ofstream(tempDir() / "bad.yaml") << "image: rules.pgm\nresolution: 0.1\n";
  const auto bad = loadMapServer(tempDir() / "bad.yaml");
  ASSERT_TRUE(std::holds_alternative<std::string>(bad));
  EXPECT_NE(std::get<std::string>(bad).find("no 'origin'"), std::string::npos);
  std::ofstream(tempDir() / "noimage.yaml")
      << "image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  const auto missing = loadMapServer(tempDir() / "noimage.yaml");
  ASSERT_TRUE(std::holds_alternative<std::string>(missing));
  EXPECT_NE(std::get<std::string>(missing).find("none.pgm"), std::string::npos);
}

TEST(MapRendering, InfernoColourMapAtItsStopsAndBetween) {
  // Stops (RGB) 0: (0, 0, 4), 7: (252, 255, 164); t = 0.5 is u = 3.5, half way between stop 3
  // (159, 42, 99) and stop 4 (212, 72, 66): (185.5, 57, 82.5) -> lround (186, 57, 83). BGR out.
  EXPECT_EQ(infernoColour(0.0F), cv::Vec3b(4, 0, 0));
  EXPECT_EQ(infernoColour(1.0F), cv::Vec3b(164, 255, 252));
  EXPECT_EQ(infernoColour(0.5F), cv::Vec3b(83, 57, 186));
  EXPECT_EQ(infernoColour(-1.0F), infernoColour(0.0F));  // clamped
  EXPECT_EQ(infernoColour(std::nanf("")), infernoColour(0.0F));
}

TEST(MapRendering, EntropyPictureScaleBarAndLegend) {
  // 2 x 1 cells of 0.25 m: 0 bits and 3 bits, drawn up to 1.5 bits (3 clamps to the top colour).
  const GridMapBase geometry(2, 1, 0.25, Eigen::Isometry2d::Identity());
  const std::vector<float> bits{0.0F, 3.0F};
  MapImage image = renderValuesColour(bits, geometry, 1.5F, 40);
  ASSERT_EQ(image.image().cols, 80);
  ASSERT_EQ(image.image().rows, 40);
  EXPECT_EQ(image.image().at<cv::Vec3b>(20, 10), infernoColour(0.0F));
  EXPECT_EQ(image.image().at<cv::Vec3b>(20, 70), infernoColour(1.0F));
  EXPECT_EQ(
      renderValuesColour(std::vector<float>{1.0F}, geometry, 1.5F, 1).image().at<cv::Vec3b>(0, 0),
      cv::Vec3b(255, 0, 255));  // one value for two cells: magenta
  // 40 pixels per 0.25 m cell: 160 pixels per metre; a 0.25 m bar is 40 pixels from x = 10, its
  // white core on row rows - 10.
  drawScaleBar(image, 0.25);
  EXPECT_EQ(image.image().at<cv::Vec3b>(30, 30), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(image.image().at<cv::Vec3b>(30, 50), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(image.image().at<cv::Vec3b>(30, 9), cv::Vec3b(0, 0, 0));  // its black border
  RobotOverlay overlay;
  overlay.gazeTarget = Eigen::Vector2d(0.25, 0.125);
  drawRobotOverlay(image, overlay);
  // The cross's centre: world (0.25, 0.125) is pixel (40, 20); green (anti-aliased).
  const cv::Vec3b centre = image.image().at<cv::Vec3b>(20, 40);
  EXPECT_GT(centre[1], 150);
  EXPECT_LT(centre[2], 80);
  const cv::Mat legend = withLegend(image, ColourBar::Entropy, 1.5F, overlay);
  EXPECT_EQ(legend.rows, 40 + 44);  // the strip below the picture
  EXPECT_EQ(legend.cols, 360);      // at least wide enough for the bar and the key
  // The bar: 128 pixels from x = 60, 4 pixels below the picture; its left end is t = 0.
  EXPECT_EQ(legend.at<cv::Vec3b>(40 + 5, 60), infernoColour(0.0F));
  EXPECT_EQ(legend.at<cv::Vec3b>(40 + 5, 60 + 127), infernoColour(1.0F));
}

}  // namespace
}  // namespace grid
