#include "eval/team_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "eval/world_pipeline.hpp"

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

namespace {

// The union of the robots' own observations and its bound (what some robot could reach).
// Returns, per map cell, whether some robot's own map has observed it.
std::vector<char> sampleUnion(const PipelineTeam& team, const world::World& w, TeamResult& result) {
  const grid::ObstacleGridMap& first = team.pipeline(0).mapping().obstacleMap();
  const grid::MappingParameters& mapping = team.pipeline(0).mapping().modeling().parameters();
  const double mapReach = std::max(mapping.maxBeamLength, mapping.maxObstacleDistance);
  std::vector<Eigen::Vector2d> positions;
  for (std::size_t k = 0; k < team.size(); ++k) {
    positions.push_back(w.frame(team.worldIndex(k)).truth.pose.position());
  }
  int fieldCells = 0;
  int unionSeen = 0;
  int reachable = 0;
  std::vector<char> observedByTeam(first.cellCount(), 0);
  for (int y = 0; y < first.sizeY(); ++y) {
    for (int x = 0; x < first.sizeX(); ++x) {
      const Eigen::Vector2d c = first.cellCentreToWorld({x, y});
      if (!w.field().insideField(c)) {
        continue;
      }
      ++fieldCells;
      bool seen = false;
      for (std::size_t k = 0; k < team.size(); ++k) {
        seen = seen || observedCell(team.pipeline(k).mapping().obstacleMap().cell(x, y).getValue());
      }
      unionSeen += seen ? 1 : 0;
      observedByTeam[first.linearIndex(x, y)] = seen ? 1 : 0;
      reachable += std::any_of(positions.begin(), positions.end(),
                               [&](const Eigen::Vector2d& p) { return (c - p).norm() <= mapReach; })
                       ? 1
                       : 0;
    }
  }
  result.unionObserved += fieldCells > 0 ? static_cast<double>(unionSeen) / fieldCells : 0.0;
  result.unionReachable += fieldCells > 0 ? static_cast<double>(reachable) / fieldCells : 0.0;
  return observedByTeam;
}

// The fused map's field at the resolution it was observed in: the share cells (factor × factor
// map cells) the own map observed nothing of and the fused map knows, and the fused map's known
// cells no robot observed (TeamRobotResult::teammateBlocks, fusedUnobserved).
void sampleResolution(const grid::ObstacleGridMap& own, const grid::OccupancyGridMap& fused,
                      const std::vector<char>& observedByTeam, const grid::FieldGeometry& field,
                      int factor, TeamRobotResult& r) {
  int blocks = 0;
  int contributed = 0;
  for (int by = 0; by < own.sizeY(); by += factor) {
    for (int bx = 0; bx < own.sizeX(); bx += factor) {
      const int x1 = std::min(bx + factor, own.sizeX());
      const int y1 = std::min(by + factor, own.sizeY());
      const Eigen::Vector2d centre =
          0.5 * (own.cellCentreToWorld({bx, by}) + own.cellCentreToWorld({x1 - 1, y1 - 1}));
      if (!field.insideField(centre)) {
        continue;
      }
      ++blocks;
      bool ownSeen = false;
      bool fusedKnown = false;
      for (int y = by; y < y1; ++y) {
        for (int x = bx; x < x1; ++x) {
          ownSeen = ownSeen || observedCell(own.cell(x, y).getValue());
          fusedKnown = fusedKnown || observedCell(fused.cell(x, y).getValue());
        }
      }
      contributed += !ownSeen && fusedKnown ? 1 : 0;
    }
  }
  int known = 0;
  int unobserved = 0;
  for (int y = 0; y < fused.sizeY(); ++y) {
    for (int x = 0; x < fused.sizeX(); ++x) {
      if (!observedCell(fused.cell(x, y).getValue()) ||
          !field.insideField(fused.cellCentreToWorld({x, y}))) {
        continue;
      }
      ++known;
      unobserved += observedByTeam[fused.linearIndex(x, y)] != 0 ? 0 : 1;
    }
  }
  r.teammateBlocks += blocks > 0 ? static_cast<double>(contributed) / blocks : 0.0;
  r.fusedUnobserved += known > 0 ? static_cast<double>(unobserved) / known : 0.0;
}

// Whether the true ball lay within the camera's reach (distance, and bearing within the neck's
// pan limit plus half the opening angle); occlusion is not counted.
void sampleBallReach(const world::World& w, const world::RobotFrame& f,
                     const grid::CameraParameters& cam, TeamRobotResult& r) {
  const Eigen::Vector2d toBall = w.ball().position - f.truth.pose.position();
  const double bearing = std::remainder(std::atan2(toBall.y(), toBall.x()) - f.truth.pose.theta,
                                        2.0 * std::numbers::pi);
  const double reach = std::max(cam.maxPan, -cam.minPan) + 0.5 * cam.horizontalOpeningAngle;
  r.ballInReach += toBall.norm() <= cam.maxDistance && std::abs(bearing) <= reach ? 1.0 : 0.0;
  r.ballDistance += toBall.norm();
}

// The robot's confirmed opponent tracks at the sample's time against the other team's robots.
void sampleOpponents(const pipeline::MappingStage& mapping, const world::World& w,
                     TeamRobotResult& r) {
  std::vector<Eigen::Vector2d> tracks;
  if (const team::OpponentTracker* tracker = mapping.opponentTracker()) {
    for (const team::OpponentTracker::Track& t : tracker->tracks()) {
      if (tracker->confirmed(t)) {
        tracks.push_back(t.filter.predicted(w.time()).position());
      }
    }
  }
  std::vector<Eigen::Vector2d> opponents;
  for (const world::WorldObject& o : w.objects()) {
    if (o.kind == world::ObjectKind::Robot && o.obstacle && o.team != r.team) {
      opponents.push_back(o.footprint.centre);
    }
  }
  r.opponents += scoreOpponents(tracks, opponents);
}

// The ball both ways: the robot's own model, and the one its gaze was given this frame (the team
// ball where the own one was invalid).
void sampleBall(const PipelineTeam& team, std::size_t k, const world::World& w,
                const world::RobotFrame& f, double lostValidity, TeamRobotResult& r) {
  const pipeline::GazeFeed* feed = team.last(k).mapping.gaze;
  const grid::BallModel& used = feed != nullptr ? feed->ball : f.ballModel;
  r.ballKnown += f.ballModel.validity >= lostValidity ? 1.0 : 0.0;
  r.ballValidityWithTeam += used.validity;
  const bool known = used.validity >= lostValidity;
  r.ballKnownWithTeam += known ? 1.0 : 0.0;
  r.teamBallShare += feed != nullptr && feed->ballSource == pipeline::BallSource::Team ? 1.0 : 0.0;
  if (known) {
    r.ballError += (used.position - w.ball().position).norm();
    ++r.ballErrorSamples;
  }
}

void sampleRobot(PipelineTeam& team, std::size_t k, const world::World& w,
                 const world::TruthGrid& truth, double lostValidity,
                 const std::vector<char>& observedByTeam, int shareFactor, MissedObstacles& missed,
                 TeamRobotResult& r) {
  pipeline::MappingStage& mapping = team.pipeline(k).mapping();
  const world::RobotFrame& f = w.frame(team.worldIndex(k));
  const int self = w.robot(team.worldIndex(k)).object;
  const Coverage c = observed(mapping.obstacleMap(), w.field(), f.truth.pose);
  r.own.ballValidity += f.ballModel.validity;
  sampleBall(team, k, w, f, lostValidity, r);
  sampleBallReach(w, f, mapping.parameters().camera, r);
  r.own.fieldObserved += c.fieldObserved;
  r.own.frontObserved += c.frontObserved;
  r.ownAccuracy += mapAccuracy(mapping.obstacleMap(), w, truth, self);
  const grid::OccupancyGridMap& fused = mapping.composeOccupancyMap();
  r.fusedObserved += observed(fused, w.field(), f.truth.pose).fieldObserved;
  r.fusedAccuracy += mapAccuracy(fused, w, truth, self);
  sampleResolution(mapping.obstacleMap(), fused, observedByTeam, w.field(), shareFactor, r);
  missed.sample(fused, w);
  sampleOpponents(mapping, w, r);
}

}  // namespace

TeamResult runTeam(const world::Scenario& scenario, const TeamOptions& options) {
  world::World w =
      options.seed != 0 ? world::World(scenario, options.seed) : world::World(scenario);
  pipeline::MappingStageParameters mapping;
  mapping.mapping = options.mapping;
  mapping.team = options.team;
  mapping.shareWithTeam = options.share;
  if (!options.teamAware) {
    mapping.team.teamGazeWeight = 0.0;  // each robot's gaze works from its own map
  }
  pipeline::GazeStageParameters gaze;
  gaze.gaze = options.gaze;
  PipelineTeam team(w, 1, mapping, gaze);
  TeamResult result;
  std::vector<TeamRobotResult> robots(team.size());
  for (std::size_t k = 0; k < team.size(); ++k) {
    robots[k].team = team.pipeline(k).identity().team;
    robots[k].id = team.pipeline(k).identity().robot;
  }
  const double resolution = team.pipeline(0).mapping().obstacleMap().resolution();
  std::vector<MissedObstacles> missed;
  for (std::size_t k = 0; k < team.size(); ++k) {
    missed.emplace_back(w, team.worldIndex(k), options.mapping);
  }
  double nextSample = options.sampleInterval;
  while (w.time() < options.duration) {
    w.step();
    team.step(w);
    for (std::size_t k = 0; k < team.size(); ++k) {
      const pipeline::MappingOutputs& out = team.last(k).mapping;
      robots[k].sharesSent += out.share != nullptr ? 1 : 0;
      const world::RobotFrame& f = w.frame(team.worldIndex(k));
      if (f.perceived && out.frame.status == grid::FrameStatus::Updated) {
        robots[k].filters.add(team.pipeline(k).mapping().modeling().sensorModel().lastDecisions(),
                              f.truth.scanlines);
      }
      missed[k].frame(w);
    }
    if (w.time() + 1e-9 < nextSample) {
      continue;
    }
    nextSample += options.sampleInterval;
    ++result.samples;
    const world::TruthGrid truth = w.truthGrid(resolution, world::TruthOptions{});
    const std::vector<char> observedByTeam = sampleUnion(team, w, result);
    for (std::size_t k = 0; k < team.size(); ++k) {
      sampleRobot(team, k, w, truth, options.gaze.ballLostValidity, observedByTeam,
                  options.team.shareDownsamplingFactor, missed[k], robots[k]);
    }
  }
  const double n = result.samples > 0 ? result.samples : 1.0;
  result.unionObserved /= n;
  result.unionReachable /= n;
  for (std::size_t k = 0; k < team.size(); ++k) {
    TeamRobotResult r = robots[k];
    r.own.ballValidity /= n;
    r.own.fieldObserved /= n;
    r.own.frontObserved /= n;
    r.ownAccuracy /= n;
    r.fusedObserved /= n;
    r.ballInReach /= n;
    r.ballDistance /= n;
    r.fusedAccuracy /= n;
    r.ballValidityWithTeam /= n;
    r.ballKnown /= n;
    r.ballKnownWithTeam /= n;
    r.teamBallShare /= n;
    r.teammateBlocks /= n;
    r.fusedUnobserved /= n;
    r.missed = missed[k].summary();
    r.ballError /= r.ballErrorSamples > 0 ? r.ballErrorSamples : 1;
    r.sharesFused = static_cast<int>(team.pipeline(k).mapping().sharesFused());
    r.bytesPerSecond = w.time() > 0.0 ? static_cast<double>(team.bytesSent(k)) / w.time() : 0.0;
    result.robots.push_back(r);
  }
  return result;
}

}  // namespace eval
