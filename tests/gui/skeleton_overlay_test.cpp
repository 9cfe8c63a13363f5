#include <gtest/gtest.h>

#include <QApplication>
#include <QPixmap>

#include "gui/skeleton_adapter.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/camera_view.h"

namespace attendant::gui {
namespace {

msg::Skeletons oneBody(const Eigen::Vector3d& offset) {
  msg::Skeletons skeletons;
  msg::Skeleton body;
  body.body_id = 7;
  for (int j = 0; j < msg::kJointCount; ++j) {
    body.joints[j] = offset + Eigen::Vector3d(0.0, -0.04 * j, 0.0);
    body.states[j] = msg::JointState::kTracked;
  }
  body.joints[static_cast<int>(msg::Joint::kHipCenter)] = offset;
  skeletons.bodies.push_back(body);
  return skeletons;
}

TEST(SkeletonAdapterTest, ProjectsWithTheKinectIntrinsics) {
  const auto camera = CameraProjection::kinectFor(640, 480);
  const auto centre = camera.project(Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(centre);
  EXPECT_DOUBLE_EQ(centre->x(), 319.5);
  EXPECT_DOUBLE_EQ(centre->y(), 239.5);
  const auto right = camera.project(Eigen::Vector3d(1.0, 0.5, 2.0));
  EXPECT_DOUBLE_EQ(right->x(), 319.5 + 525.0 * 0.5);
  EXPECT_DOUBLE_EQ(right->y(), 239.5 + 525.0 * 0.25);
  EXPECT_FALSE(camera.project(Eigen::Vector3d(0, 0, -1)));
  // A half-size image halves the focal length.
  EXPECT_DOUBLE_EQ(CameraProjection::kinectFor(320, 240).fx, 262.5);
}

TEST(SkeletonAdapterTest, AClickPicksTheBodyWithTheNearestJoint) {
  auto skeletons = oneBody(Eigen::Vector3d(-0.5, 0.0, 2.5));  // hip at pixel (214.5, 239.5)
  auto other = oneBody(Eigen::Vector3d(0.5, 0.0, 2.5));       // hip at pixel (424.5, 239.5)
  other.bodies[0].body_id = 9;
  skeletons.bodies.push_back(other.bodies[0]);
  const auto camera = CameraProjection::kinectFor(640, 480);
  EXPECT_EQ(bodyAt(skeletons, camera, QPointF(420, 245)), std::optional<std::uint32_t>(9));
  EXPECT_EQ(bodyAt(skeletons, camera, QPointF(210, 230)), std::optional<std::uint32_t>(7));
  EXPECT_FALSE(bodyAt(skeletons, camera, QPointF(320, 400)));  // nobody within 40 px
  // Untracked joints cannot be clicked.
  for (auto& state : skeletons.bodies[1].states) state = msg::JointState::kNotTracked;
  EXPECT_FALSE(bodyAt(skeletons, camera, QPointF(424.5, 239.5), 20.0));
}

TEST(SkeletonAdapterTest, UntrackedJointsAreLeftOut) {
  auto skeletons = oneBody(Eigen::Vector3d(0, 0, 2));
  for (auto& state : skeletons.bodies[0].states) state = msg::JointState::kNotTracked;
  const auto layers = skeletonLayers(skeletons, CameraProjection::kinectFor(640, 480));
  ASSERT_EQ(layers.size(), 2);
  EXPECT_TRUE(layers[0].items.isEmpty());
  EXPECT_TRUE(layers[1].items.isEmpty());
}

TEST(SkeletonOverlayTest, JointsAreDrawnWhereTheSkeletonProjects) {
  attendant::testing::qtTestApp();
  widgets::CameraView view("camera");
  view.resize(660, 520);
  view.show();
  QImage black(640, 480, QImage::Format_RGB32);
  black.fill(Qt::black);
  view.setImage(black);
  // Hip centre 0.5 m right of the optical axis at 2.5 m: pixel (424.5, 239.5).
  const auto skeletons = oneBody(Eigen::Vector3d(0.5, 0.0, 2.5));
  for (const auto& layer : skeletonLayers(skeletons, CameraProjection::kinectFor(640, 480))) {
    view.setLayer(layer);
  }
  QApplication::processEvents();
  const QImage shown = view.canvas()->grab().toImage();
  const QColor hip = shown.pixelColor(view.imageToWidget(QPointF(424.5, 239.5)).toPoint());
  const QColor expected = bodyColor(7);
  EXPECT_GT(hip.value(), 150);
  EXPECT_NEAR(hip.hue(), expected.hue(), 20);
  // Far from the body nothing is drawn.
  EXPECT_LT(shown.pixelColor(view.imageToWidget(QPointF(100, 400)).toPoint()).value(), 20);
  EXPECT_EQ(view.layerNames(), QStringList({kSkeletonLayer, kIdLayer}));
}

}  // namespace
}  // namespace attendant::gui
