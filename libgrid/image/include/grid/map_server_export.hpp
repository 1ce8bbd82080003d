// Export of an OccupancyGridMap (thesis 6.2) as a ROS map_server pair: an 8-bit PGM and the YAML
// that names it with resolution, origin and thresholds, loadable by map_server / nav2 as is; and
// a loader that reads such a pair by map_server's own rules, so that the round trip is tested.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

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

// A map as nav2_map_server publishes it after loading a YAML and its image (map_io.cpp:
// loadMapYaml, loadMapFromFile): nav_msgs/OccupancyGrid's data, row-major from the origin cell
// (the image's lower-left pixel), -1 unknown, 0 free, 100 occupied (trinary) or 0..100 (scale).
struct MapServerMap {
  double resolution = 0.0;
  double originX = 0.0;  // m, world pose of the lower-left pixel's corner
  double originY = 0.0;
  double originYaw = 0.0;  // rad
  int width = 0;
  int height = 0;
  std::vector<std::int8_t> data;
  std::int8_t at(int x, int y) const {
    return data[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)];
  }
};

// Loads a map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh,
// mode trinary|scale|raw, default trinary) and its image as map_server does: a pixel's shade is
// the mean of its colour channels (in trinary mode with the opacity averaged in), occupancy is
// 1 − shade (negate 0) or shade; above occupied_thresh 100, below free_thresh 0, else unknown
// (trinary) or scaled linearly in between (scale; a transparent pixel unknown); raw takes
// round(255·shade) as is when within 0..100. Returns the reason when the files are unusable.
std::variant<MapServerMap, std::string> loadMapServer(const std::filesystem::path& yamlPath);

}  // namespace grid
