#include "eval/map_audit.hpp"

#include <algorithm>
#include <limits>

namespace eval {

double distanceToObstacles(std::span<const world::WorldObject> objects, int self,
                           const Eigen::Vector2d& p, int* nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (const world::WorldObject& o : objects) {
    if (!o.obstacle || o.id == self) {
      continue;
    }
    const double d = o.footprint.contact(p).distance;
    if (d < best) {
      best = d;
      if (nearest != nullptr) {
        *nearest = o.id;
      }
    }
  }
  return best;
}

MapCheck checkMap(const grid::OccupancyGridMap& map, std::span<const world::WorldObject> objects,
                  int self) {
  MapCheck c;
  const double cellArea = map.resolution() * map.resolution() * 1e4;  // cm²
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      if (!map.cell(x, y).isOccupied()) {
        continue;
      }
      ++c.occupied;
      const double d = distanceToObstacles(objects, self, map.cellCentreToWorld({x, y}));
      c.phantoms += d > kPhantomDistance ? 1 : 0;
      c.strictPhantoms += d > kStrictPhantomDistance ? 1 : 0;
      c.smearArea += d > map.resolution() ? cellArea : 0.0;
    }
  }
  return c;
}

namespace {
bool judged(const world::WorldObject& o, int self) {
  switch (o.kind) {
    case world::ObjectKind::GoalPost:
    case world::ObjectKind::Goal:
    case world::ObjectKind::FieldPole:
      return false;
    default:
      return o.obstacle && o.id != self;
  }
}
}  // namespace

MissedObstacles::MissedObstacles(const world::World& world, std::size_t robot,
                                 const grid::MappingParameters& mapping)
    : robot_(robot),
      self_(world.robot(robot).object),
      frameDuration_(world.stepDuration()),
      reach_(mapping.maxObstacleDistance),
      window_(mapping.maxAge) {}

void MissedObstacles::frame(const world::World& world) {
  const world::RobotFrame& f = world.frame(robot_);
  const double now = world.time();
  std::vector<int> seen;
  for (const world::ScanlineTruth& s : f.truth.scanlines) {
    if (s.onBase && !s.outlier && s.object >= 0 && s.groundPoint.norm() <= reach_ &&
        std::find(seen.begin(), seen.end(), s.object) == seen.end()) {
      seen.push_back(s.object);
    }
  }
  for (const int id : seen) {
    lookedAt_[id].push_back(now);
  }
}

void MissedObstacles::sample(const grid::OccupancyGridMap& map, const world::World& world) {
  const double now = world.time();
  const std::span<const world::WorldObject> objects = world.objects();
  for (auto& [id, times] : lookedAt_) {
    while (!times.empty() && times.front() <= now - window_ + 1e-9) {
      times.pop_front();
    }
    const world::WorldObject& o = objects[static_cast<std::size_t>(id)];
    if (!judged(o, self_) ||
        static_cast<double>(times.size()) * frameDuration_ < kLookedAtTime - 1e-9) {
      continue;
    }
    ++counted_;
    bool held = false;
    for (int y = 0; y < map.sizeY() && !held; ++y) {
      for (int x = 0; x < map.sizeX() && !held; ++x) {
        held = map.cell(x, y).isOccupied() &&
               o.footprint.contact(map.cellCentreToWorld({x, y})).distance <= kMissDistance;
      }
    }
    missed_ += held ? 0 : 1;
    everMissed_[id] = everMissed_[id] || !held;
  }
}

MissedSummary MissedObstacles::summary() const {
  MissedSummary s;
  s.counted = counted_;
  s.missed = missed_;
  s.objectsCounted = static_cast<int>(everMissed_.size());
  s.objectsMissed = static_cast<int>(std::count_if(everMissed_.begin(), everMissed_.end(),
                                                   [](const auto& e) { return e.second; }));
  return s;
}

MissedSummary& MissedSummary::operator+=(const MissedSummary& o) {
  counted += o.counted;
  missed += o.missed;
  objectsCounted += o.objectsCounted;
  objectsMissed += o.objectsMissed;
  return *this;
}

void FilterAudit::add(std::span<const grid::ScanlineDecision> decisions,
                      std::span<const world::ScanlineTruth> truth) {
  if (decisions.size() != truth.size()) {
    ++unmatched;
    return;
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].onBase || truth[i].outlier) {
      continue;
    }
    ++basePoints;
    switch (decisions[i].use) {
      case grid::PerceptUse::Uncertain:
        ++minOccupied;
        break;
      case grid::PerceptUse::Hidden:
        ++lineOfSight;
        break;
      case grid::PerceptUse::Outlier:
        ++outlier;
        break;
      default:
        break;
    }
  }
}

FilterAudit& FilterAudit::operator+=(const FilterAudit& o) {
  basePoints += o.basePoints;
  minOccupied += o.minOccupied;
  lineOfSight += o.lineOfSight;
  outlier += o.outlier;
  unmatched += o.unmatched;
  return *this;
}

}  // namespace eval
