#include "grid/map_server_export.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <vector>

namespace grid {

unsigned char mapServerPixel(float occupancy) {
  const float p = std::isfinite(occupancy) ? std::clamp(occupancy, 0.0F, 1.0F) : kUnknown;
  return static_cast<unsigned char>(std::lround((1.0F - p) * 255.0F));
}

std::optional<std::string> saveMapServer(const OccupancyGridMap& map,
                                         const std::filesystem::path& yamlPath,
                                         const MapServerOptions& options) {
  std::filesystem::path pgmPath = yamlPath;
  pgmPath.replace_extension(".pgm");
  const int width = map.sizeX();
  const int height = map.sizeY();
  {
    // P5 by hand: binary PGM, maxval 255, rows from the top (highest y) down.
    std::ofstream pgm(pgmPath, std::ios::binary);
    if (!pgm) {
      return "cannot write " + pgmPath.string();
    }
    pgm << "P5\n# gridgaze OccupancyGridMap\n" << width << ' ' << height << "\n255\n";
    std::vector<char> row(static_cast<std::size_t>(width));
    for (int y = height - 1; y >= 0; --y) {
      for (int x = 0; x < width; ++x) {
        row[static_cast<std::size_t>(x)] =
            static_cast<char>(mapServerPixel(map.cell(x, y).getValue()));
      }
      pgm.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
    if (!pgm) {
      return "cannot write " + pgmPath.string();
    }
  }
  // The corner of cell (0, 0) in the world, and the map's rotation in it.
  const Eigen::Isometry2d& worldTmap = map.worldTmap();
  const Eigen::Vector2d origin = worldTmap.translation();
  const double yaw = Eigen::Rotation2Dd(worldTmap.rotation()).angle();
  std::ofstream yaml(yamlPath);
  if (!yaml) {
    return "cannot write " + yamlPath.string();
  }
  yaml << std::setprecision(9);
  yaml << "image: " << pgmPath.filename().string() << "\n"
       << "mode: trinary\n"
       << "resolution: " << map.resolution() << "\n"
       << "origin: [" << origin.x() << ", " << origin.y() << ", " << yaw << "]\n"
       << "negate: 0\n"
       << std::setprecision(6)  // the thresholds are floats: 0.55, not 0.550000012
       << "occupied_thresh: " << options.occupiedThreshold << "\n"
       << "free_thresh: " << options.freeThreshold << "\n";
  if (!yaml) {
    return "cannot write " + yamlPath.string();
  }
  return std::nullopt;
}

}  // namespace grid
