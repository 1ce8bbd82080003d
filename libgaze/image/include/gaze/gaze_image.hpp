// Pictures of active gaze control like thesis figures 6.9-6.11 (OpenCV, on grid_image): the
// EntropyGridMap in grey with particles, best candidate, focus and the search regions.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "gaze/active_gaze_control.hpp"
#include "gaze/entropy_grid_map.hpp"
#include "grid/field_geometry.hpp"
#include "grid/map_rendering.hpp"

namespace gaze {

namespace colours {
inline const cv::Scalar kParticle{0, 140, 255};    // orange (figure 6.11)
inline const cv::Scalar kBest{0, 190, 0};          // green
inline const cv::Scalar kFocus{0, 0, 255};         // red (figure 6.9)
inline const cv::Scalar kSearchSpace{255, 60, 0};  // blue (figure 6.10a)
inline const cv::Scalar kCost{0, 220, 255};        // yellow (figure 6.10b)
inline const cv::Scalar kView{160, 0, 160};        // FOVE ellipses
}  // namespace colours

struct GazePictureOptions {
  int pixelsPerCell = grid::kDefaultPixelsPerCell;
  float maxBits = 1.0F;  // drawn black; the thesis' 6.9f is "already clamped" too
  bool searchSpace = true;
  bool costRegion = true;
  bool particles = true;
  bool views = false;  // every candidate's approximated field of view
  bool bestView = true;
  bool robot = true;
  bool fieldLines = true;
  const grid::FieldGeometry* field = nullptr;  // for the field lines; none when null
  std::string caption;
};

// The entropy map alone in grey.
grid::MapImage renderEntropyMap(const EntropyGridMap& map, const GazePictureOptions& options = {});
// Figures 6.10/6.11 over a rendered map: regions, particles, best candidate, focus.
void drawGazeOverlay(grid::MapImage& image, const GazeDecision& decision,
                     const grid::HeadState& head, const grid::CameraModel& camera,
                     const GazePictureOptions& options = {});
// Both: the control's current entropy map with its last decision drawn over it.
cv::Mat renderGazePicture(const ActiveGazeControl& control, const grid::HeadState& head,
                          const GazePictureOptions& options = {});

// Figure 6.9 (b)-(f): the ObstacleGridMap, its entropy alone, the entropy of the
// StaticMapObjectList, of the DynamicMapObjectList, and the sum, side by side, from the sources
// and options the control would use (maps built here, in scratch EntropyGridMaps).
cv::Mat renderFigure69(const grid::GridMapBase& geometry, const EntropySources& sources,
                       const EntropyMapOptions& options, const GazePictureOptions& picture = {});

}  // namespace gaze
