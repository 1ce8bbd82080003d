#include "grid/map_object.hpp"

#include <cmath>

namespace grid {
namespace {

// The static list overwrites with probabilities, so a Gaussian profile must fade towards
// "unknown" (0.5) rather than towards "free" (0).
struct MergeOverwriteTowardsUnknown {
  static float scale(float value, float scaling) { return scaleTowardsUnknown(value, scaling); }
  template <GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(std::max(to.getValue(), value));
  }
};

float objectValue(const MapObjectModel& model, ListMerge merge) {
  if (merge == ListMerge::Overwrite) {
    return 1.0F;
  }
  return static_cast<float>(0.5 + 0.5 * std::clamp(model.confidence, 0.0, 1.0));
}

template <class Draw>
int withMerge(ListMerge merge, Draw&& draw) {
  if (merge == ListMerge::Bayes) {
    return draw(MergeBayes{});
  }
  return draw(MergeOverwrite{});
}

}  // namespace

const char* toString(MapObjectKind kind) {
  switch (kind) {
    case MapObjectKind::Ball:
      return "ball";
    case MapObjectKind::Teammate:
      return "teammate";
    case MapObjectKind::Opponent:
      return "opponent";
    case MapObjectKind::Goal:
      return "goal";
    case MapObjectKind::Pole:
      return "pole";
    case MapObjectKind::LineCrossing:
      return "line-crossing";
    case MapObjectKind::TeamShare:
      return "team-share";
    case MapObjectKind::Obstacle:
      return "obstacle";
  }
  return "unknown";
}

Eigen::Matrix2d MapObjectModel::effectiveCovariance() const {
  if (covariance) {
    return *covariance;
  }
  return covarianceFromShape(size.x(), uncertaintyStretch.x(), uncertaintyStretch.y(), orientation);
}

bool MapObjectModel::isFinite() const {
  return position.allFinite() && std::isfinite(orientation) && size.allFinite() &&
         std::isfinite(confidence) && (!covariance || covariance->allFinite()) &&
         std::isfinite(time);
}

int MapObjectDrawingCircle::draw(OccupancyGridMap& map, const MapObjectModel& model,
                                 ListMerge merge, const DrawOptions& options) const {
  const float value = objectValue(model, merge);
  return withMerge(merge, [&](const auto& f) {
    return drawCircle(map, model.position, 0.5 * model.size.x(), value, f, options);
  });
}

int MapObjectDrawingGaussian::draw(OccupancyGridMap& map, const MapObjectModel& model,
                                   ListMerge merge, const DrawOptions& options) const {
  const GaussianParameters gaussian{model.position, model.effectiveCovariance(), quantile_};
  const float value = objectValue(model, merge);
  if (merge == ListMerge::Bayes) {
    return drawGaussian(map, gaussian, value, MergeBayes{}, options);
  }
  return drawGaussian(map, gaussian, value, MergeOverwriteTowardsUnknown{}, options);
}

int MapObjectDrawingRectangle::draw(OccupancyGridMap& map, const MapObjectModel& model,
                                    ListMerge merge, const DrawOptions& options) const {
  const float value = objectValue(model, merge);
  const Rectangle rectangle{model.position, model.size, model.orientation};
  return withMerge(merge,
                   [&](const auto& f) { return drawRectangle(map, rectangle, value, f, options); });
}

std::optional<EntropyContribution> MapObjectEntropyEstimatorGaussian::estimate(
    const MapObjectModel& model) const {
  const float peak = static_cast<float>(1.0 - std::clamp(model.confidence, 0.0, 1.0));
  if (peak <= 0.0F) {
    return std::nullopt;
  }
  return EntropyContribution{{model.position, model.effectiveCovariance(), quantile_}, peak};
}

bool MapObjectList::add(Guid guid, MapObject object) {
  if (!object.model.isFinite()) {
    return false;
  }
  return objects_.emplace(guid, std::move(object)).second;
}

bool MapObjectList::update(Guid guid, const MapObjectModel& model) {
  auto it = objects_.find(guid);
  if (it == objects_.end() || !model.isFinite()) {
    return false;
  }
  it->second.model = model;
  return true;
}

void MapObjectList::upsert(Guid guid, MapObject object) {
  if (!object.model.isFinite()) {
    return;
  }
  objects_.insert_or_assign(guid, std::move(object));
}

bool MapObjectList::remove(Guid guid) {
  return objects_.erase(guid) > 0;
}

int MapObjectList::removeOlderThan(double now, double maxAge) {
  int removed = 0;
  for (auto it = objects_.begin(); it != objects_.end();) {
    if (now - it->second.model.time > maxAge) {
      it = objects_.erase(it);
      ++removed;
    } else {
      ++it;
    }
  }
  return removed;
}

const MapObject* MapObjectList::find(Guid guid) const {
  const auto it = objects_.find(guid);
  return it == objects_.end() ? nullptr : &it->second;
}

int MapObjectList::drawInto(OccupancyGridMap& map, const DrawOptions& options) const {
  int merged = 0;
  for (const auto& [guid, object] : objects_) {
    if (object.drawing) {
      merged += object.drawing->draw(map, object.model, merge_, options);
    }
  }
  return merged;
}

void MapObjectList::forEachEntropy(
    const std::function<float(const MapObject&)>& weight,
    const std::function<void(const MapObject&, const EntropyContribution&)>& visit) const {
  for (const auto& [guid, object] : objects_) {
    if (!object.estimator) {
      continue;
    }
    const float w = weight(object);
    if (!(w > 0.0F)) {
      continue;
    }
    if (std::optional<EntropyContribution> c = object.estimator->estimate(object.model)) {
      c->peakEntropy *= w;
      visit(object, *c);
    }
  }
}

StaticMapObjectList::StaticMapObjectList(const FieldGeometry& field)
    : MapObjectList(ListMerge::Overwrite) {
  auto rectangle = std::make_shared<const MapObjectDrawingRectangle>();
  auto circle = std::make_shared<const MapObjectDrawingCircle>();
  auto none = std::make_shared<const MapObjectDrawingNone>();
  auto gaussian = std::make_shared<const MapObjectEntropyEstimatorGaussian>();
  std::uint32_t id = 0;
  for (const GoalBox& goal : field.goals()) {
    MapObjectModel model;
    model.position = goal.centre;
    model.size = goal.size;
    model.confidence = 1.0;
    add(makeGuid(MapObjectKind::Goal, id++),
        {MapObjectKind::Goal, goal.name, model, rectangle, gaussian});
  }
  id = 0;
  for (const Landmark& pole : field.poles()) {
    MapObjectModel model;
    model.position = pole.position;
    model.size = Eigen::Vector2d::Constant(2.0 * field.dimensions().poleRadius);
    add(makeGuid(MapObjectKind::Pole, id++),
        {MapObjectKind::Pole, pole.name, model, circle, gaussian});
  }
  id = 0;
  for (const Landmark& crossing : field.lineCrossings()) {
    MapObjectModel model;
    model.position = crossing.position;
    model.size = Eigen::Vector2d(0.3, 0.3);  // the visible extent of a cross and its lines
    add(makeGuid(MapObjectKind::LineCrossing, id++),
        {MapObjectKind::LineCrossing, crossing.name, model, none, gaussian});
  }
}

Guid makeGuid(MapObjectKind kind, std::uint32_t id) {
  return (static_cast<Guid>(kind) << 32U) | id;
}

MapObjectKind guidKind(Guid guid) {
  return static_cast<MapObjectKind>(guid >> 32U);
}

}  // namespace grid
