#include "world/obstacle_perceptor.hpp"

#include <algorithm>
#include <cmath>

namespace world {
namespace {

// The true geometry of one scanline: its ground line (scene frame) and what it meets first.
struct Column {
  bool ground = false;  // some ground within reach in this column
  Eigen::Vector2d s0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  double length = 0.0;
  bool topOnGround = false;
  Eigen::Vector2d top = Eigen::Vector2d::Zero();
  ShadowHit hit;
};

}  // namespace

ObstaclePerceptor::ObstaclePerceptor(const CameraRig& camera,
                                     const ObstaclePerceptorParameters& parameters)
    : camera_(camera), params_(parameters) {}

double ObstaclePerceptor::scanlineU(int index) const {
  const int n = std::max(params_.scanlineCount, 1);
  return -1.0 + (2.0 * index + 1.0) / n;
}

void ObstaclePerceptor::perceive(const PanTilt& trueHead, const PanTilt& measuredHead,
                                 const OcclusionScene& scene, Random& rng,
                                 std::vector<grid::ScanlinePercept>& percepts,
                                 std::vector<ScanlineTruth>* truth) const {
  CameraView view;
  view.trueCamera = camera_.nominalPose(trueHead);
  view.nominalCamera = camera_.nominalPose(measuredHead);
  Random unused(0);
  perceive(view, scene, rng, unused, nullptr, percepts, truth);
}

void ObstaclePerceptor::perceive(const CameraView& view, const OcclusionScene& scene, Random& rng,
                                 Random& errorRng, CameraState* state,
                                 std::vector<grid::ScanlinePercept>& percepts,
                                 std::vector<ScanlineTruth>* truth) const {
  percepts.clear();
  if (truth != nullptr) {
    truth->clear();
  }
  const CameraParameters& cp = camera_.parameters();
  const double maxDistance = cp.maxDistance;
  const double cameraHeight = view.trueCamera.translation().z();
  const Eigen::Vector2d& origin = view.sceneOrigin;
  const int n = params_.scanlineCount;

  // Persistent false spots: the old ones fade, a new one may appear somewhere in view (on the
  // ground line of a random column, uniformly along it).
  std::vector<Eigen::Vector2d> spots;  // robot frame
  if (state != nullptr && cp.phantomRate > 0.0) {
    std::erase_if(state->phantoms, [&](const PhantomSpot& p) { return p.until <= view.time; });
    if (errorRng.bernoulli(cp.phantomRate)) {
      const double u = errorRng.uniform(-1.0, 1.0);
      const double v = errorRng.uniform(-1.0, 1.0);
      if (const auto g = camera_.groundIntersection(view.trueCamera, u, v);
          g && g->norm() < maxDistance) {
        state->phantoms.push_back(
            {view.robotTworld.inverse() * *g, view.time + cp.phantomLifetime});
      }
    }
    for (const PhantomSpot& p : state->phantoms) {
      spots.push_back(view.robotTworld * p.position);
    }
  }

  // Pass 1: the true geometry of every column (a neighbour's hit decides "partly hidden").
  std::vector<Column> columns(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Column& c = columns[static_cast<std::size_t>(i)];
    const double u = scanlineU(i);
    const std::optional<Eigen::Vector2d> bottom =
        camera_.groundIntersection(view.trueCamera, u, -1.0);
    if (!bottom || bottom->norm() >= maxDistance) {
      continue;
    }
    c.ground = true;
    c.s0 = *bottom;
    const std::optional<Eigen::Vector2d> top = camera_.groundIntersection(view.trueCamera, u, 1.0);
    if (top && top->norm() <= maxDistance && (*top - c.s0).norm() > 1e-9) {
      c.direction = (*top - c.s0).normalized();
      c.length = (*top - c.s0).norm();
      c.topOnGround = true;
      c.top = *top;
    } else {
      // The column's rays span a plane through the camera; its ground line runs towards the
      // horizon ray of that plane, the mix of the lower and upper edge rays with zero height.
      const Eigen::Vector3d r1 = camera_.rayDirection(view.trueCamera, u, -1.0);
      const Eigen::Vector3d r2 = camera_.rayDirection(view.trueCamera, u, 1.0);
      const double lambda = r1.z() / (r1.z() - r2.z());
      const Eigen::Vector3d horizon = r1 + lambda * (r2 - r1);
      c.direction = Eigen::Vector2d(horizon.x(), horizon.y()).normalized();
      const double b = c.s0.dot(c.direction);
      c.length = -b + std::sqrt(b * b - c.s0.squaredNorm() + maxDistance * maxDistance);
    }
    c.hit = scene.firstHit(c.s0 - origin, c.direction, c.length);
  }
  const auto hitDistance = [&](const Column& c) {
    return c.hit.kind == ShadowHit::Kind::None ? 1e9 : (c.s0 + c.hit.s * c.direction).norm();
  };
  const auto hitObject = [&](const Column& c) {
    return c.hit.kind == ShadowHit::Kind::None
               ? -1
               : scene.occluders()[static_cast<std::size_t>(c.hit.occluder)].object;
  };

  // Pass 2: what the perception makes of each column.
  // (`blurred` marks base points a switched-on blur acted on.)
  const bool blurOn = cp.blurMissPerSpeed > 0.0 || cp.blurStdDevPerSpeed > 0.0;
  const double blur = blurOn ? blurExcess(cp, view.panSpeed) : 0.0;
  for (int i = 0; i < n; ++i) {
    const Column& c = columns[static_cast<std::size_t>(i)];
    const double u = scanlineU(i);
    grid::ScanlinePercept percept;
    ScanlineTruth known;
    percept.start = camera_.groundPointClipped(view.nominalCamera, u, -1.0);
    // A ground point (robot frame) of this column seen in the image, as the perception reports
    // it: its pixel projected with the nominal chain.
    const auto reported = [&](const Eigen::Vector2d& g, double z, double extraStdDev) {
      const std::optional<Eigen::Vector2d> pixel =
          camera_.projectToImage(view.trueCamera, Eigen::Vector3d(g.x(), g.y(), z));
      double v = pixel ? pixel->y() : -1.0;
      // dv/dθ turns the angular jitter into image units.
      const double slope = camera_.verticalSlope(v);
      v = std::clamp(v + slope * rng.normal(params_.basePointStdDev), -1.0, 1.0);
      if (extraStdDev > 0.0) {
        v = std::clamp(v + camera_.verticalSlope(v) * errorRng.normal(extraStdDev), -1.0, 1.0);
      }
      return camera_.groundPointClipped(view.nominalCamera, u, v);
    };
    // The free percept at the column's upper end.
    const auto freeToEnd = [&]() {
      percept.kind = grid::PerceptClass::Free;
      if (c.topOnGround) {
        percept.point = camera_.groundPointClipped(view.nominalCamera, u, 1.0);
        known.groundPoint = c.top;
      } else {
        const Eigen::Vector2d end = c.s0 + c.length * c.direction;
        const std::optional<Eigen::Vector2d> pixel =
            camera_.projectToImage(view.trueCamera, Eigen::Vector3d(end.x(), end.y(), 0.0));
        percept.point = camera_.groundPointClipped(view.nominalCamera, u, pixel ? pixel->y() : 1.0);
        known.groundPoint = end;
      }
    };
    const auto push = [&]() {
      percepts.push_back(percept);
      if (truth != nullptr) {
        truth->push_back(known);
      }
    };
    if (!c.ground) {
      // No ground within reach in this column: nothing to report but an empty free beam.
      percept.kind = grid::PerceptClass::Free;
      percept.point = percept.start;
      push();
      continue;
    }
    if (c.hit.kind == ShadowHit::Kind::Inside) {
      const Occluder& o = scene.occluders()[static_cast<std::size_t>(c.hit.occluder)];
      percept.kind = grid::PerceptClass::Partial;
      percept.point = percept.start;
      known.object = o.object;
      known.groundPoint = c.s0;
      push();
      continue;
    }

    // The free stretch before the first obstacle: a false obstacle point may lie on it (the
    // ball, a persistent spot, a line or shadow), the nearest of those that fire wins.
    const double freeLength = c.hit.kind == ShadowHit::Kind::Entry ? c.hit.s : c.length;
    std::optional<double> falseAt;
    if (cp.ballObstacleRate > 0.0 && view.ball) {
      const std::optional<double> s =
          discEntry(c.s0, c.direction, freeLength, *view.ball, view.ballRadius);
      if (s && errorRng.bernoulli(cp.ballObstacleRate)) {
        falseAt = *s;
        known.ball = true;
      }
    }
    for (const Eigen::Vector2d& spot : spots) {
      const std::optional<double> s =
          discEntry(c.s0, c.direction, freeLength, spot, cp.phantomRadius);
      if (s && (!falseAt || *s < *falseAt) && errorRng.bernoulli(cp.phantomDetection)) {
        falseAt = *s;
        known.ball = false;
        known.phantom = true;
      }
    }
    if (cp.falsePositiveRate > 0.0 && errorRng.bernoulli(cp.falsePositiveRate)) {
      const double s = errorRng.uniform(0.0, freeLength);
      if (!falseAt || s < *falseAt) {
        falseAt = s;
        known.ball = false;
        known.phantom = false;
      }
    }
    if (falseAt) {
      const Eigen::Vector2d g = c.s0 + *falseAt * c.direction;
      known.falsePositive = !known.ball;
      known.groundPoint = g;
      known.blurred = blur > 0.0;
      percept.kind = grid::PerceptClass::Obstacle;
      percept.point = reported(g, 0.0, cp.blurStdDevPerSpeed * blur);
      push();
      continue;
    }
    if (c.hit.kind == ShadowHit::Kind::None) {
      freeToEnd();
      push();
      continue;
    }

    const Occluder& o = scene.occluders()[static_cast<std::size_t>(c.hit.occluder)];
    const Eigen::Vector2d g = c.s0 + c.hit.s * c.direction;
    known.object = o.object;
    known.groundPoint = g;
    known.onBase = o.footprint.contact(g - origin).distance <= 1e-6;
    if (o.kind == ObjectKind::GoalPost && cp.goalPostObstacleRate < 1.0 &&
        !errorRng.bernoulli(cp.goalPostObstacleRate)) {
      // The colour table knows the goal: the search stops at its base, nothing is reported
      // beyond it.
      known.goalPost = true;
      percept.kind = grid::PerceptClass::Free;
      percept.point = reported(g, 0.0, 0.0);
      push();
      continue;
    }
    known.blurred = blur > 0.0;
    const bool partlyHidden =
        i == 0 || i == n - 1 ||
        std::any_of(columns.begin() + std::max(i - 1, 0), columns.begin() + std::min(i + 2, n),
                    [&](const Column& other) {
                      return hitObject(other) >= 0 && hitObject(other) != o.object &&
                             hitDistance(other) < g.norm();
                    });
    const double miss =
        std::min(missProbability(cp, g.norm(), partlyHidden) + cp.blurMissPerSpeed * blur, 1.0);
    if (miss > 0.0 && errorRng.bernoulli(miss)) {
      known.missed = true;
      freeToEnd();
      known.groundPoint = g;
      push();
      continue;
    }
    double z = 0.0;
    if (params_.outlierRate > 0.0 && rng.bernoulli(params_.outlierRate)) {
      known.outlier = true;
      z = rng.uniform(params_.outlierMinHeight, params_.outlierMaxHeight) *
          std::min(o.height, cameraHeight);
    }
    percept.kind = grid::PerceptClass::Obstacle;
    percept.point = reported(g, z, cp.blurStdDevPerSpeed * blur);
    push();
  }
}

}  // namespace world
