// Stricter measures of a map against the truth (issue 15 item 3), beside chapter 7's: phantoms at
// 0.15 m (three cells) as well as 7.2's 0.3 m, the smear (occupied area outside every obstacle's
// footprint grown by one cell), missed obstacles (objects the camera looked at for a second that
// the map does not hold), and the false rejections of the sensor model's two filters the thesis
// does not describe (min-occupied-count and the line-of-sight check, grid::CameraSensorModel),
// read from its per-scanline decisions against the world's truth of each scanline.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <map>
#include <span>
#include <vector>

#include "grid/camera_sensor_model.hpp"
#include "grid/mapping_parameters.hpp"
#include "grid/maps.hpp"
#include "world/obstacle_perceptor.hpp"
#include "world/world.hpp"

namespace eval {

// 7.2's phantom distance and ours: an occupied cell (p > 0.55) farther than this from every
// obstacle of the truth. 0.3 m is 7.2's reading (mapped_robot.hpp); 0.15 m is three cells, about
// the spread of a pole's Gaussian at rest (the 7.3 bound of a sharp percept is 0.1-0.15 m).
inline constexpr double kPhantomDistance = 0.3;         // m
inline constexpr double kStrictPhantomDistance = 0.15;  // m

// Signed distance (m) from `p` to the nearest obstacle of `objects` other than `self` (a
// WorldObject id or −1); `nearest` gets that object's id. Infinity without obstacles.
double distanceToObstacles(std::span<const world::WorldObject> objects, int self,
                           const Eigen::Vector2d& p, int* nearest = nullptr);

struct MapCheck {
  int occupied = 0;
  int phantoms = 0;        // farther than kPhantomDistance from every obstacle
  int strictPhantoms = 0;  // farther than kStrictPhantomDistance
  // Smear (cm²): the area of the occupied cells whose centre lies outside every obstacle's
  // footprint grown by one cell (Minkowski sum with a disc of the map's resolution), each cell
  // counted whole (25 cm² at 5 cm).
  double smearArea = 0.0;
};
// Every occupied cell of `map` against the obstacles of `objects` but `self`.
MapCheck checkMap(const grid::OccupancyGridMap& map, std::span<const world::WorldObject> objects,
                  int self);

// Missed obstacles. An object is looked at in a frame when a scanline's true ground point is a
// base point on it (world::ScanlineTruth::onBase: the camera saw where it stands) within the
// mapping's reach (max-obstacle-distance: farther base points are not drawn, by 6.1.6's d_max).
// At a sample it counts when it was looked at in frames totalling at least kLookedAtTime within
// the last max-age (so that it was seen since the map last forgot its cells), and it is missed
// when the map has no occupied cell within kMissDistance of its footprint. Judged: test objects
// (poles, pylons, boxes) and robots other than the mapping one; not the goals and field poles,
// which the StaticMapObjectList draws into every OccupancyGridMap.
inline constexpr double kLookedAtTime = 1.0;   // s
inline constexpr double kMissDistance = 0.15;  // m

struct MissedSummary {
  int counted = 0;         // (object, sample) pairs counted
  int missed = 0;          // of them, missed
  int objectsCounted = 0;  // objects counted in at least one sample
  int objectsMissed = 0;   // of them, missed in at least one sample
  double missedPercent() const { return counted > 0 ? 100.0 * missed / counted : 0.0; }
  MissedSummary& operator+=(const MissedSummary& o);
};

class MissedObstacles {
 public:
  // The robot whose map is judged, by its index in `world` (its own object is not judged);
  // `mapping` gives max-obstacle-distance (the reach) and max-age (the window).
  MissedObstacles(const world::World& world, std::size_t robot,
                  const grid::MappingParameters& mapping);
  // After each world step: the objects the robot's camera saw the base of.
  void frame(const world::World& world);
  // At a sample: the counted objects against `map`.
  void sample(const grid::OccupancyGridMap& map, const world::World& world);

  MissedSummary summary() const;

 private:
  std::size_t robot_;
  int self_;
  double frameDuration_;
  double reach_;                                // m
  double window_;                               // s
  std::map<int, std::deque<double>> lookedAt_;  // object id → times of the frames, in the window
  std::map<int, bool> everMissed_;              // object id → missed in some sample
  int counted_ = 0;
  int missed_ = 0;
};

// False rejections of the sensor model's filters: of the true base-point percepts of the frames
// the map was updated from, the share each filter refused. min-occupied-count and the
// line-of-sight check are not in the thesis (6.1.6 has the outlier filter only), which is beside
// them for comparison. A base point refused is a false rejection whatever the reason the filter
// had (a smeared Gaussian, a poorly localized robot, a nearer occupied cell).
struct FilterAudit {
  int basePoints = 0;   // obstacle percepts whose truth is a base point (onBase, not an outlier)
  int minOccupied = 0;  // refused by min-occupied-count (PerceptUse::Uncertain)
  int lineOfSight = 0;  // refused by the line-of-sight check (PerceptUse::Hidden)
  int outlier = 0;      // refused by the thesis' outlier filter (PerceptUse::Outlier)
  int unmatched = 0;    // frames whose decisions and truth did not line up (not counted)

  // One frame: the sensor model's decisions and the world's truth, scanline by scanline.
  void add(std::span<const grid::ScanlineDecision> decisions,
           std::span<const world::ScanlineTruth> truth);
  FilterAudit& operator+=(const FilterAudit& o);
  double minOccupiedPercent() const { return percentOf(minOccupied); }
  double lineOfSightPercent() const { return percentOf(lineOfSight); }
  double outlierPercent() const { return percentOf(outlier); }

 private:
  double percentOf(int n) const { return basePoints > 0 ? 100.0 * n / basePoints : 0.0; }
};

}  // namespace eval
