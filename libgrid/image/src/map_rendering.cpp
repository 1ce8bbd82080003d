#include "grid/map_rendering.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "grid/maps.hpp"
#include "grid/obstacle_map_modeling.hpp"

namespace grid {
namespace {

cv::Point rounded(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

}  // namespace

MapImage::MapImage(const GridMapBase& geometry, int pixelsPerCell, cv::Mat image)
    : geometry_(geometry), pixelsPerCell_(std::max(pixelsPerCell, 1)), image_(std::move(image)) {}

cv::Point2d MapImage::toPixel(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d cells = geometry_.worldToMapCells(world);
  return {cells.x() * pixelsPerCell_, (geometry_.sizeY() - cells.y()) * pixelsPerCell_};
}

double MapImage::toPixels(double metres) const {
  return metres / geometry_.resolution() * pixelsPerCell_;
}

MapImage renderValues(std::span<const float> values, const GridMapBase& geometry,
                      const GreyScale& scale, int pixelsPerCell) {
  const int ppc = std::max(pixelsPerCell, 1);
  const int width = geometry.sizeX();
  const int height = geometry.sizeY();
  cv::Mat grey(height, width, CV_8UC3, cv::Scalar(255, 0, 255));
  const float range = scale.white - scale.black;
  if (values.size() == geometry.cellCount() && range != 0.0F) {
    for (int y = 0; y < height; ++y) {
      auto* row = grey.ptr<cv::Vec3b>(height - 1 - y);
      for (int x = 0; x < width; ++x) {
        const float v = values[geometry.linearIndex(x, y)];
        if (!std::isfinite(v)) {
          continue;  // stays magenta
        }
        const float t = std::clamp((v - scale.black) / range, 0.0F, 1.0F);
        const auto g = static_cast<unsigned char>(std::lround(255.0F * t));
        row[x] = cv::Vec3b(g, g, g);
      }
    }
  }
  cv::Mat image;
  cv::resize(grey, image, cv::Size(width * ppc, height * ppc), 0.0, 0.0, cv::INTER_NEAREST);
  return MapImage(geometry, ppc, image);
}

cv::Vec3b infernoColour(float t) {
  // Eight stops of matplotlib's inferno (RGB), linearly interpolated.
  static constexpr std::array<std::array<float, 3>, 8> kStops{{{0, 0, 4},
                                                               {40, 11, 84},
                                                               {101, 21, 110},
                                                               {159, 42, 99},
                                                               {212, 72, 66},
                                                               {245, 125, 21},
                                                               {250, 193, 39},
                                                               {252, 255, 164}}};
  const float u = (std::isfinite(t) ? std::clamp(t, 0.0F, 1.0F) : 0.0F) * (kStops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(u), kStops.size() - 2);
  const float f = u - static_cast<float>(i);
  auto channel = [&](std::size_t c) {
    return static_cast<unsigned char>(
        std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  };
  return {channel(2), channel(1), channel(0)};
}

MapImage renderValuesColour(std::span<const float> values, const GridMapBase& geometry,
                            float maxValue, int pixelsPerCell) {
  const int ppc = std::max(pixelsPerCell, 1);
  const int width = geometry.sizeX();
  const int height = geometry.sizeY();
  cv::Mat cells(height, width, CV_8UC3, cv::Scalar(255, 0, 255));
  if (values.size() == geometry.cellCount() && maxValue > 0.0F) {
    for (int y = 0; y < height; ++y) {
      auto* row = cells.ptr<cv::Vec3b>(height - 1 - y);
      for (int x = 0; x < width; ++x) {
        const float v = values[geometry.linearIndex(x, y)];
        if (std::isfinite(v)) {
          row[x] = infernoColour(v / maxValue);
        }
      }
    }
  }
  cv::Mat image;
  cv::resize(cells, image, cv::Size(width * ppc, height * ppc), 0.0, 0.0, cv::INTER_NEAREST);
  return MapImage(geometry, ppc, image);
}

MapImage renderObjectList(const MapObjectList& list, const GridMapBase& geometry,
                          int pixelsPerCell) {
  OccupancyGridMap map(geometry);
  list.drawInto(map);
  return renderMap(map, GreyScale{}, pixelsPerCell);
}

void drawPoint(MapImage& image, const Eigen::Vector2d& world, const cv::Scalar& colour,
               int radiusPixels) {
  cv::circle(image.image(), rounded(image.toPixel(world)), std::max(radiusPixels, 1), colour,
             cv::FILLED, cv::LINE_AA);
}

void drawPolygon(MapImage& image, std::span<const Eigen::Vector2d> world, const cv::Scalar& colour,
                 int thickness, bool closed) {
  if (world.size() < 2) {
    return;
  }
  std::vector<cv::Point> points;
  points.reserve(world.size());
  for (const Eigen::Vector2d& w : world) {
    points.push_back(rounded(image.toPixel(w)));
  }
  cv::polylines(image.image(), points, closed, colour, std::max(thickness, 1), cv::LINE_AA);
}

void drawRay(MapImage& image, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
             const cv::Scalar& colour, int thickness) {
  cv::line(image.image(), rounded(image.toPixel(from)), rounded(image.toPixel(to)), colour,
           std::max(thickness, 1), cv::LINE_AA);
}

void drawCircle(MapImage& image, const Eigen::Vector2d& centre, double radius,
                const cv::Scalar& colour, int thickness) {
  const int r = std::max(1, static_cast<int>(std::lround(image.toPixels(radius))));
  cv::circle(image.image(), rounded(image.toPixel(centre)), r, colour, thickness, cv::LINE_AA);
}

void drawRobot(MapImage& image, const Pose2& worldTrobot, double radius, const cv::Scalar& colour) {
  drawCircle(image, worldTrobot.position(), radius, colour, 2);
  const Eigen::Vector2d tip =
      worldTrobot.position() +
      radius * Eigen::Vector2d(std::cos(worldTrobot.theta), std::sin(worldTrobot.theta));
  drawRay(image, worldTrobot.position(), tip, colour, 2);
}

void drawFieldOfView(MapImage& image, const FieldOfView& fov, const Pose2& worldTrobot,
                     const cv::Scalar& colour) {
  const Eigen::Isometry2d t = worldTrobot.transform();
  std::array<Eigen::Vector2d, 4> corners;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    corners[i] = t * fov.corners[i];
  }
  drawPolygon(image, corners, colour, 2, true);
}

void drawPerceptRays(MapImage& image, std::span<const ScanlineDecision> decisions) {
  for (const ScanlineDecision& d : decisions) {
    switch (d.use) {
      case PerceptUse::Obstacle:
        if (d.beamDrawn) {
          drawRay(image, d.beamStart, d.beamEnd, colours::kObstacleRay);
        }
        drawPoint(image, d.point, colours::kObstaclePoint, 2);
        break;
      case PerceptUse::TooFar:
      case PerceptUse::Hidden:
      case PerceptUse::Uncertain:
        if (d.beamDrawn) {
          drawRay(image, d.beamStart, d.beamEnd, colours::kObstacleRay);
        }
        drawPoint(image, d.point, colours::kObstaclePoint, 1);
        break;
      case PerceptUse::Free:
        if (d.beamDrawn) {
          drawRay(image, d.beamStart, d.beamEnd, colours::kFreeRay);
        }
        break;
      case PerceptUse::Outlier:
        drawPoint(image, d.point, colours::kOutlier, 3);
        break;
      case PerceptUse::Partial:
        drawPoint(image, d.point, colours::kPartial, 3);
        break;
    }
  }
}

void drawFieldLines(MapImage& image, const FieldGeometry& field, const cv::Scalar& colour) {
  const FieldDimensions& d = field.dimensions();
  const double hx = 0.5 * d.fieldLength;
  const double hy = 0.5 * d.fieldWidth;
  const std::array<Eigen::Vector2d, 4> outline{Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                                               Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)};
  drawPolygon(image, outline, colour, 1, true);
  drawRay(image, {0.0, -hy}, {0.0, hy}, colour);
  drawCircle(image, Eigen::Vector2d::Zero(), 0.5 * d.centreCircleDiameter, colour);
  for (const double side : {-1.0, 1.0}) {
    const double x0 = side * hx;
    const double x1 = side * (hx - d.goalAreaLength);
    const double ay = 0.5 * d.goalAreaWidth;
    const std::array<Eigen::Vector2d, 4> area{Eigen::Vector2d(x0, -ay), Eigen::Vector2d(x1, -ay),
                                              Eigen::Vector2d(x1, ay), Eigen::Vector2d(x0, ay)};
    drawPolygon(image, area, colour, 1, false);
  }
}

void drawCaption(MapImage& image, const std::string& text) {
  const cv::Point origin(6, 18);
  cv::putText(image.image(), text, origin, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255),
              3, cv::LINE_AA);
  cv::putText(image.image(), text, origin, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

void drawBall(MapImage& image, const Eigen::Vector2d& world, const cv::Scalar& colour,
              bool filled) {
  const int r = std::max(3, static_cast<int>(std::lround(image.toPixels(0.5 * kBallDiameter))));
  cv::circle(image.image(), rounded(image.toPixel(world)), r, colour, filled ? cv::FILLED : 2,
             cv::LINE_AA);
}

void drawGazeTarget(MapImage& image, const Eigen::Vector2d& world, const cv::Scalar& colour) {
  const double d = 0.1;
  drawRay(image, world + Eigen::Vector2d(-d, -d), world + Eigen::Vector2d(d, d), colour, 2);
  drawRay(image, world + Eigen::Vector2d(-d, d), world + Eigen::Vector2d(d, -d), colour, 2);
}

void drawScaleBar(MapImage& image, double metres) {
  const int length = static_cast<int>(std::lround(image.toPixels(metres)));
  const int y = image.image().rows - 10;
  cv::rectangle(image.image(), cv::Point(8, y - 3), cv::Point(12 + length, y + 3),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::rectangle(image.image(), cv::Point(10, y - 1), cv::Point(10 + length, y + 1),
                cv::Scalar(255, 255, 255), cv::FILLED);
  std::ostringstream label;
  label << metres << " m";
  cv::putText(image.image(), label.str(), cv::Point(18 + length, y + 5), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image.image(), label.str(), cv::Point(18 + length, y + 5), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void drawRobotOverlay(MapImage& image, const RobotOverlay& overlay) {
  for (const Eigen::Vector2d& t : overlay.teammates) {
    drawCircle(image, t, 0.2, colours::kTeammate, 2);
  }
  for (const Eigen::Vector2d& o : overlay.opponents) {
    drawCircle(image, o, 0.2, colours::kOpponent, 2);
  }
  if (overlay.truth) {
    drawRobot(image, *overlay.truth, 0.2, colours::kTruth);
  }
  if (overlay.estimate) {
    drawRobot(image, *overlay.estimate, 0.2, colours::kRobot);
  }
  if (overlay.ballTruth) {
    drawBall(image, *overlay.ballTruth, colours::kTruth, false);
  }
  if (overlay.ball) {
    drawBall(image, *overlay.ball);
  }
  if (overlay.gazeTarget) {
    drawGazeTarget(image, *overlay.gazeTarget);
  }
}

cv::Mat withLegend(const MapImage& image, ColourBar bar, float maxValue,
                   const RobotOverlay& overlay) {
  const cv::Mat& picture = image.image();
  constexpr int kStrip = 44;
  cv::Mat out(picture.rows + kStrip, std::max(picture.cols, 360), CV_8UC3,
              cv::Scalar(255, 255, 255));
  picture.copyTo(out(cv::Rect(0, 0, picture.cols, picture.rows)));
  const int top = picture.rows + 4;
  const cv::Scalar ink(0, 0, 0);
  auto text = [&](const std::string& s, int x, int y) {
    cv::putText(out, s, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 0.4, ink, 1, cv::LINE_AA);
  };
  // The colour bar, 128 pixels from x = 60 (room for its low end's label), and its end values.
  constexpr int kBar = 128;
  constexpr int kBarX = 60;
  for (int x = 0; x < kBar; ++x) {
    const float t = static_cast<float>(x) / (kBar - 1);
    cv::Vec3b c;
    if (bar == ColourBar::Occupancy) {
      const auto g = static_cast<unsigned char>(std::lround(255.0F * (1.0F - t)));
      c = {g, g, g};
    } else {
      c = infernoColour(t);
    }
    cv::line(out, cv::Point(kBarX + x, top), cv::Point(kBarX + x, top + 10),
             cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(out, cv::Point(kBarX - 1, top - 1), cv::Point(kBarX + kBar, top + 11), ink);
  std::ostringstream high;
  if (bar == ColourBar::Occupancy) {
    high << "1 occupied (0.5 unknown)";
  } else {
    high << maxValue << " bits and more";
  }
  text(bar == ColourBar::Occupancy ? "free 0" : "0", 4, top + 10);
  text(high.str(), kBarX + 6 + kBar, top + 10);
  // The key of the overlays that are drawn.
  int x = 4;
  const int y = top + 30;
  auto key = [&](const cv::Scalar& colour, const std::string& label) {
    cv::circle(out, cv::Point(x + 5, y - 4), 5, colour, cv::FILLED, cv::LINE_AA);
    text(label, x + 14, y);
    int baseline = 0;
    x += 26 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline).width;
  };
  key(colours::kFieldLines, "field lines");
  if (overlay.estimate) {
    key(colours::kRobot, "pose estimate");
  }
  if (overlay.truth || overlay.ballTruth) {
    key(colours::kTruth, "truth");
  }
  if (overlay.ball) {
    key(colours::kBall, "ball");
  }
  if (overlay.gazeTarget) {
    key(colours::kGazeTarget, "gaze target");
  }
  if (!overlay.teammates.empty()) {
    key(colours::kTeammate, "teammate");
  }
  if (!overlay.opponents.empty()) {
    key(colours::kOpponent, "opponent");
  }
  return out;
}

cv::Mat renderFigure67(const ObstacleMapModeling& modeling, const FigureOverlay& overlay,
                       int pixelsPerCell) {
  const GridMapBase& geometry = modeling.obstacleMap();
  std::array<MapImage, 4> panels{
      renderMap(modeling.obstacleMap(), GreyScale{}, pixelsPerCell),
      renderObjectList(modeling.staticObjects(), geometry, pixelsPerCell),
      renderObjectList(modeling.dynamicObjects(), geometry, pixelsPerCell),
      renderMap(modeling.occupancyMap(), GreyScale{}, pixelsPerCell)};
  const std::array<const char*, 4> captions{"(a) ObstacleGridMap", "(b) StaticMapObjectList",
                                            "(c) DynamicMapObjectList", "(d) OccupancyGridMap"};
  const RobotState* robot = modeling.lastRobotState();
  const FieldOfView* fov = overlay.fov != nullptr ? overlay.fov : modeling.lastFieldOfView();
  std::vector<cv::Mat> mats;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    MapImage& p = panels[i];
    if (overlay.fieldLines) {
      drawFieldLines(p, modeling.field());
    }
    if (overlay.perceptRays && (i == 0 || i == 3)) {
      drawPerceptRays(p, modeling.sensorModel().lastDecisions());
    }
    if (robot != nullptr) {
      if (overlay.fieldOfView && fov != nullptr) {
        drawFieldOfView(p, *fov, robot->pose);
      }
      if (overlay.robot) {
        drawRobot(p, robot->pose);
      }
    }
    drawCaption(p, captions[i]);
    mats.push_back(p.image());
    if (i + 1 < panels.size()) {
      mats.emplace_back(p.image().rows, 4, CV_8UC3, cv::Scalar(255, 255, 255));  // gutter
    }
  }
  cv::Mat figure;
  cv::hconcat(mats, figure);
  return figure;
}

bool writeImage(const cv::Mat& image, const std::string& path) {
  try {
    return cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace grid
