// Opponent modelling (8.1): unexplained obstacle clusters, tracks, map objects.
#include "team/opponent_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "grid/field_geometry.hpp"

namespace team {
namespace {

TEST(ConnectedComponents, EightConnectedByHand) {
  // 1 1 0 0
  // 0 0 0 1
  // 0 0 1 0   (cells 7 = (3, 1) and 10 = (2, 2) touch diagonally)
  const std::vector<std::uint8_t> mask = {1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0};
  const auto components = connectedComponents(mask, 4, 3);
  ASSERT_EQ(components.size(), 2U);
  EXPECT_EQ(components[0], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(components[1], (std::vector<std::size_t>{7, 10}));
}

TEST(FindUnexplainedObstacles, SkipsExplainedCellsAndSizesOutOfRange) {
  // 20 × 20 cells of 0.1 m from world (0, 0).
  grid::OccupancyGridMap map(20, 20, 0.1, Eigen::Isometry2d::Identity());
  // Blob 1: cells (2..3, 2) → centres (0.25, 0.25), (0.35, 0.25): centroid (0.3, 0.25).
  map.cell(2, 2).setValue(0.9F);
  map.cell(3, 2).setValue(0.9F);
  // Blob 2 around (1.55, 1.55), explained by a teammate there.
  map.cell(15, 15).setValue(0.9F);
  map.cell(15, 16).setValue(0.9F);
  // A single weak cell (below opponent-min-occupancy).
  map.cell(10, 2).setValue(0.6F);
  // A wall of 12 cells: 0.12 m² > max area 0.1 m².
  for (int x = 4; x < 16; ++x) {
    map.cell(x, 8).setValue(0.9F);
  }
  Explanations explanations(map);
  explanations.addDisc({1.55, 1.6}, 0.2);
  const auto found = findUnexplainedObstacles(map, explanations, 0.7, 0.015, 0.1);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NEAR(found[0].position.x(), 0.3, 1e-12);
  EXPECT_NEAR(found[0].position.y(), 0.25, 1e-12);
  EXPECT_EQ(found[0].cells, 2);
  EXPECT_NEAR(found[0].area, 0.02, 1e-12);
}

TEST(Explanations, StaticObjectsExplainWithMargin) {
  const grid::FieldGeometry field;
  const grid::GridMapBase carpet = field.carpetGrid(0.05);
  Explanations explanations(carpet);
  explanations.addObjects(grid::StaticMapObjectList(field), 0.15);
  // The left pole at (0, 2.4), radius 0.1: 0.2 m from its centre is within radius + margin.
  const grid::CellIndex nearPole = carpet.worldToCell({0.0, 2.2});
  EXPECT_TRUE(explanations.explained(carpet.linearIndex(nearPole.x(), nearPole.y())));
  const grid::CellIndex field0 = carpet.worldToCell({0.5, 0.5});
  EXPECT_FALSE(explanations.explained(carpet.linearIndex(field0.x(), field0.y())));
  // Only goals: the pole is no longer explained, the goal still is.
  Explanations goalsOnly(carpet);
  const grid::MapObjectKind goals[] = {grid::MapObjectKind::Goal};
  goalsOnly.addObjects(grid::StaticMapObjectList(field), 0.15, goals);
  EXPECT_FALSE(goalsOnly.explained(carpet.linearIndex(nearPole.x(), nearPole.y())));
  const grid::CellIndex goal = carpet.worldToCell({3.2, 0.0});
  EXPECT_TRUE(goalsOnly.explained(carpet.linearIndex(goal.x(), goal.y())));
  // Line crossings draw nothing: the penalty mark explains nothing.
  const grid::CellIndex mark = carpet.worldToCell({-1.2, 0.0});
  EXPECT_FALSE(explanations.explained(carpet.linearIndex(mark.x(), mark.y())));
}

// A frame at `time` seen from the origin, with nothing in view.
OpponentFrame at(double time, Eigen::Vector2d observer = Eigen::Vector2d::Zero()) {
  OpponentFrame f;
  f.time = time;
  f.observer = observer;
  return f;
}

OpponentDetection detection(double x, double y) {
  return {{x, y}, 0.02, 8};
}

TEST(OpponentTracker, ConfirmsTracksPredictsAndDropsThem) {
  TeamParameters p;
  p.opponentConfirmHits = 3;
  p.opponentConfirmFrames = 5;
  p.opponentTrackMaxAge = 2.0;
  OpponentTracker tracker(p);
  grid::DynamicMapObjectList list;
  // An opponent walking at 0.3 m/s along x, seen every 0.1 s; a blip far away once.
  tracker.updateWithDetections({detection(1.0, 0.0)}, at(0.0));
  tracker.writeTo(list, 0.0);
  EXPECT_TRUE(list.empty()) << "one detection is no opponent yet";
  tracker.updateWithDetections({detection(1.03, 0.0), detection(-2.0, 1.0)}, at(0.1));
  tracker.updateWithDetections({detection(1.06, 0.0)}, at(0.2));
  ASSERT_EQ(tracker.tracks().size(), 2U);
  EXPECT_EQ(tracker.hitsInWindow(tracker.tracks()[0]), 3);
  EXPECT_EQ(tracker.hitsInWindow(tracker.tracks()[1]), 1);
  tracker.writeTo(list, 0.2);
  ASSERT_EQ(list.size(), 1U);
  const grid::Guid guid = OpponentTracker::guid(tracker.tracks()[0].id);
  const grid::MapObject* opponent = list.find(guid);
  ASSERT_NE(opponent, nullptr);
  EXPECT_EQ(opponent->kind, grid::MapObjectKind::Opponent);
  // Smoothed: between the first and the last detection.
  EXPECT_GT(opponent->model.position.x(), 1.0);
  EXPECT_LE(opponent->model.position.x(), 1.06);
  EXPECT_GT(tracker.tracks()[0].filter.state()(2), 0.0) << "it walks towards +x";
  // Between detections the object moves with the prediction and loses confidence.
  const double confidenceNow = opponent->model.confidence;
  const double xNow = opponent->model.position.x();
  tracker.writeTo(list, 1.2);
  const grid::MapObject* later = list.find(guid);
  EXPECT_GT(later->model.position.x(), xNow);
  EXPECT_LT(later->model.confidence, confidenceNow);
  EXPECT_DOUBLE_EQ(later->model.time, 0.2);
  // Out of view and not detected for more than opponent-track-max-age: gone from the tracks
  // and the list.
  tracker.updateWithDetections({}, at(2.21));
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.writeTo(list, 2.21);
  EXPECT_TRUE(list.empty());
  // The blip too: 2 misses in its 3 frames could still make 3 of 5, but it is 2.11 s old.
  EXPECT_EQ(tracker.counters().deletedByAge, 2U);
}

TEST(OpponentTracker, MeasurementNoiseGrowsWithDistanceAndWidensTheGate) {
  TeamParameters p;
  p.opponentMeasurementStdDev = 0.05;
  p.opponentMeasurementStdDevPerMetre = 0.05;
  p.opponentGateChiSquare = 9.21;
  // σ(d) = 0.05 + 0.05·d: 0.1 m at 1 m, 0.2 m at 3 m.
  EXPECT_NEAR(OpponentTracker(p).measurementCovariance(1.0)(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(OpponentTracker(p).measurementCovariance(3.0)(1, 1), 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(OpponentTracker(p).measurementCovariance(3.0)(0, 1), 0.0);
  // A track started by a detection at (1, 0) seen from the origin, 1 m away: P = 0.01·I. The
  // next detection comes in the same instant (no prediction: P stays 0.01·I), 0.5 m off.
  //   seen from 1 m: S = 0.01 + 0.01 = 0.02, m² = 0.25 / 0.02 = 12.5 > 9.21: rejected, a new
  //   track starts;
  //   seen from 3 m: S = 0.01 + 0.04 = 0.05, m² = 0.25 / 0.05 = 5 ≤ 9.21: associated; the gain
  //   0.01 / 0.05 = 0.2 moves the track to 1 + 0.2·0.5 = 1.1.
  OpponentTracker near(p);
  near.updateWithDetections({detection(1.0, 0.0)}, at(0.0));
  near.updateWithDetections({detection(1.5, 0.0)}, at(0.0, {2.5, 0.0}));
  ASSERT_EQ(near.tracks().size(), 2U);
  EXPECT_DOUBLE_EQ(near.tracks()[0].filter.state()(0), 1.0);
  OpponentTracker far(p);
  far.updateWithDetections({detection(1.0, 0.0)}, at(0.0));
  far.updateWithDetections({detection(1.5, 0.0)}, at(0.0, {4.5, 0.0}));
  ASSERT_EQ(far.tracks().size(), 1U);
  EXPECT_EQ(far.hitsInWindow(far.tracks()[0]), 2);
  EXPECT_NEAR(far.tracks()[0].filter.state()(0), 1.1, 1e-12);
}

TEST(Association, HungarianFindsTheCheapestAssignment) {
  // Costs          Every assignment: 4+0+2 = 6, 4+5+2 = 11, 1+2+2 = 5, 1+5+3 = 9,
  //   4 1 3                          3+2+2 = 7, 3+0+3 = 6: the least is 5 (0→1, 1→0, 2→2).
  //   2 0 5
  //   3 2 2
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  EXPECT_EQ(solveAssignment(cost), (std::vector<int>{1, 0, 2}));
  EXPECT_TRUE(solveAssignment(Eigen::MatrixXd(0, 0)).empty());
}

TEST(Association, GlobalNearestNeighbourBeatsGreedy) {
  // Squared Mahalanobis distances, tracks × detections, gate 9.21:
  //   A: 1  2        greedy takes A–1 (1) first, then B–2 (9.5) is beyond the gate: B and 2
  //   B: 3  9.5      stay alone, 1 + 9.21/2 + 9.21/2 = 10.21. A–2 + B–1 costs 2 + 3 = 5.
  Eigen::MatrixXd m2(2, 2);
  m2 << 1.0, 2.0, 3.0, 9.5;
  EXPECT_EQ(associate(m2, 9.21), (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
  // Nothing within the gate: nothing associated.
  Eigen::MatrixXd far(1, 1);
  far << 10.0;
  EXPECT_TRUE(associate(far, 9.21).empty());
  // More detections than tracks: the nearer one of two.
  Eigen::MatrixXd two(1, 2);
  two << 4.0, 0.5;
  EXPECT_EQ(associate(two, 9.21), (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(OpponentTracker, ConfirmsThreeHitsOfFiveAndDropsTentativeTracksThatCannot) {
  TeamParameters p;
  p.opponentConfirmHits = 3;
  p.opponentConfirmFrames = 5;
  OpponentTracker tracker(p);
  // Frames:   1  2  3  4  5
  //   A (1,0) H  .  H  .  H   3 hits in 5: confirmed in frame 5 (misses 1, 1, 2, 2 ≤ M−N = 2)
  //   B (−1,0) H  .  .  .     3 misses in 4 frames > 2: 3 of 5 is out of reach, deleted in 4
  tracker.updateWithDetections({detection(1.0, 0.0), detection(-1.0, 0.0)}, at(0.1));
  tracker.updateWithDetections({}, at(0.2));
  tracker.updateWithDetections({detection(1.0, 0.0)}, at(0.3));
  ASSERT_EQ(tracker.tracks().size(), 2U);
  tracker.updateWithDetections({}, at(0.4));
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.counters().deletedTentative, 1U);
  EXPECT_FALSE(tracker.confirmed(tracker.tracks()[0]));
  tracker.updateWithDetections({detection(1.0, 0.0)}, at(0.5));
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_TRUE(tracker.confirmed(tracker.tracks()[0]));
  EXPECT_EQ(tracker.hitsInWindow(tracker.tracks()[0]), 3);
  // The hits decay out of the window (5 frames later none is left); a confirmed track out of
  // view stays until opponent-track-max-age.
  for (int k = 6; k <= 10; ++k) {
    tracker.updateWithDetections({}, at(0.1 * k));
  }
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.hitsInWindow(tracker.tracks()[0]), 0);
  EXPECT_TRUE(tracker.confirmed(tracker.tracks()[0]));
}

TEST(OpponentTracker, AMissInViewDeletesFasterThanOneOutOfView) {
  TeamParameters p;
  p.opponentConfirmHits = 1;
  p.opponentDeleteMisses = 2;
  p.opponentTrackMaxAge = 2.0;
  OpponentTracker tracker(p);
  tracker.updateWithDetections({detection(-1.0, 0.0), detection(1.0, 0.0)}, at(0.0));
  ASSERT_EQ(tracker.tracks().size(), 2U);
  // The robot sees x > 0 free, x < 0 is out of view. Neither is detected again.
  OpponentFrame frame = at(0.1);
  frame.seenFree = [](const Eigen::Vector2d& point) { return point.x() > 0.0; };
  tracker.updateWithDetections({}, frame);
  ASSERT_EQ(tracker.tracks().size(), 2U);
  frame.time = 0.2;  // the second miss in view in a row: (1, 0) is gone after 0.2 s
  tracker.updateWithDetections({}, frame);
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_DOUBLE_EQ(tracker.tracks()[0].filter.state()(0), -1.0);
  EXPECT_EQ(tracker.counters().deletedInView, 1U);
  frame.time = 1.9;  // out of view, (−1, 0) stays for 2 s
  tracker.updateWithDetections({}, frame);
  EXPECT_EQ(tracker.tracks().size(), 1U);
  frame.time = 2.1;
  tracker.updateWithDetections({}, frame);
  EXPECT_TRUE(tracker.tracks().empty());
  EXPECT_EQ(tracker.counters().deletedByAge, 1U);
}

TEST(OpponentTracker, AHitEndsARunOfMissesInView) {
  TeamParameters p;
  p.opponentConfirmHits = 1;
  p.opponentDeleteMisses = 2;
  OpponentTracker tracker(p);
  OpponentFrame frame = at(0.0);
  frame.seenFree = [](const Eigen::Vector2d&) { return true; };
  tracker.updateWithDetections({detection(1.0, 0.0)}, frame);
  // miss, hit, miss: never two in a row.
  for (const bool hit : {false, true, false}) {
    frame.time += 0.1;
    tracker.updateWithDetections(
        hit ? std::vector{detection(1.0, 0.0)} : std::vector<OpponentDetection>{}, frame);
  }
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.tracks()[0].missesInView, 1);
}

TEST(OpponentTracker, ConvergingTracksMerge) {
  TeamParameters p;
  p.opponentConfirmHits = 1;
  p.opponentMeasurementStdDev = 0.1;
  p.opponentMeasurementStdDevPerMetre = 0.0;  // R = 0.01·I everywhere
  p.opponentMergeDistance = 0.5;
  OpponentTracker tracker(p);
  // All in the same instant, so that P changes by the updates only.
  // Frame 1: tracks A at 0 and B at 1, P = 0.01.
  tracker.updateWithDetections({detection(0.0, 0.0), detection(1.0, 0.0)}, at(0.0));
  // Frame 2: detections at 0.4 and 0.6. S = 0.02: A–0.4 and B–0.6 have m² = 0.16/0.02 = 8,
  // the crossed pairs 0.36/0.02 = 18 (beyond 9.21). Gain 0.5: A → 0.2, B → 0.8, P = 0.005.
  // 0.6 apart: two tracks.
  tracker.updateWithDetections({detection(0.4, 0.0), detection(0.6, 0.0)}, at(0.0));
  ASSERT_EQ(tracker.tracks().size(), 2U);
  EXPECT_NEAR(tracker.tracks()[0].filter.state()(0), 0.2, 1e-12);
  EXPECT_NEAR(tracker.tracks()[1].filter.state()(0), 0.8, 1e-12);
  // Frame 3: the same detections. S = 0.015, m² = 0.04/0.015 = 2.67 (crossed: 10.7), gain
  // 1/3: A → 0.2 + 0.2/3 = 4/15, B → 1 − 4/15 = 11/15; 7/15 = 0.467 apart < 0.5: merged into A,
  // the older of two equal tracks, with the hits of both frames.
  tracker.updateWithDetections({detection(0.4, 0.0), detection(0.6, 0.0)}, at(0.0));
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.tracks()[0].id, 1U);
  EXPECT_NEAR(tracker.tracks()[0].filter.state()(0), 4.0 / 15.0, 1e-12);
  EXPECT_EQ(tracker.hitsInWindow(tracker.tracks()[0]), 3);
  EXPECT_EQ(tracker.counters().merged, 1U);
}

TEST(OpponentTracker, TellsTeammatesApartByTheirFreshPoses) {
  const TeamParameters p;  // σt = 0.15 m, v = 0.25 m/s, max σ 0.3 m, σ0 = 0.1 m, k = 0.05
  const OpponentTracker tracker(p);
  // σ(age) = sqrt(0.15² + (0.25·age)²): 0.2 s → sqrt(0.0225 + 0.0025) = 0.158 m; 3 s →
  // sqrt(0.0225 + 0.5625) = 0.765 m > 0.3 m.
  EXPECT_NEAR(tracker.teammateStdDev(0.2), std::sqrt(0.025), 1e-12);
  EXPECT_NEAR(tracker.teammateStdDev(3.0), std::sqrt(0.585), 1e-12);
  const std::vector<TeammatePosition> fresh{{{1.0, 0.0}, 0.0}};
  const std::vector<TeammatePosition> stale{{{1.0, 0.0}, 3.0}};
  // A detection 1 m from the robot: R = 0.15²·I; a fresh pose: S = (0.0225 + 0.0225)·I = 0.045.
  // 0.5 m off: m² = 0.25/0.045 = 5.6 ≤ 9.21, the teammate; 0.7 m off: 0.49/0.045 = 10.9, not.
  const Eigen::Matrix2d r = tracker.measurementCovariance(1.0);
  EXPECT_NEAR(r(0, 0), 0.0225, 1e-12);
  EXPECT_EQ(tracker.teammateOf({1.5, 0.0}, r, fresh), std::optional<std::size_t>(0));
  EXPECT_FALSE(tracker.teammateOf({1.7, 0.0}, r, fresh));
  // Right at a pose 3 s old: no longer the teammate.
  EXPECT_FALSE(tracker.teammateOf({1.0, 0.0}, r, stale));
  // Through the tracker: at the fresh pose no track starts, at the stale one a track does.
  TeamParameters one = p;
  one.opponentConfirmHits = 1;
  OpponentTracker withFresh(one);
  OpponentFrame frame = at(1.0);
  frame.teammates = {{{1.0, 0.0}, 0.2}};
  withFresh.updateWithDetections({detection(1.05, 0.0)}, frame);
  EXPECT_TRUE(withFresh.tracks().empty());
  EXPECT_EQ(withFresh.counters().teammateDetections, 1U);
  OpponentTracker withStale(one);
  frame.teammates = {{{1.0, 0.0}, 3.0}};
  withStale.updateWithDetections({detection(1.05, 0.0)}, frame);
  EXPECT_EQ(withStale.tracks().size(), 1U);
}

TEST(OpponentTracker, NonFiniteDetectionsAreCountedAndIgnored) {
  OpponentTracker tracker(TeamParameters{});
  tracker.updateWithDetections({detection(std::nan(""), 0.0), detection(1.0, 0.0)}, at(0.0));
  EXPECT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.counters().rejectedDetections, 1U);
}

TEST(SeenFreeAround, AllCellsNearThePointUpdatedSinceAndFree) {
  // 10 × 10 cells of 0.1 m from the world origin; the point (0.55, 0.55) is the centre of cell
  // (5, 5). Radius 0.12 m: that cell and its four neighbours (0.1 m away), not the diagonal
  // ones (0.141 m).
  grid::OccupancyGridMap map(10, 10, 0.1, Eigen::Isometry2d::Identity());
  const int frame = map.beginFrame();
  for (const auto& [x, y] : {std::pair{5, 5}, {4, 5}, {6, 5}, {5, 4}, {5, 6}}) {
    map.cell(x, y).setValue(0.1F);
    map.cell(x, y).setUpdateIndex(frame);
  }
  map.cell(4, 4).setValue(0.9F);  // a diagonal cell does not count
  const Eigen::Vector2d point(0.55, 0.55);
  EXPECT_TRUE(seenFreeAround(map, point, 0.12, frame - 1));
  EXPECT_FALSE(seenFreeAround(map, point, 0.12, frame)) << "not updated since that frame";
  EXPECT_FALSE(seenFreeAround(map, point, 0.15, frame - 1)) << "(4, 4) was not seen";
  map.cell(6, 5).setValue(0.9F);
  EXPECT_FALSE(seenFreeAround(map, point, 0.12, frame - 1)) << "an occupied cell: not free";
  EXPECT_FALSE(seenFreeAround(map, {-1.0, 0.5}, 0.12, frame - 1)) << "outside the map";
}

TEST(OpponentTracker, FindsOpponentsInAMapAndIgnoresTeammates) {
  TeamParameters p;
  p.opponentConfirmHits = 1;
  OpponentTracker tracker(p);
  const grid::GridMapBase carpet = grid::FieldGeometry().carpetGrid(0.05);
  grid::OccupancyGridMap map(carpet);
  // Two robot-sized arcs of occupied cells: an opponent at (1, 0), a teammate at (−1, 0).
  for (const double cx : {1.0, -1.0}) {
    for (int dy = -3; dy <= 3; ++dy) {
      // Off the cell boundaries (−3.7 + 0.05·k) so that each point names one cell for sure.
      map.find({cx - 0.14, 0.05 * dy + 0.01})->setValue(0.95F);
    }
  }
  Explanations explanations(carpet);
  OpponentFrame frame = at(1.0);
  // The teammate's arc centroid (−1.125, 0) is 0.125 m from its fresh pose: m² ≈ 0.33.
  frame.teammates = {{{-1.0, 0.0}, 0.1}};
  tracker.update(map, explanations, frame);
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_NEAR(tracker.tracks()[0].filter.state()(0), 0.875, 1e-9);  // the arc's cell centres
  EXPECT_EQ(tracker.counters().teammateDetections, 1U);
}

}  // namespace
}  // namespace team
