// Map objects and lists of 6.1.5.
#include "grid/map_object.hpp"

#include <gtest/gtest.h>

namespace grid {
namespace {

OccupancyGridMap carpet() {
  return OccupancyGridMap(FieldGeometry().carpetGrid(0.05));
}

MapObject teammateAt(const Eigen::Vector2d& p, double confidence, double time = 0.0) {
  MapObjectModel model;
  model.position = p;
  model.size = {0.3, 0.3};
  model.confidence = confidence;
  model.time = time;
  return {MapObjectKind::Teammate, "mate", model, std::make_shared<MapObjectDrawingCircle>(),
          std::make_shared<MapObjectEntropyEstimatorGaussian>()};
}

TEST(MapObjectModel, GeneratesCovarianceFromSizeWhenNoneGiven) {
  MapObjectModel model;
  model.size = {0.2, 0.2};
  // 6.22 with d = 0.2 and (a, b) = (0.5, 0.5): σ = 0.1 m, Σ = diag(0.01, 0.01).
  const Eigen::Matrix2d sigma = model.effectiveCovariance();
  EXPECT_NEAR(sigma(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(sigma(1, 1), 0.01, 1e-12);
  model.covariance = Eigen::Matrix2d::Identity() * 0.5;
  EXPECT_NEAR(model.effectiveCovariance()(0, 0), 0.5, 1e-12);
}

TEST(MapObjectList, AddUpdateRemoveByGuid) {
  DynamicMapObjectList list;
  const Guid guid = makeGuid(MapObjectKind::Teammate, 2);
  EXPECT_EQ(guidKind(guid), MapObjectKind::Teammate);
  EXPECT_TRUE(list.add(guid, teammateAt({1.0, 0.0}, 1.0)));
  EXPECT_FALSE(list.add(guid, teammateAt({2.0, 0.0}, 1.0)));  // taken
  EXPECT_DOUBLE_EQ(list.find(guid)->model.position.x(), 1.0);
  MapObjectModel moved = list.find(guid)->model;
  moved.position = {1.5, 0.5};
  EXPECT_TRUE(list.update(guid, moved));
  EXPECT_DOUBLE_EQ(list.find(guid)->model.position.y(), 0.5);
  moved.position.x() = std::nan("");
  EXPECT_FALSE(list.update(guid, moved));  // a NaN never reaches the map
  EXPECT_DOUBLE_EQ(list.find(guid)->model.position.x(), 1.5);
  EXPECT_FALSE(list.update(makeGuid(MapObjectKind::Teammate, 9), moved));
  EXPECT_TRUE(list.remove(guid));
  EXPECT_FALSE(list.remove(guid));
  EXPECT_TRUE(list.empty());
}

TEST(MapObjectList, RemovesObjectsOlderThanMaxAge) {
  DynamicMapObjectList list;
  list.add(makeGuid(MapObjectKind::Teammate, 1), teammateAt({1.0, 0.0}, 1.0, 1.0));
  list.add(makeGuid(MapObjectKind::Teammate, 2), teammateAt({1.0, 1.0}, 1.0, 2.5));
  EXPECT_EQ(list.removeOlderThan(3.0, 1.0), 1);
  EXPECT_EQ(list.size(), 1U);
  EXPECT_NE(list.find(makeGuid(MapObjectKind::Teammate, 2)), nullptr);
}

TEST(DynamicMapObjectList, MergesByBayesWithConfidence) {
  DynamicMapObjectList list;
  list.add(makeGuid(MapObjectKind::Teammate, 1), teammateAt({0.0, 0.0}, 0.5));
  auto map = carpet();
  map.cell(map.worldToCell({0.0, 0.0})).setValue(0.6F);
  EXPECT_GT(list.drawInto(map), 20);
  // Value 0.5 + 0.5·0.5 = 0.75 merged by 2.10 into 0.6: 0.45/(0.45 + 0.1) = 0.818182.
  EXPECT_NEAR(map.cell(map.worldToCell({0.0, 0.0})).getValue(), 0.818182F, 1e-5F);
  EXPECT_NEAR(map.cell(map.worldToCell({0.1, 0.0})).getValue(), 0.75F, 1e-5F);
  EXPECT_FLOAT_EQ(map.cell(map.worldToCell({0.3, 0.0})).getValue(), 0.5F);
}

TEST(StaticMapObjectList, FieldObjectsOverwriteTheMap) {
  const FieldGeometry field;
  const StaticMapObjectList list(field);
  EXPECT_EQ(list.size(), 7U);  // 2 goals, 2 poles, 3 line crossings
  auto map = carpet();
  for (auto& c : map.cells()) {
    c.setValue(0.1F);  // all seen free
  }
  list.drawInto(map);
  EXPECT_FLOAT_EQ(map.cell(map.worldToCell({3.25, 0.0})).getValue(), 1.0F);  // goal box
  EXPECT_FLOAT_EQ(map.cell(map.worldToCell({0.0, 2.4})).getValue(), 1.0F);   // pole
  EXPECT_FLOAT_EQ(map.cell(map.worldToCell({1.2, 0.0})).getValue(), 0.1F);   // cross: no obstacle
  EXPECT_FLOAT_EQ(map.cell(map.worldToCell({2.0, 1.0})).getValue(), 0.1F);
}

TEST(MapObjectList, EntropyOfAnObjectGrowsAsConfidenceFalls) {
  DynamicMapObjectList list;
  const Guid ball = makeGuid(MapObjectKind::Ball, 0);
  list.add(ball, teammateAt({0.5, 0.5}, 0.8));
  float peak = -1.0F;
  auto collect = [&](const MapObject&, const EntropyContribution& c) { peak = c.peakEntropy; };
  list.forEachEntropy([](const MapObject&) { return 1.0F; }, collect);
  EXPECT_NEAR(peak, 0.2F, 1e-6F);  // 1 − confidence
  MapObjectModel m = list.find(ball)->model;
  m.confidence = 0.3;
  list.update(ball, m);
  list.forEachEntropy([](const MapObject&) { return 0.5F; }, collect);
  EXPECT_NEAR(peak, 0.35F, 1e-6F);  // priority 0.5 · (1 − 0.3)
  peak = -1.0F;
  list.forEachEntropy([](const MapObject&) { return 0.0F; }, collect);
  EXPECT_FLOAT_EQ(peak, -1.0F);  // priority 0 contributes nothing
}

}  // namespace
}  // namespace grid
