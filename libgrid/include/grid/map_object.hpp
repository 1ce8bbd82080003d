// Map objects (thesis 6.1.5): MapObjectModel holds what a model knows of an object, a
// MapObjectDrawing draws it into an occupancy map, an EntropyEstimator says how much there is
// to learn about it; MapObjectList keeps them by GUID (Static- and DynamicMapObjectList).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "grid/drawing_gaussian.hpp"
#include "grid/drawing_options.hpp"
#include "grid/drawing_rectangle.hpp"
#include "grid/field_geometry.hpp"
#include "grid/maps.hpp"

namespace grid {

using Guid = std::uint64_t;

// What an object is, so that priorities (table 6.2) and pictures can tell them apart.
enum class MapObjectKind : std::uint8_t {
  Ball,
  Teammate,
  Opponent,
  Goal,
  Pole,
  LineCrossing,
  TeamShare,
  Obstacle,
};
const char* toString(MapObjectKind kind);

// The data container of 6.1.5 (world frame, SI units). `size` is the diameter for round
// objects, (length, width) for rectangles. When no covariance is given, one is generated as
// 6.1.4 describes (6.22-6.24) from the size, the uncertainty stretch (a, b) and orientation.
struct MapObjectModel {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double orientation = 0.0;
  Eigen::Vector2d size = Eigen::Vector2d(0.2, 0.2);
  double confidence = 1.0;  // [0, 1]
  std::optional<Eigen::Matrix2d> covariance;
  // Stretch factors (a, b) of 6.22 for the generated covariance: σ = (d·a, d·b). 0.5 makes the
  // one-σ ellipse the object's own footprint.
  Eigen::Vector2d uncertaintyStretch = Eigen::Vector2d(0.5, 0.5);
  double time = 0.0;  // source time of the data (s)

  Eigen::Matrix2d effectiveCovariance() const;
  bool isFinite() const;
};

// How a MapObjectList merges into the target map: the dynamic list by Bayes, the static list by
// overwriting (its data is ground truth, 6.2).
enum class ListMerge : std::uint8_t { Bayes, Overwrite };

// A MapObjectDrawing wraps a GridMapDrawing and takes its parameters from the model (6.1.5).
// The value written is occupancy: 0.5 + 0.5·confidence for Bayes merges (so that an uncertain
// object says less), 1 for overwriting.
class MapObjectDrawing {
 public:
  virtual ~MapObjectDrawing() = default;
  virtual int draw(OccupancyGridMap& map, const MapObjectModel& model, ListMerge merge,
                   const DrawOptions& options) const = 0;
  virtual const char* name() const = 0;
};

class MapObjectDrawingCircle final : public MapObjectDrawing {
 public:
  int draw(OccupancyGridMap& map, const MapObjectModel& model, ListMerge merge,
           const DrawOptions& options) const override;
  const char* name() const override { return "Circle"; }
};

class MapObjectDrawingGaussian final : public MapObjectDrawing {
 public:
  explicit MapObjectDrawingGaussian(double quantile = GaussianParameters{}.quantile)
      : quantile_(quantile) {}
  int draw(OccupancyGridMap& map, const MapObjectModel& model, ListMerge merge,
           const DrawOptions& options) const override;
  const char* name() const override { return "Gaussian"; }

 private:
  double quantile_;
};

class MapObjectDrawingRectangle final : public MapObjectDrawing {
 public:
  int draw(OccupancyGridMap& map, const MapObjectModel& model, ListMerge merge,
           const DrawOptions& options) const override;
  const char* name() const override { return "Rectangle"; }
};

class MapObjectDrawingNone final : public MapObjectDrawing {
 public:
  int draw(OccupancyGridMap&, const MapObjectModel&, ListMerge, const DrawOptions&) const override {
    return 0;
  }
  const char* name() const override { return "None"; }
};

// What an EntropyEstimator contributes: a Gaussian of entropy (bits at the mean), which the
// EntropyGridMap adds cell by cell (6.3.1).
struct EntropyContribution {
  GaussianParameters gaussian;
  float peakEntropy = 0.0F;
};

// EntropyEstimator (6.1.5): the information content of an object from its model. The
// Gaussian estimator puts (1 − confidence) bits at the object, spread by its covariance, as
// [32]'s importance = need · (1 − confidence) (4.1); the caller multiplies by the priority of
// the object's class and couples confidence to localization or ball validity.
class EntropyEstimator {
 public:
  virtual ~EntropyEstimator() = default;
  virtual std::optional<EntropyContribution> estimate(const MapObjectModel& model) const = 0;
  virtual const char* name() const = 0;
};

class MapObjectEntropyEstimatorGaussian final : public EntropyEstimator {
 public:
  explicit MapObjectEntropyEstimatorGaussian(double quantile = GaussianParameters{}.quantile)
      : quantile_(quantile) {}
  std::optional<EntropyContribution> estimate(const MapObjectModel& model) const override;
  const char* name() const override { return "Gaussian"; }

 private:
  double quantile_;
};

class MapObjectEntropyEstimatorNone final : public EntropyEstimator {
 public:
  std::optional<EntropyContribution> estimate(const MapObjectModel&) const override {
    return std::nullopt;
  }
  const char* name() const override { return "None"; }
};

// One object: its kind, model, drawing and entropy estimator.
struct MapObject {
  MapObjectKind kind = MapObjectKind::Obstacle;
  std::string label;
  MapObjectModel model;
  std::shared_ptr<const MapObjectDrawing> drawing;
  std::shared_ptr<const EntropyEstimator> estimator;
};

// Container of map objects by GUID (6.1.5). Ordered by GUID so that drawing order, and with it
// every map, is deterministic.
class MapObjectList {
 public:
  explicit MapObjectList(ListMerge merge) : merge_(merge) {}

  // Adds an object; false (and nothing changes) when the GUID is taken.
  bool add(Guid guid, MapObject object);
  // Replaces an object's model; false when the GUID is unknown or the model is not finite.
  bool update(Guid guid, const MapObjectModel& model);
  // Adds or replaces.
  void upsert(Guid guid, MapObject object);
  bool remove(Guid guid);
  // Removes every object whose model is older than `maxAge` seconds at time `now`; returns how
  // many (max-teammodel-age, table 6.1).
  int removeOlderThan(double now, double maxAge);
  void clear() { objects_.clear(); }

  const MapObject* find(Guid guid) const;
  std::size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  ListMerge merge() const { return merge_; }
  const std::map<Guid, MapObject>& objects() const { return objects_; }

  // Draws every element into the map with the list's merge (6.2). Returns cells merged.
  int drawInto(OccupancyGridMap& map, const DrawOptions& options = {}) const;
  // Visits every object's entropy contribution; `weight(object)` scales it (priorities,
  // coupling), a weight of 0 skips the object.
  void forEachEntropy(
      const std::function<float(const MapObject&)>& weight,
      const std::function<void(const MapObject&, const EntropyContribution&)>& visit) const;

 private:
  ListMerge merge_;
  std::map<Guid, MapObject> objects_;
};

// The static world of the field (6.1.5, 6.2): goals (rectangles), poles (circles, landmarks)
// and line crossings (landmarks only: entropy but no obstacle).
class StaticMapObjectList : public MapObjectList {
 public:
  explicit StaticMapObjectList(const FieldGeometry& field);
};

// Movable objects: ball and teammates now; shared grids and opponents come from team/.
class DynamicMapObjectList : public MapObjectList {
 public:
  DynamicMapObjectList() : MapObjectList(ListMerge::Bayes) {}
};

// GUIDs: one namespace per kind so that a teammate's pose and its shared grid never collide.
Guid makeGuid(MapObjectKind kind, std::uint32_t id);
MapObjectKind guidKind(Guid guid);

}  // namespace grid
