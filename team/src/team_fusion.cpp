#include "team/team_fusion.hpp"

#include <algorithm>
#include <cmath>

#include "grid/map_merger.hpp"

namespace team {
namespace {

// Bayes in log-odds (2.13): the own value, bounded like every OccupancyGridMap cell, plus the
// evidence; the result bounded again.
float addLogOdds(float own, float evidence) {
  return grid::clampProbability(
      grid::probabilityFromLogOdds(grid::logOdds(grid::clampProbability(own)) + evidence));
}

// Draws log-odds `evidence[k]` · scaling into cell indices[k]: added to the cell's (Bayes) or
// written as σ (overwrite). Cells already updated this frame are left alone (DrawOptions).
int drawLogOdds(grid::OccupancyGridMap& map, std::span<const std::uint32_t> indices,
                std::span<const float> evidence, float scaling, grid::ListMerge merge,
                const grid::DrawOptions& options) {
  auto cells = map.cells();
  int merged = 0;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    grid::GridCellBase& cell = cells[indices[k]];
    if (options.alreadyUpdated(cell.getUpdateIndex())) {
      continue;
    }
    const float l = scaling * evidence[k];
    cell.setValue(merge == grid::ListMerge::Bayes
                      ? addLogOdds(cell.getValue(), l)
                      : grid::clampProbability(grid::probabilityFromLogOdds(l)));
    if (options.updateIndex) {
      cell.setUpdateIndex(*options.updateIndex);
    }
    ++merged;
  }
  return merged;
}

float maxLogOdds(double maxProbability) {
  const double p = std::clamp(maxProbability, 0.5, 0.999999);
  return static_cast<float>(std::log(p / (1.0 - p)));
}

// Both team drawings: nothing into a map of another geometry, the evidence scaled by the
// drawing's ValueScaling and the object's confidence (its age and sender, TeamFusion).
int drawScaled(grid::OccupancyGridMap& map, const grid::GridMapBase& geometry,
               std::span<const std::uint32_t> indices, std::span<const float> logOdds,
               const grid::MapObjectModel& model, grid::ListMerge merge,
               const grid::DrawOptions& options) {
  if (!map.sameGeometry(geometry)) {
    return 0;
  }
  const float scaling =
      options.valueScaling * static_cast<float>(std::clamp(model.confidence, 0.0, 1.0));
  if (!(scaling > 0.0F)) {
    return 0;
  }
  return drawLogOdds(map, indices, logOdds, scaling, merge, options);
}

}  // namespace

float boundedLogOdds(float p, float maxProbability) {
  const float hi = std::clamp(maxProbability, 0.5F, 0.999999F);
  const float q = std::clamp(p, 1.0F - hi, hi);
  return std::log(q / (1.0F - q));
}

// --- MapObjectDrawingGrid -------------------------------------------------------------------

MapObjectDrawingGrid::MapObjectDrawingGrid(const grid::GridMapBase& geometry,
                                           std::vector<float> values, double maxProbability)
    : geometry_(geometry) {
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
  computeLogOdds(maxProbability);
}

MapObjectDrawingGrid::MapObjectDrawingGrid(const grid::GridMapBase& geometry,
                                           std::vector<std::uint32_t> indices,
                                           std::vector<float> values, double maxProbability)
    : geometry_(geometry), indices_(std::move(indices)), values_(std::move(values)) {
  if (indices_.size() != values_.size() ||
      std::any_of(indices_.begin(), indices_.end(),
                  [&](std::uint32_t i) { return i >= geometry_.cellCount(); })) {
    throw std::invalid_argument("MapObjectDrawingGrid: indices do not match the geometry");
  }
  computeLogOdds(maxProbability);
}

void MapObjectDrawingGrid::computeLogOdds(double maxProbability) {
  logOdds_.resize(values_.size());
  for (std::size_t k = 0; k < values_.size(); ++k) {
    logOdds_[k] = boundedLogOdds(values_[k], static_cast<float>(maxProbability));
  }
}

int MapObjectDrawingGrid::draw(grid::OccupancyGridMap& map, const grid::MapObjectModel& model,
                               grid::ListMerge merge, const grid::DrawOptions& options) const {
  return drawScaled(map, geometry_, indices_, logOdds_, model, merge, options);
}

// --- MapObjectDrawingTeamEvidence -----------------------------------------------------------

MapObjectDrawingTeamEvidence::MapObjectDrawingTeamEvidence(const grid::GridMapBase& geometry,
                                                           std::vector<std::uint32_t> indices,
                                                           std::vector<float> logOdds)
    : geometry_(geometry), indices_(std::move(indices)), logOdds_(std::move(logOdds)) {
  if (indices_.size() != logOdds_.size() ||
      std::any_of(indices_.begin(), indices_.end(),
                  [&](std::uint32_t i) { return i >= geometry_.cellCount(); }) ||
      std::any_of(logOdds_.begin(), logOdds_.end(), [](float l) { return !std::isfinite(l); })) {
    throw std::invalid_argument("MapObjectDrawingTeamEvidence: cells do not match the geometry");
  }
}

int MapObjectDrawingTeamEvidence::draw(grid::OccupancyGridMap& map,
                                       const grid::MapObjectModel& model, grid::ListMerge merge,
                                       const grid::DrawOptions& options) const {
  return drawScaled(map, geometry_, indices_, logOdds_, model, merge, options);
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
  s.maxClockOffset = team.shareMaxClockOffset;
  s.clockWindow = team.shareClockWindow;
  s.clockConfirmShares = team.shareClockConfirmShares;
  s.clockMinDelay = team.shareMinDelay;
  s.minReliability = team.shareMinReliability;
  s.evidenceFraction = team.shareEvidenceFraction;
  s.cellMaxProbability = team.shareCellMaxProbability;
  s.teamMaxProbability = team.teamEvidenceMaxProbability;
  return s;
}

ClockOffsetSettings FusionSettings::clock() const {
  ClockOffsetSettings c;
  c.maxOffset = maxClockOffset;
  c.maxSkew = maxClockSkew;
  c.window = clockWindow;
  c.confirmShares = clockConfirmShares;
  c.minDelay = clockMinDelay;
  c.maxAge = maxTeammodelAge;
  return c;
}

TeamFusion::TeamFusion(const FusionSettings& settings, const grid::GridMapBase& map)
    : settings_(settings),
      map_(map),
      clocks_(settings.clock()),
      circle_(std::make_shared<grid::MapObjectDrawingCircle>()),
      gaussian_(std::make_shared<grid::MapObjectEntropyEstimatorGaussian>()),
      none_(std::make_shared<grid::MapObjectEntropyEstimatorNone>()) {}

// Robot 0 is no robot (a share from it is an InvalidHeader), so id 0 names the team's evidence.
grid::Guid TeamFusion::teamEvidenceGuid() {
  return grid::makeGuid(grid::MapObjectKind::TeamShare, 0);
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

double TeamFusion::tempering(double age, double reliability) const {
  return std::clamp(settings_.evidenceFraction, 0.0, 1.0) * weight(age, reliability);
}

FusionResult TeamFusion::done(RejectReason reason, std::string detail) {
  counters_.count(reason);
  FusionResult result;
  result.reason = reason;
  result.detail = std::move(detail);
  return result;
}

FusionResult TeamFusion::receive(const TeamShare& share, double now,
                                 grid::DynamicMapObjectList& list) {
  if (const auto it = mates_.find(share.robot);
      it != mates_.end() && !it->second.view.alive && share.team == settings_.team) {
    return done(RejectReason::TeammateNotAlive,
                "robot " + std::to_string(share.robot) + " has lost its liveliness");
  }
  // The decoder judges the share's age in this robot's clock: by the sender's offset as
  // estimated, or, for a share off the sender's clock base, by the offset that refuses it.
  const ClockOffsets::Judgement clock = clocks_.judge(share.robot, share.sourceTime, now);
  DecodeContext context;
  context.team = settings_.team;
  context.robot = settings_.robot;
  context.now = now;
  context.clockOffset = clock.offset;
  context.maxAge = settings_.maxTeammodelAge;
  context.maxClockSkew = settings_.maxClockSkew;
  context.receiver = &map_;
  DecodeResult decoded = decoder_.decode(share, context);
  if (!decoded.ok()) {
    if (decoded.reason == clock.reason) {
      clocks_.refused(share.robot, share.sourceTime, now, clock);  // a candidate clock base
    }
    return done(decoded.reason, std::move(decoded.detail));
  }
  if (clock.verdict == ClockOffsets::Verdict::Refuse) {
    // What the decoder cannot tell: the bound (clock_offset), a clock gone back (out_of_order).
    clocks_.refused(share.robot, share.sourceTime, now, clock);
    return done(clock.reason, clock.detail);
  }
  return fuseJudged(*decoded.share, now, list, clock);
}

FusionResult TeamFusion::fuse(const DecodedShare& share, double now,
                              grid::DynamicMapObjectList& list) {
  const TeamShare& h = share.header;
  const ClockOffsets::Judgement clock = clocks_.judge(h.robot, h.sourceTime, now);
  if (clock.verdict == ClockOffsets::Verdict::Refuse) {
    if (h.team == settings_.team && h.robot != settings_.robot) {
      clocks_.refused(h.robot, h.sourceTime, now, clock);
    }
    return done(clock.reason, clock.detail);
  }
  return fuseJudged(share, now, list, clock);
}

FusionResult TeamFusion::fuseJudged(const DecodedShare& share, double now,
                                    grid::DynamicMapObjectList& list,
                                    const ClockOffsets::Judgement& clock) {
  const TeamShare& h = share.header;
  if (h.team != settings_.team || h.robot == settings_.robot) {
    return done(h.team != settings_.team ? RejectReason::ForeignTeam : RejectReason::OwnShare,
                "robot " + std::to_string(h.robot) + " of team " + std::to_string(h.team));
  }
  // A new clock base (the teammate restarted or its clock stepped, or it was silent for a
  // window): the order of the old base's stamps says nothing about the new one's.
  const bool newBase = clock.verdict == ClockOffsets::Verdict::NewBase;
  if (const auto last = lastFused_.find(h.robot); !newBase && last != lastFused_.end() &&
                                                  !(h.sequenceNumber > last->second.sequence) &&
                                                  !(h.sourceTime > last->second.time)) {
    return done(RejectReason::OutOfOrder, "sequence number " + std::to_string(h.sequenceNumber) +
                                              " at " + std::to_string(h.sourceTime) +
                                              " s: fused up to number " +
                                              std::to_string(last->second.sequence) + " and " +
                                              std::to_string(last->second.time) + " s (a replay)");
  }
  auto it = mates_.find(h.robot);
  if (it != mates_.end()) {
    const TeammateView& v = it->second.view;
    if (!v.alive) {
      return done(RejectReason::TeammateNotAlive,
                  "robot " + std::to_string(h.robot) + " has lost its liveliness");
    }
    if (!newBase && v.hasPose && !(h.sourceTime > v.poseSourceTime)) {
      return done(RejectReason::OutOfOrder, "source_time " + std::to_string(h.sourceTime) +
                                                " s, fused up to " +
                                                std::to_string(v.poseSourceTime) + " s");
    }
  }
  if (newBase) {
    lastFused_.erase(h.robot);
  }
  // The share's time in this robot's clock: every age from here on is judged in it.
  const double time = now - clock.age;
  Fused& fused = lastFused_[h.robot];
  fused.sequence = std::max(fused.sequence, h.sequenceNumber);
  fused.time = std::max(fused.time, h.sourceTime);
  now_ = now;
  Teammate& mate = mates_[h.robot];
  TeammateView& v = mate.view;
  v.robot = h.robot;
  v.hasPose = true;
  v.poseTime = time;
  v.poseSourceTime = h.sourceTime;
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
        map_, std::move(indices), std::move(values), settings_.cellMaxProbability);
    v.hasGrid = true;
    v.gridTime = time;
    v.gridReliability = h.localizationReliability;
  }
  write(mate, now, list);
  writeEvidence(now, list);
  clocks_.believed(h.robot, h.sourceTime, now, clock);
  FusionResult fusedResult = done(reason, std::move(detail));
  fusedResult.time = time;
  fusedResult.age = clock.age;
  return fusedResult;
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
}

void TeamFusion::writeEvidence(double now, grid::DynamicMapObjectList& list) {
  std::vector<float>& sum = evidence_;
  if (teamEvidence(now, sum) == 0) {
    list.remove(teamEvidenceGuid());
    return;
  }
  std::vector<std::uint32_t> indices;
  std::vector<float> logOdds;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    if (sum[i] != 0.0F) {
      indices.push_back(static_cast<std::uint32_t>(i));
      logOdds.push_back(sum[i]);
    }
  }
  grid::MapObjectModel model;
  model.confidence = 1.0;  // the tempering is in the log-odds already
  model.time = now;
  list.upsert(teamEvidenceGuid(), {grid::MapObjectKind::TeamShare, "team-evidence", model,
                                   std::make_shared<const MapObjectDrawingTeamEvidence>(
                                       map_, std::move(indices), std::move(logOdds)),
                                   none_});
}

void TeamFusion::livelinessLost(std::uint16_t robot) {
  Teammate& mate = mates_[robot];
  mate.view.robot = robot;
  mate.view.alive = false;
}

void TeamFusion::livelinessRegained(std::uint16_t robot) {
  if (auto it = mates_.find(robot); it != mates_.end()) {
    if (!it->second.view.alive) {
      // A new writer may count from 0 again. Its clock is kept: a link that came back did not
      // change it, and a restarted teammate on a new clock is followed by the candidate rule of
      // ClockOffsets (with an estimate reset here, the first share after an outage, the one
      // kept for late joiners and seconds old, set the base and the fresh ones were refused).
      lastFused_.erase(robot);
    }
    it->second.view.alive = true;
  }
}

bool TeamFusion::forget(std::uint16_t robot, grid::DynamicMapObjectList& list) {
  const bool pose = list.remove(teammateGuid(robot));
  auto it = mates_.find(robot);
  if (it == mates_.end()) {
    return pose;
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
  writeEvidence(now_, list);  // the sum no longer holds the teammate
  return true;
}

int TeamFusion::refresh(double now, grid::DynamicMapObjectList& list) {
  now_ = now;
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
      ++removed;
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
  writeEvidence(now, list);
  return removed;
}

int TeamFusion::drawSharesInto(grid::OccupancyGridMap& map, double now) const {
  if (!map.sameGeometry(map_)) {
    return 0;
  }
  std::vector<float>& sum = evidence_;
  teamEvidence(now, sum);
  auto cells = map.cells();
  int merged = 0;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    if (sum[i] != 0.0F) {
      cells[i].setValue(addLogOdds(cells[i].getValue(), sum[i]));
      ++merged;
    }
  }
  return merged;
}

std::size_t TeamFusion::teamEvidence(double now, std::vector<float>& out) const {
  out.assign(map_.cellCount(), 0.0F);
  std::size_t known = 0;
  for (const auto& [robot, mate] : mates_) {
    if (!mate.view.hasGrid || !mate.grid || !mate.grid->geometry().sameGeometry(map_)) {
      continue;
    }
    const auto tau =
        static_cast<float>(tempering(now - mate.view.gridTime, mate.view.gridReliability));
    if (!(tau > 0.0F)) {
      continue;
    }
    const auto indices = mate.grid->knownIndices();
    const auto logOdds = mate.grid->knownLogOdds();
    for (std::size_t k = 0; k < indices.size(); ++k) {
      out[indices[k]] += tau * logOdds[k];
    }
    known += indices.size();
  }
  if (known == 0) {
    return 0;
  }
  // Clamped once, after the sum: the order of the teammates cannot matter.
  const float bound = maxLogOdds(settings_.teamMaxProbability);
  known = 0;
  for (float& l : out) {
    l = std::clamp(l, -bound, bound);
    known += l != 0.0F ? 1 : 0;
  }
  return known;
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
