#include "gui/gait_top_adapter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace attendant::gui {
namespace {

constexpr SoleSize kSole{0.24, 0.14};

// Shoelace formula; > 0 for a counter-clockwise polygon.
double signedArea(const QPolygonF& polygon) {
  double twice = 0.0;
  for (int i = 0; i < polygon.size(); ++i) {
    const QPointF& a = polygon[i];
    const QPointF& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

msg::GaitState stance(msg::GaitState::Support support) {
  msg::GaitState g;
  g.header.frame_id = "odom";
  g.support = support;
  g.single_support = support != msg::GaitState::Support::kBoth;
  g.left_foot = {true, {1.0, 0.1, 0.0}, -1};
  g.right_foot = {false, {1.0, -0.1, 0.0}, -1};
  return g;
}

TEST(GaitTopAdapterTest, SingleSupportPolygonIsTheStanceSole) {
  const widgets::GaitTopState left = gaitTopState(stance(msg::GaitState::Support::kLeft), kSole);
  EXPECT_TRUE(left.left_on_ground);
  EXPECT_FALSE(left.right_on_ground);
  ASSERT_EQ(left.support_polygon.size(), 4);
  EXPECT_NEAR(signedArea(left.support_polygon), 0.24 * 0.14, 1e-12);
  const QRectF box = left.support_polygon.boundingRect();
  EXPECT_NEAR(box.left(), 0.88, 1e-12);
  EXPECT_NEAR(box.right(), 1.12, 1e-12);
  EXPECT_NEAR(box.top(), 0.03, 1e-12);  // QRectF's top is the smallest y
  EXPECT_NEAR(box.bottom(), 0.17, 1e-12);

  const widgets::GaitTopState right = gaitTopState(stance(msg::GaitState::Support::kRight), kSole);
  EXPECT_FALSE(right.left_on_ground);
  EXPECT_TRUE(right.right_on_ground);
  EXPECT_NEAR(right.support_polygon.boundingRect().bottom(), -0.03, 1e-12);
}

TEST(GaitTopAdapterTest, DoubleSupportPolygonIsTheHullOfBothSoles) {
  msg::GaitState g = stance(msg::GaitState::Support::kBoth);
  const widgets::GaitTopState side_by_side = gaitTopState(g, kSole);
  ASSERT_EQ(side_by_side.support_polygon.size(), 4);  // collinear corners dropped
  EXPECT_NEAR(signedArea(side_by_side.support_polygon), 0.24 * 0.34, 1e-12);

  // The left foot 0.3 m ahead: a hexagon, the 0.54 m x 0.34 m bounding box less the two
  // 0.3 m x 0.2 m corner triangles beside the feet.
  g.left_foot.pose.x = 1.3;
  const widgets::GaitTopState staggered = gaitTopState(g, kSole);
  EXPECT_EQ(staggered.support_polygon.size(), 6);
  EXPECT_NEAR(signedArea(staggered.support_polygon), 0.54 * 0.34 - 2 * (0.5 * 0.3 * 0.2), 1e-12);
}

TEST(GaitTopAdapterTest, RotatedSolesKeepTheirSize) {
  msg::GaitState g = stance(msg::GaitState::Support::kLeft);
  g.left_foot.pose.yaw = M_PI / 2;  // the sole's length along y now
  const QRectF box = gaitTopState(g, kSole).support_polygon.boundingRect();
  EXPECT_NEAR(box.width(), 0.14, 1e-12);
  EXPECT_NEAR(box.height(), 0.24, 1e-12);
  EXPECT_NEAR(box.center().x(), 1.0, 1e-12);
  EXPECT_NEAR(box.center().y(), 0.1, 1e-12);
}

TEST(GaitTopAdapterTest, PointsAndStepsStayInTheWalkingFrame) {
  msg::GaitState g = stance(msg::GaitState::Support::kLeft);
  g.header.stamp = Stamp::fromSeconds(2.5);
  g.heading = 0.3;
  g.zmp_reference = {1.01, 0.09};
  g.zmp_actual = {1.02, 0.08};
  g.cog_position = {1.0, 0.05};
  g.footsteps = {{false, {1.2, -0.1, 0.1}, 4}, {true, {1.4, 0.1, 0.2}, 5}};
  const widgets::GaitTopState s = gaitTopState(g, {0.2, 0.1});
  EXPECT_DOUBLE_EQ(s.time_s, 2.5);
  EXPECT_DOUBLE_EQ(s.heading, 0.3);
  EXPECT_EQ(s.zmp_reference, QPointF(1.01, 0.09));
  EXPECT_EQ(s.zmp_actual, QPointF(1.02, 0.08));
  EXPECT_EQ(s.cog, QPointF(1.0, 0.05));
  ASSERT_EQ(s.planned.size(), 2u);
  EXPECT_FALSE(s.planned[0].left);
  EXPECT_DOUBLE_EQ(s.planned[1].x, 1.4);
  EXPECT_DOUBLE_EQ(s.planned[1].yaw, 0.2);
  EXPECT_DOUBLE_EQ(s.foot_length, 0.2);
  EXPECT_DOUBLE_EQ(s.foot_width, 0.1);
}

TEST(GaitTopAdapterTest, SoleSizeIsTheGaitConfig) {
  Config config;
  ASSERT_TRUE(config.set("gait.foot_length", "0.3").isOk());
  const SoleSize sole = soleSize(config);
  EXPECT_DOUBLE_EQ(sole.length, 0.3);
  EXPECT_DOUBLE_EQ(sole.width, 0.14);
}

TEST(GaitTopAdapterTest, HullOfFewPointsIsThePoints) {
  EXPECT_EQ(convexHull({}).size(), 0);
  EXPECT_EQ(convexHull({{1, 1}, {1, 1}}).size(), 1);
  EXPECT_EQ(convexHull({{0, 0}, {1, 0}, {0.5, 0.2}, {1, 1}, {0, 1}, {0.5, 0.5}}).size(), 4);
}

}  // namespace
}  // namespace attendant::gui
