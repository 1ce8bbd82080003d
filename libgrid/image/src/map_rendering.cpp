#include "grid/map_rendering.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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
