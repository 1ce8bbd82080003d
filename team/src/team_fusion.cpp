#include "team/team_fusion.hpp"

#include <algorithm>
#include <cmath>

#include "grid/map_merger.hpp"

namespace team {
namespace {

template <class Merge>
int drawValues(grid::OccupancyGridMap& map, std::span<const std::uint32_t> indices,
               std::span<const float> values, float weight, int exponent, const Merge& merge,
               const grid::DrawOptions& options) {
  // IgnoreValue: the share's unknown cells are not in `indices` at all, and a cell whose own
  // confidence is 1 gets weight 0, i.e. the value 0.5, which IgnoreValue skips.
  const grid::MergeOptions mergeOptions{grid::kUnknown, options.updateIndex};
  auto cells = map.cells();
  int merged = 0;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    grid::GridCellBase& cell = cells[indices[k]];
    if (options.alreadyUpdated(cell.getUpdateIndex())) {
      continue;
    }
    float scaling = weight;
    if (exponent > 0) {
      const float own = 1.0F - std::abs(2.0F * cell.getValue() - 1.0F);
      for (int i = 0; i < exponent; ++i) {
        scaling *= own;
      }
    }
    merged += grid::mergeCell(cell, merge.scale(values[k], scaling), merge, mergeOptions) ? 1 : 0;
  }
  return merged;
}

// Overwriting with probabilities, scaled towards unknown (a static list of shares is not a use
// gridgaze has, but the drawing should not write nonsense into one).
struct OverwriteTowardsUnknown {
  static float scale(float value, float scaling) {
    return grid::scaleTowardsUnknown(value, scaling);
  }
  template <grid::GridCell Cell>
  void operator()(Cell& to, float value) const {
    to.setValue(value);
  }
};

}  // namespace

// --- MapObjectDrawingGrid -------------------------------------------------------------------

MapObjectDrawingGrid::MapObjectDrawingGrid(const grid::GridMapBase& geometry,
                                           std::vector<float> values, int ownEvidenceExponent)
    : geometry_(geometry), exponent_(ownEvidenceExponent) {
  if (values.size() != geometry_.cellCount()) {
    throw std::invalid_argument("MapObjectDrawingGrid: values do not match the geometry");
  }
  const auto known = static_cast<std::size_t>(
      std::count_if(values.begin(), values.end(), [](float v) { return v != grid::kUnknown; }));
  indices_.reserve(known);
  values_.reserve(known);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] != grid::kUnknown) {
      indices_.push_back(static_cast<std::uint32_t>(i));
      values_.push_back(values[i]);
    }
  }
}

MapObjectDrawingGrid::MapObjectDrawingGrid(const grid::GridMapBase& geometry,
                                           std::vector<std::uint32_t> indices,
                                           std::vector<float> values, int ownEvidenceExponent)
    : geometry_(geometry),
      indices_(std::move(indices)),
      values_(std::move(values)),
      exponent_(ownEvidenceExponent) {
  if (indices_.size() != values_.size() ||
      std::any_of(indices_.begin(), indices_.end(),
                  [&](std::uint32_t i) { return i >= geometry_.cellCount(); })) {
    throw std::invalid_argument("MapObjectDrawingGrid: indices do not match the geometry");
  }
}

int MapObjectDrawingGrid::draw(grid::OccupancyGridMap& map, const grid::MapObjectModel& model,
                               grid::ListMerge merge, const grid::DrawOptions& options) const {
  if (!map.sameGeometry(geometry_)) {
    return 0;
  }
  const float weight =
      options.valueScaling * static_cast<float>(std::clamp(model.confidence, 0.0, 1.0));
  if (!(weight > 0.0F)) {
    return 0;
  }
  if (merge == grid::ListMerge::Bayes) {
    return drawValues(map, indices_, values_, weight, exponent_, grid::MergeBayes{}, options);
  }
  return drawValues(map, indices_, values_, weight, exponent_, OverwriteTowardsUnknown{}, options);
}

// --- TeamFusion -----------------------------------------------------------------------------

FusionSettings FusionSettings::from(const TeamParameters& team,
                                    const grid::MappingParameters& mapping, std::uint16_t teamId,
                                    std::uint16_t robotId) {
  FusionSettings s;
  s.team = teamId;
  s.robot = robotId;
  s.maxTeammodelAge = mapping.maxTeammodelAge;
  s.teammateDiameter = mapping.teammateDiameter;
  s.maxClockSkew = team.shareMaxClockSkew;
  s.minReliability = team.shareMinReliability;
  s.ownEvidenceExponent = team.shareOwnEvidenceExponent;
  return s;
}

TeamFusion::TeamFusion(const FusionSettings& settings, const grid::GridMapBase& map)
    : settings_(settings),
      map_(map),
      circle_(std::make_shared<grid::MapObjectDrawingCircle>()),
      gaussian_(std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()),
      none_(std::make_shared<grid::MapObjectEntropyEstimatorNone>()) {}

grid::Guid TeamFusion::shareGuid(std::uint16_t robot) {
  return grid::makeGuid(grid::MapObjectKind::TeamShare, robot);
}

grid::Guid TeamFusion::teammateGuid(std::uint16_t robot) {
  return grid::makeGuid(grid::MapObjectKind::Teammate, robot);
}

double TeamFusion::weight(double age, double reliability) const {
  if (!(settings_.maxTeammodelAge > 0.0)) {
    return age <= 0.0 ? std::clamp(reliability, 0.0, 1.0) : 0.0;
  }
  const double fresh = 1.0 - std::max(0.0, age) / settings_.maxTeammodelAge;
  return std::clamp(reliability, 0.0, 1.0) * std::clamp(fresh, 0.0, 1.0);
}

FusionResult TeamFusion::done(RejectReason reason, std::string detail) {
  counters_.count(reason);
  return {reason, std::move(detail)};
}

FusionResult TeamFusion::receive(const TeamShare& share, double now,
                                 grid::DynamicMapObjectList& list) {
  if (const auto it = mates_.find(share.robot);
      it != mates_.end() && !it->second.view.alive && share.team == settings_.team) {
    return done(RejectReason::TeammateNotAlive,
                "robot " + std::to_string(share.robot) + " has lost its liveliness");
  }
  DecodeContext context;
  context.team = settings_.team;
  context.robot = settings_.robot;
  context.now = now;
  context.maxAge = settings_.maxTeammodelAge;
  context.maxClockSkew = settings_.maxClockSkew;
  context.receiver = &map_;
  DecodeResult decoded = decoder_.decode(share, context);
  if (!decoded.ok()) {
    return done(decoded.reason, std::move(decoded.detail));
  }
  return fuse(*decoded.share, now, list);
}

FusionResult TeamFusion::fuse(const DecodedShare& share, double now,
                              grid::DynamicMapObjectList& list) {
  const TeamShare& h = share.header;
  if (h.team != settings_.team || h.robot == settings_.robot) {
    return done(h.team != settings_.team ? RejectReason::ForeignTeam : RejectReason::OwnShare,
                "robot " + std::to_string(h.robot) + " of team " + std::to_string(h.team));
  }
  auto it = mates_.find(h.robot);
  if (it != mates_.end()) {
    const TeammateView& v = it->second.view;
    if (!v.alive) {
      return done(RejectReason::TeammateNotAlive,
                  "robot " + std::to_string(h.robot) + " has lost its liveliness");
    }
    if (v.hasPose && !(h.sourceTime > v.poseTime)) {
      return done(RejectReason::OutOfOrder, "source_time " + std::to_string(h.sourceTime) +
                                                " s, fused up to " + std::to_string(v.poseTime) +
                                                " s");
    }
  }
  Teammate& mate = mates_[h.robot];
  TeammateView& v = mate.view;
  v.robot = h.robot;
  v.hasPose = true;
  v.poseTime = h.sourceTime;
  v.pose = h.pose;
  v.reliability = h.localizationReliability;
  RejectReason reason = RejectReason::None;
  std::string detail;
  if (h.localizationReliability < settings_.minReliability) {
    // The old grid (built under a good pose) stays and keeps aging; the new one is not used.
    reason = RejectReason::UnreliableSender;
    detail = "localization reliability " + std::to_string(h.localizationReliability);
  } else {
    std::vector<std::uint32_t> indices;
    std::vector<float> values;
    upsampleKnown(share.grid, map_, indices, values);
    mate.grid = std::make_shared<const MapObjectDrawingGrid>(
        map_, std::move(indices), std::move(values), settings_.ownEvidenceExponent);
    v.hasGrid = true;
    v.gridTime = h.sourceTime;
    v.gridReliability = h.localizationReliability;
  }
  write(mate, now, list);
  return done(reason, std::move(detail));
}

void TeamFusion::write(const Teammate& mate, double now, grid::DynamicMapObjectList& list) const {
  const TeammateView& v = mate.view;
  const std::string robot = std::to_string(v.robot);
  if (v.hasPose && settings_.writeTeammatePoses) {
    grid::MapObjectModel model;
    model.position = v.pose.position();
    model.orientation = v.pose.theta;
    model.size = Eigen::Vector2d::Constant(settings_.teammateDiameter);
    model.confidence = weight(now - v.poseTime, v.reliability);
    model.time = v.poseTime;
    list.upsert(teammateGuid(v.robot),
                {grid::MapObjectKind::Teammate, "teammate-" + robot, model, circle_, gaussian_});
  }
  if (v.hasGrid && mate.grid) {
    grid::MapObjectModel model;
    model.position = v.pose.position();
    model.confidence = weight(now - v.gridTime, v.gridReliability);
    model.time = v.gridTime;
    list.upsert(shareGuid(v.robot),
                {grid::MapObjectKind::TeamShare, "team-share-" + robot, model, mate.grid, none_});
  }
}

void TeamFusion::livelinessLost(std::uint16_t robot) {
  Teammate& mate = mates_[robot];
  mate.view.robot = robot;
  mate.view.alive = false;
}

void TeamFusion::livelinessRegained(std::uint16_t robot) {
  if (auto it = mates_.find(robot); it != mates_.end()) {
    it->second.view.alive = true;
  }
}

bool TeamFusion::forget(std::uint16_t robot, grid::DynamicMapObjectList& list) {
  const bool pose = list.remove(teammateGuid(robot));
  const bool share = list.remove(shareGuid(robot));
  auto it = mates_.find(robot);
  if (it == mates_.end()) {
    return pose || share;
  }
  if (it->second.view.alive) {
    mates_.erase(it);
  } else {
    // Keep the entry so that its shares stay refused until the liveliness comes back.
    const TeammateView old = it->second.view;
    it->second = Teammate{};
    it->second.view.robot = old.robot;
    it->second.view.alive = false;
  }
  return true;
}

int TeamFusion::refresh(double now, grid::DynamicMapObjectList& list) {
  int removed = 0;
  const double maxAge = settings_.maxTeammodelAge;
  for (auto it = mates_.begin(); it != mates_.end();) {
    Teammate& mate = it->second;
    TeammateView& v = mate.view;
    if (v.hasPose && now - v.poseTime > maxAge) {
      removed += list.remove(teammateGuid(v.robot)) ? 1 : 0;
      v.hasPose = false;
    }
    if (v.hasGrid && now - v.gridTime > maxAge) {
      removed += list.remove(shareGuid(v.robot)) ? 1 : 0;
      v.hasGrid = false;
      mate.grid.reset();
    }
    if (!v.hasPose && !v.hasGrid && v.alive) {
      it = mates_.erase(it);
      continue;
    }
    write(mate, now, list);
    ++it;
  }
  return removed;
}

int TeamFusion::drawSharesInto(grid::OccupancyGridMap& map, double now) const {
  int merged = 0;
  for (const auto& [robot, mate] : mates_) {
    if (mate.view.hasGrid && mate.grid) {
      grid::MapObjectModel model;
      model.confidence = weight(now - mate.view.gridTime, mate.view.gridReliability);
      merged += mate.grid->draw(map, model, grid::ListMerge::Bayes, {});
    }
  }
  return merged;
}

std::vector<TeamFusion::TeammateView> TeamFusion::teammates() const {
  std::vector<TeammateView> all;
  all.reserve(mates_.size());
  for (const auto& [robot, mate] : mates_) {
    all.push_back(mate.view);
  }
  return all;
}

void TeamFusion::forEachGrid(double now,
                             const std::function<void(const TeammateView&, float,
                                                      const MapObjectDrawingGrid&)>& visit) const {
  for (const auto& [robot, mate] : mates_) {
    if (mate.view.hasGrid && mate.grid) {
      const auto w =
          static_cast<float>(weight(now - mate.view.gridTime, mate.view.gridReliability));
      visit(mate.view, w, *mate.grid);
    }
  }
}

}  // namespace team
