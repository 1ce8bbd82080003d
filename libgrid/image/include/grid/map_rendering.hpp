// Pictures of grid maps with OpenCV (thesis figures 6.5c, 6.7): any float grid as a grey image,
// overlays in world coordinates (points, polygons, rays, circles, the robot, its field of view,
// percept rays), and the figure 6.7 panel of ObstacleGridMap, both object lists and
// OccupancyGridMap side by side.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grid/camera_sensor_model.hpp"
#include "grid/field_geometry.hpp"
#include "grid/frames.hpp"
#include "grid/grid_map.hpp"
#include "grid/map_object.hpp"
#include "grid/percepts.hpp"

namespace grid {

class ObstacleMapModeling;

// Picture pixels per map cell unless a caller asks otherwise: a 5 cm cell becomes 4 pixels, the
// 7.4 m × 5.4 m carpet a 592 × 432 picture.
inline constexpr int kDefaultPixelsPerCell = 4;

// A BGR picture of a map and the geometry to place world points on it. The map's y axis points
// up in the picture (cell row sizeY−1 is the top pixel row), as in the thesis' figures.
class MapImage {
 public:
  MapImage(const GridMapBase& geometry, int pixelsPerCell, cv::Mat image);

  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }
  const GridMapBase& geometry() const { return geometry_; }
  int pixelsPerCell() const { return pixelsPerCell_; }
  // Sub-pixel position of a world point (may lie outside the picture).
  cv::Point2d toPixel(const Eigen::Vector2d& world) const;
  // Metres to pixels.
  double toPixels(double metres) const;

 private:
  GridMapBase geometry_;
  int pixelsPerCell_;
  cv::Mat image_;
};

// Linear grey scale: `black` maps to 0, `white` to 255, values beyond are clamped. The default is
// the thesis' occupancy picture: p = 1 black (occupied), 0 white (free), 0.5 mid-grey (unknown).
// For an entropy map use e.g. {.black = 1.0F, .white = 0.0F} on bits (1 bit black).
struct GreyScale {
  float black = 1.0F;
  float white = 0.0F;
};

// The generic renderer: `values` row-major with x fastest (GridMap's storage order), one per
// cell of `geometry`. Non-finite values are drawn magenta so that they cannot pass unnoticed, and
// so is the whole picture when `values` does not have one value per cell.
MapImage renderValues(std::span<const float> values, const GridMapBase& geometry,
                      const GreyScale& scale = {}, int pixelsPerCell = kDefaultPixelsPerCell);

// Any GridMap through its cells' getValue().
template <GridCell Cell>
MapImage renderMap(const GridMap<Cell>& map, const GreyScale& scale = {},
                   int pixelsPerCell = kDefaultPixelsPerCell) {
  std::vector<float> values;
  values.reserve(map.cellCount());
  for (const Cell& c : map.cells()) {
    values.push_back(c.getValue());
  }
  return renderValues(values, map, scale, pixelsPerCell);
}

// A MapObjectList drawn alone into an unknown (0.5) OccupancyGridMap of `geometry`, with the
// list's own merge (figure 6.7b, c).
MapImage renderObjectList(const MapObjectList& list, const GridMapBase& geometry,
                          int pixelsPerCell = kDefaultPixelsPerCell);

// Colours (BGR) of the overlays.
namespace colours {
inline const cv::Scalar kRobot{0, 0, 255};          // red
inline const cv::Scalar kFieldOfView{0, 0, 200};    // dark red, as figure 6.5c's red box
inline const cv::Scalar kObstacleRay{0, 160, 0};    // green beam ...
inline const cv::Scalar kObstaclePoint{0, 0, 255};  // ... ending in a red percept (5.2)
inline const cv::Scalar kFreeRay{120, 200, 120};    // light green
inline const cv::Scalar kOutlier{255, 0, 255};      // magenta: refused by the filter
inline const cv::Scalar kPartial{0, 165, 255};      // orange (5.2)
inline const cv::Scalar kFieldLines{200, 150, 60};  // blue-ish
inline const cv::Scalar kTruth{255, 128, 0};        // ground truth outlines
inline const cv::Scalar kBall{0, 140, 255};         // orange: the ball (estimate)
inline const cv::Scalar kGazeTarget{0, 220, 0};     // green cross: where the head looks
inline const cv::Scalar kTeammate{255, 112, 48};    // blue
inline const cv::Scalar kOpponent{255, 0, 255};     // magenta
}  // namespace colours

// Colour pictures for maps whose values are not probabilities (the EntropyGridMap, issue 18):
// the inferno colour map (black, purple, orange, yellow-white), perceptually ordered and readable
// in grey print; `t` in [0, 1], BGR.
cv::Vec3b infernoColour(float t);
// `values` (row-major, x fastest) from 0 to `maxValue` through infernoColour; values above are
// clamped, non-finite values and a wrong value count drawn magenta as renderValues does.
MapImage renderValuesColour(std::span<const float> values, const GridMapBase& geometry,
                            float maxValue, int pixelsPerCell = kDefaultPixelsPerCell);

// Overlays in world coordinates.
void drawPoint(MapImage& image, const Eigen::Vector2d& world, const cv::Scalar& colour,
               int radiusPixels = 2);
void drawPolygon(MapImage& image, std::span<const Eigen::Vector2d> world, const cv::Scalar& colour,
                 int thickness = 1, bool closed = true);
void drawRay(MapImage& image, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
             const cv::Scalar& colour, int thickness = 1);
void drawCircle(MapImage& image, const Eigen::Vector2d& centre, double radius,
                const cv::Scalar& colour, int thickness = 1);
// A circle of the robot's radius with a line along its heading.
void drawRobot(MapImage& image, const Pose2& worldTrobot, double radius = 0.2,
               const cv::Scalar& colour = colours::kRobot);
// The projected field of view (robot frame corners) placed at the robot's pose.
void drawFieldOfView(MapImage& image, const FieldOfView& fov, const Pose2& worldTrobot,
                     const cv::Scalar& colour = colours::kFieldOfView);
// The percept rays of the last camera frame as the sensor model drew them (5.2's colours).
void drawPerceptRays(MapImage& image, std::span<const ScanlineDecision> decisions);
// Field lines and the carpet border.
void drawFieldLines(MapImage& image, const FieldGeometry& field,
                    const cv::Scalar& colour = colours::kFieldLines);
// A caption in the picture's top-left corner.
void drawCaption(MapImage& image, const std::string& text);
// The ball: a filled disc of kBallDiameter at least 3 pixels across (or a ring, e.g. the truth).
void drawBall(MapImage& image, const Eigen::Vector2d& world,
              const cv::Scalar& colour = colours::kBall, bool filled = true);
// The gaze target as a cross of ±0.1 m.
void drawGazeTarget(MapImage& image, const Eigen::Vector2d& world,
                    const cv::Scalar& colour = colours::kGazeTarget);
// A bar of `metres` with its length written beside it, in the picture's bottom-left corner.
void drawScaleBar(MapImage& image, double metres = 1.0);

// What a map picture of one robot shows over its map (gridgaze-team, gridgaze-eval; issue 18 item
// 4): each part only when known.
struct RobotOverlay {
  std::optional<Pose2> estimate;             // the robot's pose estimate (kRobot)
  std::optional<Pose2> truth;                // its true pose (kTruth), where the caller knows it
  std::optional<Eigen::Vector2d> ball;       // the ball estimate
  std::optional<Eigen::Vector2d> ballTruth;  // the true ball
  std::optional<Eigen::Vector2d> gazeTarget;
  std::vector<Eigen::Vector2d> teammates;
  std::vector<Eigen::Vector2d> opponents;
};
void drawRobotOverlay(MapImage& image, const RobotOverlay& overlay);

// The colour bar under a picture: a probability (white free to black occupied, renderValues'
// default) or an entropy in bits (infernoColour up to `maxValue`).
enum class ColourBar { Occupancy, Entropy };
// The picture with a legend strip below it: the colour bar with its end values, and a key of the
// overlay colours that `overlay` uses (estimate, truth, ball, gaze target, teammates, opponents).
cv::Mat withLegend(const MapImage& image, ColourBar bar, float maxValue,
                   const RobotOverlay& overlay);

// What figure 6.7 shows over the maps.
struct FigureOverlay {
  bool robot = true;        // the last robot pose
  bool fieldOfView = true;  // the last field of view
  bool perceptRays = true;  // the last frame's beams
  bool fieldLines = true;
  // Robot frame; null: the modeling's last field of view (ObstacleMapModeling::lastFieldOfView).
  const FieldOfView* fov = nullptr;
};

// Figure 6.7: (a) ObstacleGridMap, (b) StaticMapObjectList, (c) DynamicMapObjectList,
// (d) OccupancyGridMap, side by side, each captioned, the overlays on every panel.
cv::Mat renderFigure67(const ObstacleMapModeling& modeling, const FigureOverlay& overlay = {},
                       int pixelsPerCell = 3);

// PNG (or any format imgcodecs knows by the extension); false when writing failed.
bool writeImage(const cv::Mat& image, const std::string& path);

}  // namespace grid
