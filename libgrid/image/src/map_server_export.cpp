#include "grid/map_server_export.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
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
  // Rows from the top (highest y) down; OpenCV writes binary PGM (P5, maxval 255) by extension.
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    auto* row = image.ptr<unsigned char>(height - 1 - y);
    for (int x = 0; x < width; ++x) {
      row[x] = mapServerPixel(map.cell(x, y).getValue());
    }
  }
  try {
    if (!cv::imwrite(pgmPath.string(), image)) {
      return "cannot write " + pgmPath.string();
    }
  } catch (const cv::Exception& e) {
    return "cannot write " + pgmPath.string() + ": " + e.what();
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

namespace {

enum class MapMode { Trinary, Scale, Raw };

// One pixel as map_server turns it into an OccupancyGrid value (map_io.cpp, loadMapFromFile).
std::int8_t mapServerCell(const cv::Mat& image, int row, int column, MapMode mode, bool negate,
                          double occupiedThreshold, double freeThreshold) {
  const int channels = image.channels();
  const unsigned char* pixel = image.ptr<unsigned char>(row) + column * channels;
  const bool hasAlpha = channels == 2 || channels == 4;
  const int colours = hasAlpha ? channels - 1 : channels;
  double sum = 0.0;
  for (int c = 0; c < colours; ++c) {
    sum += pixel[c];
  }
  int counted = colours;
  const unsigned char alpha = hasAlpha ? pixel[channels - 1] : 255;
  if (mode == MapMode::Trinary && hasAlpha) {
    // map_server averages the opacity in with the colours in trinary mode.
    sum += alpha;
    ++counted;
  }
  const double shade = sum / counted / 255.0;
  const double occupancy = negate ? shade : 1.0 - shade;
  switch (mode) {
    case MapMode::Trinary:
      return occupiedThreshold < occupancy ? 100 : occupancy < freeThreshold ? 0 : -1;
    case MapMode::Scale:
      if (alpha != 255) {
        return -1;
      }
      if (occupiedThreshold < occupancy) {
        return 100;
      }
      if (occupancy < freeThreshold) {
        return 0;
      }
      return static_cast<std::int8_t>(
          std::rint((occupancy - freeThreshold) / (occupiedThreshold - freeThreshold) * 100.0));
    case MapMode::Raw: {
      const double percent = std::round(shade * 255.0);
      return percent >= 0.0 && percent <= 100.0 ? static_cast<std::int8_t>(percent) : -1;
    }
  }
  return -1;
}

}  // namespace

std::variant<MapServerMap, std::string> loadMapServer(const std::filesystem::path& yamlPath) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(yamlPath.string());
  } catch (const YAML::Exception& e) {
    return yamlPath.string() + ": " + e.what();
  }
  MapServerMap map;
  std::filesystem::path imagePath;
  MapMode mode = MapMode::Trinary;
  bool negate = false;
  double occupiedThreshold = 0.0;
  double freeThreshold = 0.0;
  try {
    for (const char* key :
         {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
      if (!yaml[key]) {
        return yamlPath.string() + ": no '" + key + "' (map_server requires it)";
      }
    }
    imagePath = yaml["image"].as<std::string>();
    if (imagePath.is_relative()) {
      imagePath = yamlPath.parent_path() / imagePath;
    }
    map.resolution = yaml["resolution"].as<double>();
    const auto origin = yaml["origin"].as<std::vector<double>>();
    if (origin.size() != 3) {
      return yamlPath.string() + ": 'origin' must be [x, y, yaw]";
    }
    map.originX = origin[0];
    map.originY = origin[1];
    map.originYaw = origin[2];
    negate = yaml["negate"].as<int>() != 0;
    occupiedThreshold = yaml["occupied_thresh"].as<double>();
    freeThreshold = yaml["free_thresh"].as<double>();
    if (yaml["mode"]) {
      const std::string name = yaml["mode"].as<std::string>();
      if (name == "trinary") {
        mode = MapMode::Trinary;
      } else if (name == "scale") {
        mode = MapMode::Scale;
      } else if (name == "raw") {
        mode = MapMode::Raw;
      } else {
        return yamlPath.string() + ": unknown mode '" + name + "' (trinary, scale or raw)";
      }
    }
  } catch (const YAML::Exception& e) {
    return yamlPath.string() + ": " + e.what();
  }
  if (!(map.resolution > 0.0)) {
    return yamlPath.string() + ": 'resolution' must be positive";
  }
  const cv::Mat image = cv::imread(imagePath.string(), cv::IMREAD_UNCHANGED);
  if (image.empty() || image.depth() != CV_8U) {
    return imagePath.string() + ": not an 8-bit image OpenCV can read";
  }
  map.width = image.cols;
  map.height = image.rows;
  map.data.resize(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height));
  for (int row = 0; row < image.rows; ++row) {
    for (int column = 0; column < image.cols; ++column) {
      // The image's top row is the map's last: data starts at the origin (lower-left) cell.
      map.data[static_cast<std::size_t>(map.height - 1 - row) *
                   static_cast<std::size_t>(map.width) +
               static_cast<std::size_t>(column)] =
          mapServerCell(image, row, column, mode, negate, occupiedThreshold, freeThreshold);
    }
  }
  return map;
}

}  // namespace grid
