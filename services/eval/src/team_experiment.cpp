#include "eval/team_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "grid/obstacle_map_modeling.hpp"
#include "team/bandwidth.hpp"
#include "team/share_codec.hpp"
#include "team/team_coverage.hpp"
#include "team/team_fusion.hpp"
#include "team/team_parameters.hpp"

namespace eval {

namespace {

template <class Map>
double mapAccuracy(const Map& map, const world::World& w, const world::TruthGrid& truth,
                   int selfObject) {
  int known = 0;
  int right = 0;
  for (int y = 0; y < map.sizeY(); ++y) {
    for (int x = 0; x < map.sizeX(); ++x) {
      const auto& cell = map.cell(x, y);
      const bool occupied = cell.isOccupied();
      if (!occupied && !cell.isFree()) {
        continue;
      }
      const Eigen::Vector2d c = map.cellCentreToWorld({x, y});
      if (!w.field().insideField(c)) {
        continue;
      }
      ++known;
      if (occupied) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const world::WorldObject& o : w.objects()) {
          if (o.obstacle && o.id != selfObject) {
            nearest = std::min(nearest, o.footprint.contact(c).distance);
          }
        }
        right += nearest <= 0.1 ? 1 : 0;
      } else {
        right += truth.cell(x, y).getValue() <= 0.0F ? 1 : 0;
      }
    }
  }
  return known > 0 ? static_cast<double>(right) / known : 1.0;
}

}  // namespace

TeamResult runTeam(const world::Scenario& scenario, const TeamOptions& options) {
  world::World w =
      options.seed != 0 ? world::World(scenario, options.seed) : world::World(scenario);
  const team::TeamParameters parameters;
  struct Member {
    std::size_t index = 0;
    std::unique_ptr<grid::ObstacleMapModeling> mapping;
    std::unique_ptr<gaze::ActiveGazeControl> control;
    std::unique_ptr<team::TeamFusion> fusion;
    std::unique_ptr<team::BandwidthController> bandwidth;
    std::unique_ptr<team::TeamCoverage> coverage;
    std::optional<double> coverageTime;  // when the coverage was last computed
    std::unique_ptr<team::ShareEncoder> encoder = std::make_unique<team::ShareEncoder>();
    std::size_t bytes = 0;
    TeamRobotResult result;
  };
  std::vector<Member> members;
  members.reserve(w.robotCount());
  for (std::size_t i = 0; i < w.robotCount(); ++i) {
    const world::RobotInfo& info = w.robot(i);
    if (info.team != 1 || !info.perceive) {
      continue;
    }
    Member& m = members.emplace_back();
    m.index = i;
    m.mapping = std::make_unique<grid::ObstacleMapModeling>(w.field(), w.camera(), options.mapping);
    m.control = std::make_unique<gaze::ActiveGazeControl>(m.mapping->obstacleMap(), w.camera(),
                                                          options.gaze);
    m.fusion = std::make_unique<team::TeamFusion>(
        team::FusionSettings::from(parameters, m.mapping->parameters(),
                                   static_cast<std::uint16_t>(info.team),
                                   static_cast<std::uint16_t>(info.id)),
        m.mapping->obstacleMap());
    m.bandwidth = std::make_unique<team::BandwidthController>(
        team::BandwidthSettings::from(parameters), m.mapping->obstacleMap());
    m.coverage = std::make_unique<team::TeamCoverage>(
        m.mapping->obstacleMap(), options.teamAware ? parameters.teamCoverageWeight : 0.0);
    m.result.team = info.team;
    m.result.id = info.id;
  }
  TeamResult result;
  const grid::GridMapBase geometry = w.field().carpetGrid(grid::MappingParameters{}.resolution);
  world::TruthOptions truthOptions;
  double nextSample = options.sampleInterval;
  while (w.time() < options.duration) {
    w.step();
    const double now = w.time();
    for (Member& m : members) {
      const world::RobotFrame& f = w.frame(m.index);
      m.fusion->refresh(now, m.mapping->dynamicObjects());
      if (f.perceived) {
        m.mapping->update(f.camera, f.state);
      } else {
        m.mapping->update(f.state);
      }
      m.mapping->updateBall(f.ballModel);
      gaze::GazeInput in;
      in.time = now;
      in.obstacles = &m.mapping->obstacleMap();
      in.staticObjects = &m.mapping->staticObjects();
      in.dynamicObjects = &m.mapping->dynamicObjects();
      in.robot = f.state;
      in.ball = f.ballModel;
      in.head = f.camera.head;
      // As services/gaze does: the factors follow the shares' age, so they are recomputed with
      // each new share and every 100 ms, and given to the gaze once a teammate is known.
      if (options.teamAware) {
        if (!m.coverageTime || now - *m.coverageTime >= 0.1) {
          m.coverage->update(*m.fusion, now);
          m.coverageTime = now;
        }
        if (!m.fusion->teammates().empty()) {
          in.teamCoverage = m.coverage->factors();
        }
      }
      w.setGazeCommand(m.index, toWorld(m.control->update(in).target.command));
    }
    // Shares go out at the rate each robot's budget allows and arrive in the same frame (one
    // process, no transport delay; the DDS services add the network's).
    if (options.share) {
      for (Member& sender : members) {
        if (!sender.bandwidth->due(now)) {
          continue;
        }
        const world::RobotFrame& f = w.frame(sender.index);
        team::ShareSender who;
        who.team = static_cast<std::uint16_t>(sender.result.team);
        who.robot = static_cast<std::uint16_t>(sender.result.id);
        who.sourceTime = f.state.time;
        who.pose = f.state.pose;
        who.localizationReliability = f.state.localizationReliability;
        const team::SharePlan plan = sender.bandwidth->plan();
        const team::TeamShare share =
            sender.encoder->encode(sender.mapping->obstacleMap(), plan.factor, who);
        sender.bandwidth->recordSent(now, plan.factor, share.wireSize());
        sender.bytes += share.wireSize();
        ++sender.result.sharesSent;
        for (Member& receiver : members) {
          if (&receiver != &sender &&
              receiver.fusion->receive(share, now, receiver.mapping->dynamicObjects()).ok()) {
            ++receiver.result.sharesFused;
            receiver.coverageTime.reset();  // new grid: recomputed at the next decision
          }
        }
      }
      for (Member& m : members) {
        m.mapping->composeOccupancyMap();
      }
    }
    if (now + 1e-9 < nextSample) {
      continue;
    }
    nextSample += options.sampleInterval;
    ++result.samples;
    const world::TruthGrid truth = w.truthGrid(geometry.resolution(), truthOptions);
    int fieldCells = 0;
    int unionSeen = 0;
    int reachable = 0;
    std::vector<Eigen::Vector2d> positions;
    for (const Member& m : members) {
      positions.push_back(w.frame(m.index).truth.pose.position());
    }
    const grid::MappingParameters& mapping = members.front().mapping->parameters();
    const double mapReach = std::max(mapping.maxBeamLength, mapping.maxObstacleDistance);
    for (int y = 0; y < geometry.sizeY(); ++y) {
      for (int x = 0; x < geometry.sizeX(); ++x) {
        if (!w.field().insideField(geometry.cellCentreToWorld({x, y}))) {
          continue;
        }
        ++fieldCells;
        bool seen = false;
        for (const Member& m : members) {
          seen = seen || observedCell(m.mapping->obstacleMap().cell(x, y).getValue());
        }
        unionSeen += seen ? 1 : 0;
        const Eigen::Vector2d c = geometry.cellCentreToWorld({x, y});
        reachable +=
            std::any_of(positions.begin(), positions.end(),
                        [&](const Eigen::Vector2d& p) { return (c - p).norm() <= mapReach; })
                ? 1
                : 0;
      }
    }
    result.unionObserved += fieldCells > 0 ? static_cast<double>(unionSeen) / fieldCells : 0.0;
    result.unionReachable += fieldCells > 0 ? static_cast<double>(reachable) / fieldCells : 0.0;
    for (Member& m : members) {
      const world::RobotFrame& f = w.frame(m.index);
      const int self = w.robot(m.index).object;
      const Coverage c = observed(m.mapping->obstacleMap(), w.field(), f.truth.pose);
      m.result.own.ballValidity += f.ballModel.validity;
      {
        const grid::CameraParameters& cam = w.camera().parameters();
        const Eigen::Vector2d toBall = w.ball().position - f.truth.pose.position();
        const double bearing = std::remainder(
            std::atan2(toBall.y(), toBall.x()) - f.truth.pose.theta, 2.0 * std::numbers::pi);
        const double reach = std::max(cam.maxPan, -cam.minPan) + 0.5 * cam.horizontalOpeningAngle;
        m.result.ballInReach +=
            toBall.norm() <= cam.maxDistance && std::abs(bearing) <= reach ? 1.0 : 0.0;
        m.result.ballDistance += toBall.norm();
      }
      m.result.own.fieldObserved += c.fieldObserved;
      m.result.own.frontObserved += c.frontObserved;
      m.result.ownAccuracy += mapAccuracy(m.mapping->obstacleMap(), w, truth, self);
      const grid::OccupancyGridMap& fused = m.mapping->occupancyMap();
      int known = 0;
      int inside = 0;
      for (int y = 0; y < fused.sizeY(); ++y) {
        for (int x = 0; x < fused.sizeX(); ++x) {
          if (w.field().insideField(fused.cellCentreToWorld({x, y}))) {
            ++inside;
            known += observedCell(fused.cell(x, y).getValue()) ? 1 : 0;
          }
        }
      }
      m.result.fusedObserved += inside > 0 ? static_cast<double>(known) / inside : 0.0;
      m.result.fusedAccuracy += mapAccuracy(fused, w, truth, self);
    }
  }
  const double n = result.samples > 0 ? result.samples : 1.0;
  result.unionObserved /= n;
  result.unionReachable /= n;
  for (Member& m : members) {
    TeamRobotResult r = m.result;
    r.own.ballValidity /= n;
    r.own.fieldObserved /= n;
    r.own.frontObserved /= n;
    r.ownAccuracy /= n;
    r.fusedObserved /= n;
    r.ballInReach /= n;
    r.ballDistance /= n;
    r.fusedAccuracy /= n;
    r.bytesPerSecond = w.time() > 0.0 ? static_cast<double>(m.bytes) / w.time() : 0.0;
    result.robots.push_back(r);
  }
  return result;
}

}  // namespace eval
