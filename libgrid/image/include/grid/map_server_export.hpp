// Export of an OccupancyGridMap (thesis 6.2) as a ROS map_server pair: an 8-bit PGM and the YAML
// that names it with resolution, origin and thresholds, loadable by map_server / nav2 as is.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "grid/grid_cell.hpp"
#include "grid/maps.hpp"

namespace grid {

// map_server's trinary mode: a pixel stands for occupancy p = (255 − pixel)/255 (negate 0),
// above occupied_thresh it is occupied, below free_thresh free, else unknown. The thesis'
// thresholds of 7.3 by default, so that ROS classifies cells as gridgaze does; 0.5 (unknown)
// becomes pixel 128 (p = 0.498), which lies between them.
struct MapServerOptions {
  double occupiedThreshold = kOccupiedThreshold;
  double freeThreshold = kFreeThreshold;
};

// Writes `yamlPath` and, next to it, the PGM with the same stem. The picture's top row is the
// map's highest y; `origin` is the world pose of the lower-left pixel (the corner of cell (0, 0)).
// Returns the reason when a file could not be written.
std::optional<std::string> saveMapServer(const OccupancyGridMap& map,
                                         const std::filesystem::path& yamlPath,
                                         const MapServerOptions& options = {});

// The PGM pixel of an occupancy value (exposed for tests): round((1 − p)·255).
unsigned char mapServerPixel(float occupancy);

}  // namespace grid
