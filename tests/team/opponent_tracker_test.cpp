// Opponent modelling (8.1): unexplained obstacle clusters, tracks, map objects.
#include "team/opponent_tracker.hpp"

#include <gtest/gtest.h>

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

TEST(OpponentTracker, ConfirmsTracksPredictsAndDropsThem) {
  TeamParameters p;
  p.opponentConfirmHits = 3;
  p.opponentTrackMaxAge = 2.0;
  p.opponentGateDistance = 0.5;
  OpponentTracker tracker(p);
  grid::DynamicMapObjectList list;
  // An opponent walking at 0.3 m/s along x, seen every 0.1 s; a blip far away once.
  tracker.updateWithDetections({{{1.0, 0.0}, 0.02, 8}}, 0.0);
  tracker.writeTo(list, 0.0);
  EXPECT_TRUE(list.empty()) << "one detection is no opponent yet";
  tracker.updateWithDetections({{{1.03, 0.0}, 0.02, 8}, {{-2.0, 1.0}, 0.02, 8}}, 0.1);
  tracker.updateWithDetections({{{1.06, 0.0}, 0.02, 8}}, 0.2);
  ASSERT_EQ(tracker.tracks().size(), 2U);
  EXPECT_EQ(tracker.tracks()[0].hits, 3);
  EXPECT_EQ(tracker.tracks()[1].hits, 1);
  tracker.writeTo(list, 0.2);
  ASSERT_EQ(list.size(), 1U);
  const grid::Guid guid = OpponentTracker::guid(tracker.tracks()[0].id);
  const grid::MapObject* opponent = list.find(guid);
  ASSERT_NE(opponent, nullptr);
  EXPECT_EQ(opponent->kind, grid::MapObjectKind::Opponent);
  // Smoothed by σ = 0.1 m measurements: between the first and the last detection.
  EXPECT_GT(opponent->model.position.x(), 1.0);
  EXPECT_LE(opponent->model.position.x(), 1.06);
  EXPECT_GT(tracker.tracks()[0].filter.state()(2), 0.0) << "it walks towards +x";
  // Between detections the object moves with the prediction and loses confidence.
  const double confidenceNow = opponent->model.confidence;
  tracker.writeTo(list, 1.2);
  const grid::MapObject* later = list.find(guid);
  EXPECT_GT(later->model.position.x(), 1.06);
  EXPECT_LT(later->model.confidence, confidenceNow);
  EXPECT_DOUBLE_EQ(later->model.time, 0.2);
  // Not detected for more than opponent-track-max-age: gone from the tracks and the list.
  tracker.updateWithDetections({}, 2.21);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.writeTo(list, 2.21);
  EXPECT_TRUE(list.empty());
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
  explanations.addDisc({-1.0, 0.0}, 0.2 + p.opponentExplainedMargin);
  tracker.update(map, explanations, 1.0);
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_NEAR(tracker.tracks()[0].filter.state()(0), 0.875, 1e-9);  // the arc's cell centres
}

}  // namespace
}  // namespace team
