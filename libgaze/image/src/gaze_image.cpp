#include "gaze/gaze_image.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace gaze {
namespace {

// An arc of `radius` about the robot from bearing a to b (robot frame), into world points.
void appendArc(std::vector<Eigen::Vector2d>& out, const Eigen::Isometry2d& worldTrobot,
               double radius, double from, double to) {
  const int steps = std::max(2, static_cast<int>(std::abs(to - from) / 0.05));
  for (int i = 0; i <= steps; ++i) {
    const double a = from + (to - from) * i / steps;
    out.push_back(worldTrobot * Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a)));
  }
}

// The region where a weight is above 0 (robot frame, into world points): bearings within
// ±halfAngle of `centre`, distances in [inner, outer]. A half angle of π or more is a full ring.
std::vector<Eigen::Vector2d> sector(const Eigen::Isometry2d& worldTrobot, double centre,
                                    double halfAngle, double inner, double outer) {
  std::vector<Eigen::Vector2d> points;
  if (halfAngle >= std::numbers::pi) {
    appendArc(points, worldTrobot, outer, -std::numbers::pi, std::numbers::pi);
    return points;
  }
  appendArc(points, worldTrobot, outer, centre - halfAngle, centre + halfAngle);
  if (inner > 0.0) {
    appendArc(points, worldTrobot, inner, centre + halfAngle, centre - halfAngle);
  } else {
    points.push_back(worldTrobot * Eigen::Vector2d::Zero());
  }
  return points;
}

void drawEllipse(grid::MapImage& image, const grid::Ellipse& e, const cv::Scalar& colour,
                 int thickness) {
  std::vector<Eigen::Vector2d> points;
  const Eigen::Rotation2Dd rotation(e.angle);
  for (int i = 0; i < 48; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 48;
    points.push_back(e.centre + rotation * Eigen::Vector2d(e.semiAxes.x() * std::cos(a),
                                                           e.semiAxes.y() * std::sin(a)));
  }
  grid::drawPolygon(image, points, colour, thickness, true);
}

}  // namespace

grid::MapImage renderEntropyMap(const EntropyGridMap& map, const GazePictureOptions& options) {
  grid::MapImage image =
      grid::renderMap(map, grid::GreyScale{options.maxBits, 0.0F}, options.pixelsPerCell);
  if (options.fieldLines && options.field != nullptr) {
    grid::drawFieldLines(image, *options.field);
  }
  if (!options.caption.empty()) {
    grid::drawCaption(image, options.caption);
  }
  return image;
}

void drawGazeOverlay(grid::MapImage& image, const GazeDecision& decision,
                     const grid::HeadState& head, const grid::CameraModel& camera,
                     const GazePictureOptions& options) {
  const SearchSpace& space = decision.space;
  const Eigen::Isometry2d worldTrobot = space.robotPose().transform();
  if (options.searchSpace) {
    grid::drawPolygon(
        image,
        sector(worldTrobot, 0.0, space.limits().openingAngle, 0.0, space.limits().maxDistance),
        colours::kSearchSpace, 1, true);
  }
  if (options.costRegion) {
    const double c = space.focusDistance();
    grid::drawPolygon(image,
                      sector(worldTrobot, space.focusBearing(), space.limits().costMaxAngle,
                             std::max(0.0, c - space.limits().costMaxDistance),
                             c + space.limits().costMaxDistance),
                      colours::kCost, 1, true);
  }
  if (options.robot) {
    grid::drawRobot(image, space.robotPose());
  }
  const int r = std::max(2, options.pixelsPerCell);
  if (options.particles) {
    for (const GazeCandidate& c : decision.candidates) {
      if (options.views) {
        drawEllipse(image, c.view, colours::kView, 1);
      }
      grid::drawPoint(image, c.world, colours::kParticle, r);
    }
  }
  if (!decision.candidates.empty()) {
    const GazeCandidate& best = decision.candidates.front();
    if (options.bestView) {
      drawEllipse(image, best.view, colours::kBest, 1);
    }
    grid::drawPoint(image, best.world, colours::kBest, r + 1);
  }
  // The current focus: where the image centre is now (figure 6.9's red dot).
  const Eigen::Vector2d focus =
      worldTrobot * camera.groundPointClipped({head.pan, head.tilt}, 0.0, 0.0);
  grid::drawPoint(image, focus, colours::kFocus, r + 1);
  if (!options.caption.empty()) {
    grid::drawCaption(image, options.caption);
  }
}

cv::Mat renderGazePicture(const ActiveGazeControl& control, const grid::HeadState& head,
                          const GazePictureOptions& options) {
  GazePictureOptions mapOptions = options;
  mapOptions.caption.clear();
  grid::MapImage image = renderEntropyMap(control.entropyMap(), mapOptions);
  drawGazeOverlay(image, control.decision(), head, control.camera(), options);
  return image.image();
}

cv::Mat renderFigure69(const grid::GridMapBase& geometry, const EntropySources& sources,
                       const EntropyMapOptions& options, const GazePictureOptions& picture) {
  struct Panel {
    const char* caption;
    bool obstacles;
    bool statics;
    bool dynamics;
  };
  std::vector<cv::Mat> images;
  if (sources.obstacles != nullptr) {
    grid::MapImage obstacles =
        grid::renderMap(*sources.obstacles, grid::GreyScale{}, picture.pixelsPerCell);
    grid::drawCaption(obstacles, "(b) ObstacleGridMap");
    images.push_back(obstacles.image());
  }
  const Panel panels[] = {{"(c) ObstacleGridMap entropy", true, false, false},
                          {"(d) StaticMapObjectList", false, true, false},
                          {"(e) DynamicMapObjectList", false, false, true},
                          {"(f) EntropyGridMap", true, true, true}};
  for (const Panel& p : panels) {
    EntropyMapOptions o = options;
    o.addObstaclesMap = options.addObstaclesMap && p.obstacles;
    o.addStaticModel = options.addStaticModel && p.statics;
    o.addDynamicModel = options.addDynamicModel && p.dynamics;
    EntropySources s = sources;
    if (!(p.obstacles && p.statics && p.dynamics)) {
      s.inhibition = nullptr;  // the marks belong to the sum only
    }
    EntropyGridMap map(geometry);
    map.build(s, o);
    GazePictureOptions po = picture;
    po.caption = p.caption;
    images.push_back(renderEntropyMap(map, po).image());
  }
  cv::Mat out;
  cv::hconcat(images, out);
  return out;
}

}  // namespace gaze
