// Escort estimates and skeletons -> camera overlay layers: where the grip-bar
// model, particles, straight edges, face filter, gesture arrow, obstacle
// point and dress patches land in the image, checked against hand-computed
// projections and against the pixels the camera view draws.
#include <gtest/gtest.h>

#include <QApplication>
#include <QPixmap>
#include <algorithm>
#include <cmath>

#include "backend/core/config/config.h"
#include "backend/perception/escort/rgbd_geometry.h"
#include "backend/perception/escort/wheelchair_model.h"
#include "gui/camera_overlay_feeder.h"
#include "gui/dress_patch_adapter.h"
#include "gui/escort_overlay_adapter.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/camera_view.h"

namespace attendant::gui {
namespace {

using widgets::OverlayItem;

// A level camera 1 m above the base origin, looking along x: a base point
// (x, y, z) lands at u = 319.5 - 525 y / x, v = 239.5 + 525 (1 - z) / x.
BaseProjection levelCamera() {
  Eigen::Isometry3d base_from_optical = Eigen::Isometry3d::Identity();
  base_from_optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  base_from_optical.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  return BaseProjection(CameraProjection::kinectFor(640, 480), base_from_optical);
}

QPointF levelPixel(double x, double y, double z) {
  return QPointF(319.5 - 525.0 * y / x, 239.5 + 525.0 * (1.0 - z) / x);
}

void expectNear(const QPointF& actual, const QPointF& expected, double tolerance = 1e-6) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
}

const OverlayItem* firstOf(const widgets::OverlayLayer& layer, OverlayItem::Kind kind) {
  for (const OverlayItem& item : layer.items) {
    if (item.kind == kind) return &item;
  }
  return nullptr;
}

QStringList textsOf(const widgets::OverlayLayer& layer) {
  QStringList texts;
  for (const OverlayItem& item : layer.items) {
    if (item.kind == OverlayItem::Kind::kText) texts << item.text;
  }
  return texts;
}

// A camera view showing a black 640 x 480 image.
class OverlayViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view_.resize(660, 560);
    view_.show();
    QImage black(640, 480, QImage::Format_RGB32);
    black.fill(Qt::black);
    view_.setImage(black);
  }
  QColor colorAt(const QPointF& pixel) {
    QApplication::processEvents();
    return view_.canvas()->grab().toImage().pixelColor(view_.imageToWidget(pixel).toPoint());
  }

  QApplication& app_ = attendant::testing::qtTestApp();  // before any widget
  widgets::CameraView view_{"camera"};
};

TEST(CameraProjectionTest, EscortMountAndProjectionMatchThePerceptions) {
  const Config config;
  const Eigen::Isometry3d mount = cameraMountFromConfig(config, "escort");
  const Eigen::Isometry3d perception_mount = perception::baseFromOpticalMount(
      Eigen::Vector3d(config.getDouble("escort.camera_x"), config.getDouble("escort.camera_y"),
                      config.getDouble("escort.camera_z")),
      degToRad(config.getDouble("escort.camera_pitch_deg")));
  EXPECT_TRUE(mount.isApprox(perception_mount, 1e-12));

  const BaseProjection overlay(CameraProjection::kinectFor(640, 480), mount);
  const perception::RgbdGeometry geometry(perception::PinholeIntrinsics{}, perception_mount);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.625, 0.25, 0.92), Eigen::Vector3d(1.2, -0.3, 1.25),
        Eigen::Vector3d(2.5, 0.4, 0.1)}) {
    Eigen::Vector2f expected;
    ASSERT_TRUE(geometry.project(p.cast<float>(), &expected));
    const auto pixel = overlay.project(p);
    ASSERT_TRUE(pixel);
    expectNear(*pixel, QPointF(expected.x(), expected.y()), 1e-3);
  }
  // Behind the camera: nothing.
  EXPECT_FALSE(overlay.project(Eigen::Vector3d(-1.0, 0.0, 1.45)));
}

TEST(EscortOverlayTest, BarModelLinesLandWhereTheEstimatePutsThem) {
  const std::vector<ModelSegment> edges{
      {Eigen::Vector3d(0.0, -0.25, 0.936), Eigen::Vector3d(0.0, 0.25, 0.936)}};
  msg::WheelchairEstimate estimate;
  estimate.converged = true;
  estimate.confidence = 0.42;
  estimate.lines = 7;
  estimate.pose = {1.0, 0.0, 0.0};
  estimate.grip_bar.translation() = Eigen::Vector3d(1.0, 0.0, 0.92);
  widgets::OverlayLayer layer = barModelLayer(estimate, edges, levelCamera());
  EXPECT_EQ(layer.name, kBarModelLayer);
  const OverlayItem* lines = firstOf(layer, OverlayItem::Kind::kLines);
  ASSERT_NE(lines, nullptr);
  ASSERT_EQ(lines->points.size(), 2);
  // Model (0, -0.25, 0.936) at (1, 0, 0): base (1, -0.25, 0.936).
  expectNear(lines->points[0], QPointF(450.75, 239.5 + 525.0 * 0.064));
  expectNear(lines->points[1], QPointF(188.25, 239.5 + 525.0 * 0.064));
  EXPECT_EQ(lines->color.red(), 255);
  EXPECT_EQ(lines->color.alpha(), 255);
  EXPECT_EQ(textsOf(layer), QStringList{"bar p 0.42, 7 lines"});

  // Turned by 90 deg and shifted: model (0, -0.25) -> base (1.2 + 0.25, 0.1).
  estimate.pose = {1.2, 0.1, kPi / 2};
  estimate.converged = false;
  layer = barModelLayer(estimate, edges, levelCamera());
  lines = firstOf(layer, OverlayItem::Kind::kLines);
  ASSERT_NE(lines, nullptr);
  expectNear(lines->points[0], levelPixel(1.45, 0.1, 0.936), 1e-6);
  expectNear(lines->points[1], levelPixel(0.95, 0.1, 0.936), 1e-6);
  EXPECT_LT(lines->color.alpha(), 255);  // searching: translucent
}

TEST_F(OverlayViewTest, BarModelAtTheHoldingPoseIsDrawnRedOnTheBar) {
  // The feeder with the default escort mount and the built-in model, at the
  // bar filter's prior (the pose while holding the bar).
  const Config config;
  CameraOverlayFeeder feeder(config, "escort");
  auto estimate = std::make_shared<msg::WheelchairEstimate>();
  estimate->pose = {config.getDouble("escort.bar_prior_x"), 0.0, 0.0};
  estimate->grip_bar.translation() = Eigen::Vector3d(estimate->pose.x, 0.0, 0.92);
  estimate->converged = true;
  BridgeFrame frame;
  frame.wheelchair = estimate;
  feeder.feed(frame, 640, 480, view_);
  ASSERT_TRUE(view_.layerNames().contains(kBarModelLayer));

  // Where the perception projects the model's grip-bar top edge midpoint.
  const auto model = perception::WheelchairModel::builtin();
  ASSERT_TRUE(model.isOk());
  const auto& edge = model.value().edges().front();
  const Eigen::Vector3f middle =
      (edge.from + edge.to) / 2 + Eigen::Vector3f(static_cast<float>(estimate->pose.x), 0, 0);
  const perception::RgbdGeometry geometry(perception::PinholeIntrinsics{},
                                          cameraMountFromConfig(config, "escort"));
  Eigen::Vector2f pixel;
  ASSERT_TRUE(geometry.project(middle, &pixel));
  const QColor drawn = colorAt(QPointF(pixel.x(), pixel.y()));
  EXPECT_GT(drawn.red(), 150);
  EXPECT_LT(drawn.green(), 90);
  view_.setLayerVisible(kBarModelLayer, false);
  EXPECT_LT(colorAt(QPointF(pixel.x(), pixel.y())).red(), 30);
}

TEST(EscortOverlayTest, StraightEdgesAreTheMessagesSegmentsInImagePixels) {
  msg::WheelchairEstimate estimate;
  estimate.lines = 3;
  estimate.edges = {{Eigen::Vector2f(210, 250), Eigen::Vector2f(430, 252)},
                    {Eigen::Vector2f(215, 255), Eigen::Vector2f(215, 330)}};
  const widgets::OverlayLayer layer = straightEdgeLayer(estimate);
  EXPECT_EQ(layer.name, kStraightEdgeLayer);
  ASSERT_EQ(layer.items.size(), 1);
  const OverlayItem& lines = layer.items[0];
  EXPECT_EQ(lines.kind, OverlayItem::Kind::kLines);
  ASSERT_EQ(lines.points.size(), 4);
  expectNear(lines.points[0], QPointF(210, 250));
  expectNear(lines.points[1], QPointF(430, 252));
  expectNear(lines.points[2], QPointF(215, 255));
  expectNear(lines.points[3], QPointF(215, 330));
  EXPECT_GT(lines.color.lightness(), 200);  // white: not the model's red
  EXPECT_LT(lines.color.hsvSaturation(), 40);
  EXPECT_LT(lines.width, 2.0);  // thinner than the model's lines
  // A frame without edges: an empty layer, so the last frame's go.
  estimate.edges.clear();
  EXPECT_TRUE(straightEdgeLayer(estimate).items.isEmpty());
}

TEST_F(OverlayViewTest, FeederDrawsTheStraightEdgesUnderTheModelWithTheirOwnToggle) {
  // (The estimate's pose is left at the base origin: the model and its
  // label are drawn below the image's top, where the edges are checked.)
  CameraOverlayFeeder feeder(Config(), "escort");
  auto estimate = std::make_shared<msg::WheelchairEstimate>();
  estimate->header.stamp = Stamp::fromSeconds(3.0);
  estimate->edges = {{Eigen::Vector2f(100, 60), Eigen::Vector2f(300, 60)},
                     {Eigen::Vector2f(560, 80), Eigen::Vector2f(560, 200)}};
  BridgeFrame frame;
  frame.wheelchair = estimate;
  feeder.feed(frame, 640, 480, view_);
  const QStringList names = view_.layerNames();
  ASSERT_TRUE(names.contains(kStraightEdgeLayer));
  EXPECT_LT(names.indexOf(kStraightEdgeLayer), names.indexOf(kBarModelLayer))
      << "drawn first: the model's lines go over the edges";
  // The thin lines seldom cover a screen pixel fully (the image is scaled
  // to the view): the brightest grey within a pixel of where the data says.
  const auto brightest = [this](const QPointF& pixel) {
    int most = 0;
    for (double dy : {-1.0, 0.0, 1.0}) {
      for (double dx : {-1.0, 0.0, 1.0}) {
        const QColor c = colorAt(pixel + QPointF(dx, dy));
        if (c.hsvSaturation() < 60) most = std::max(most, c.value());
      }
    }
    return most;
  };
  EXPECT_GT(brightest(QPointF(200, 60)), 150);
  EXPECT_GT(brightest(QPointF(560, 140)), 150);
  EXPECT_LT(brightest(QPointF(200, 50)), 30);
  // Off with its toggle, the model's layer untouched.
  view_.setLayerVisible(kStraightEdgeLayer, false);
  EXPECT_LT(brightest(QPointF(200, 60)), 30);
  EXPECT_TRUE(view_.layerVisible(kBarModelLayer));
  view_.setLayerVisible(kStraightEdgeLayer, true);
  EXPECT_GT(brightest(QPointF(200, 60)), 150);
  // An image 0.6 s newer than the estimate: the edges are stale and go.
  auto image = std::make_shared<msg::RawImage>();
  image->header.stamp = Stamp::fromSeconds(3.6);
  BridgeFrame later;
  later.color = image;
  feeder.feed(later, 640, 480, view_);
  EXPECT_TRUE(view_.layer(kStraightEdgeLayer).items.isEmpty());
  EXPECT_LT(brightest(QPointF(200, 60)), 30);
}

TEST_F(OverlayViewTest, FeederKeepsTheFaceEstimateUntilCleared) {
  CameraOverlayFeeder feeder(Config(), "escort");
  auto face = std::make_shared<msg::FaceEstimate>();
  face->position = Eigen::Vector3d(1.0, 0.0, 1.2);
  auto particles = std::make_shared<msg::ParticleSet>();
  particles->particles.resize(12, msg::Particle{Eigen::Vector3d(1.0, 0.1, 1.2)});
  BridgeFrame first;
  first.face = face;
  feeder.feed(first, 640, 480, view_);
  BridgeFrame second;  // the particles arrive later, on their own topic
  second.face_particles = particles;
  feeder.feed(second, 640, 480, view_);
  const widgets::OverlayLayer layer = view_.layer(kFaceFilterLayer);
  const OverlayItem* cloud = firstOf(layer, OverlayItem::Kind::kPoints);
  ASSERT_NE(cloud, nullptr);
  EXPECT_EQ(cloud->points.size(), 12);
  EXPECT_NE(firstOf(layer, OverlayItem::Kind::kLines), nullptr);  // the kept estimate's cross

  // After a seek nothing from before the jump is drawn or kept.
  feeder.clear(view_);
  EXPECT_TRUE(view_.layer(kFaceFilterLayer).items.isEmpty());
  feeder.feed(second, 640, 480, view_);
  EXPECT_EQ(firstOf(view_.layer(kFaceFilterLayer), OverlayItem::Kind::kLines), nullptr);
}

TEST_F(OverlayViewTest, OverlaysOlderThanTheImageByHalfASecondAreCleared) {
  // Away from the chair the escort stops its face filter: the last estimate
  // must not stay drawn on the new images.
  CameraOverlayFeeder feeder(Config(), "escort");
  auto face = std::make_shared<msg::FaceEstimate>();
  face->header.stamp = Stamp::fromSeconds(10.0);
  face->position = Eigen::Vector3d(1.0, 0.0, 1.2);
  auto obstacle = std::make_shared<msg::ObstacleEstimate>();
  obstacle->found = true;
  obstacle->nearest = Eigen::Vector3d(2.0, 0.0, 0.2);
  auto image = [](double t) {
    auto color = std::make_shared<msg::RawImage>();
    color->header.stamp = Stamp::fromSeconds(t);
    return color;
  };
  BridgeFrame first;
  first.face = face;
  first.color = image(10.0);
  feeder.feed(first, 640, 480, view_);
  EXPECT_FALSE(view_.layer(kFaceFilterLayer).items.isEmpty());

  BridgeFrame still_fresh;
  still_fresh.color = image(10.4);
  feeder.feed(still_fresh, 640, 480, view_);
  EXPECT_FALSE(view_.layer(kFaceFilterLayer).items.isEmpty());

  BridgeFrame later;  // the obstacle check still runs; the face filter does not
  obstacle->header.stamp = Stamp::fromSeconds(10.6);
  later.obstacle = obstacle;
  later.color = image(10.6);
  feeder.feed(later, 640, 480, view_);
  EXPECT_TRUE(view_.layer(kFaceFilterLayer).items.isEmpty());
  EXPECT_FALSE(view_.layer(kObstacleLayer).items.isEmpty());
}

TEST(EscortOverlayTest, BarParticlesAreOneDotEachAtTheirBarCentre) {
  msg::ParticleSet set;
  set.filter = "wheelchair_bar";
  set.has_yaw = true;
  for (int i = 0; i < 50; ++i) {
    set.particles.push_back({Eigen::Vector3d(1.0 + 0.002 * i, 0.0, 0.0), 0.0, 0.02});
  }
  const widgets::OverlayLayer layer =
      barParticleLayer(set, Eigen::Vector3d(0.0, 0.0, 0.92), levelCamera());
  ASSERT_EQ(layer.items.size(), 1);
  EXPECT_EQ(layer.items[0].kind, OverlayItem::Kind::kPoints);
  EXPECT_EQ(layer.items[0].points.size(), 50);
  expectNear(layer.items[0].points[0], levelPixel(1.0, 0.0, 0.92));
}

TEST(EscortOverlayTest, FaceParticlesEstimateAndFoundMark) {
  msg::ParticleSet set;
  set.filter = "face";
  for (int i = 0; i < 30; ++i) set.particles.push_back({Eigen::Vector3d(1.0, 0.01 * i, 1.2)});
  msg::FaceEstimate face;
  face.position = Eigen::Vector3d(1.0, 0.0, 1.2);
  face.weight_sum = 0.2;
  face.threshold = 0.6;
  widgets::OverlayLayer layer = faceFilterLayer(&face, &set, levelCamera());
  const OverlayItem* cloud = firstOf(layer, OverlayItem::Kind::kPoints);
  ASSERT_NE(cloud, nullptr);
  EXPECT_EQ(cloud->points.size(), 30);
  const OverlayItem* cross = firstOf(layer, OverlayItem::Kind::kLines);
  ASSERT_NE(cross, nullptr);
  // The cross's strokes meet at the estimate's pixel.
  expectNear((cross->points[0] + cross->points[1]) / 2, levelPixel(1.0, 0.0, 1.2));
  EXPECT_EQ(firstOf(layer, OverlayItem::Kind::kRect), nullptr);
  EXPECT_EQ(textsOf(layer), QStringList{"face w 0.20/0.60"});

  face.found = true;
  face.weight_sum = 0.9;
  layer = faceFilterLayer(&face, nullptr, levelCamera());
  EXPECT_EQ(firstOf(layer, OverlayItem::Kind::kPoints), nullptr);
  const OverlayItem* box = firstOf(layer, OverlayItem::Kind::kRect);
  ASSERT_NE(box, nullptr);
  // A 0.16 x 0.22 m face at 1 m: 84 x 115.5 px around the estimate.
  expectNear(box->points[1] - box->points[0], QPointF(84.0, 115.5));
  expectNear((box->points[0] + box->points[1]) / 2, levelPixel(1.0, 0.0, 1.2));
  EXPECT_TRUE(textsOf(layer).contains("FACE FOUND"));
}

TEST_F(OverlayViewTest, GestureArrowRunsFromTheHandToTheShoulderWithPhi) {
  msg::Gesture gesture;
  gesture.kind = msg::GestureKind::kGoForward;
  gesture.raw = msg::GestureKind::kGoForward;
  gesture.hand = Eigen::Vector3d(1.3, -0.4, 1.1);
  gesture.shoulder = Eigen::Vector3d(1.0, -0.2, 1.2);
  gesture.phi_deg = 146.3;
  gesture.points = {Eigen::Vector3f(1.2f, 0.0f, 1.3f), Eigen::Vector3f(1.1f, 0.1f, 1.0f)};
  const widgets::OverlayLayer layer = gestureLayer(gesture, levelCamera());
  const OverlayItem* features = firstOf(layer, OverlayItem::Kind::kPoints);
  ASSERT_NE(features, nullptr);
  EXPECT_EQ(features->points.size(), 2);
  const OverlayItem* arrow = firstOf(layer, OverlayItem::Kind::kLines);
  ASSERT_NE(arrow, nullptr);
  ASSERT_EQ(arrow->points.size(), 6);  // shaft and two head strokes
  const QPointF hand = levelPixel(1.3, -0.4, 1.1);
  const QPointF shoulder = levelPixel(1.0, -0.2, 1.2);
  expectNear(arrow->points[0], hand);
  expectNear(arrow->points[1], shoulder);
  // The head is at the shoulder and points back towards the hand.
  expectNear(arrow->points[2], shoulder);
  expectNear(arrow->points[4], shoulder);
  const QPointF back = hand - shoulder;
  for (int i : {3, 5}) {
    const QPointF stroke = arrow->points[i] - shoulder;
    EXPECT_GT(QPointF::dotProduct(stroke, back), 0.0);
    EXPECT_NEAR(std::hypot(stroke.x(), stroke.y()), 12.0, 1e-9);
  }
  EXPECT_EQ(textsOf(layer), QStringList{QString("phi 146\u00b0  GO FORWARD")});

  view_.setLayer(layer);
  const QColor middle = colorAt((hand + shoulder) / 2);
  EXPECT_GT(middle.red(), 200);
  EXPECT_GT(middle.green(), 150);
  EXPECT_LT(middle.blue(), 80);
  EXPECT_LT(colorAt(QPointF(100, 400)).value(), 20);
}

TEST(EscortOverlayTest, GestureWithoutAnArmDrawsNoArrowAndARaisedHandABanner) {
  msg::Gesture gesture;  // hand and shoulder left at zero
  EXPECT_EQ(firstOf(gestureLayer(gesture, levelCamera()), OverlayItem::Kind::kLines), nullptr);
  gesture.kind = msg::GestureKind::kRaiseHand;
  gesture.raw = msg::GestureKind::kRaiseHand;
  gesture.robot_points = 4;
  const widgets::OverlayLayer layer = gestureLayer(gesture, levelCamera());
  EXPECT_EQ(firstOf(layer, OverlayItem::Kind::kLines), nullptr);
  ASSERT_EQ(textsOf(layer).size(), 1);
  EXPECT_TRUE(textsOf(layer).front().startsWith("RAISED HAND: STOP"));
}

TEST_F(OverlayViewTest, ObstaclePointIsDrawnAtItsPixelWithTheDistance) {
  msg::ObstacleEstimate obstacle;
  obstacle.found = true;
  obstacle.stop = true;
  obstacle.nearest = Eigen::Vector3d(2.0, 0.3, 0.2);
  obstacle.distance = 0.4;
  const widgets::OverlayLayer layer = obstacleLayer(obstacle, levelCamera());
  const OverlayItem* point = firstOf(layer, OverlayItem::Kind::kPoints);
  ASSERT_NE(point, nullptr);
  ASSERT_EQ(point->points.size(), 1);
  const QPointF expected(240.75, 449.5);  // 319.5 - 525 * 0.3 / 2, 239.5 + 525 * 0.8 / 2
  expectNear(point->points[0], expected);
  EXPECT_EQ(textsOf(layer), QStringList{"obstacle 0.40 m  STOP"});
  view_.setLayer(layer);
  const QColor drawn = colorAt(expected);
  EXPECT_GT(drawn.red(), 200);
  EXPECT_LT(drawn.green(), 60);

  obstacle.found = false;
  EXPECT_TRUE(obstacleLayer(obstacle, levelCamera()).items.isEmpty());
}

TEST(DressPatchTest, PatchesAtTrackedJointsInsideTheImage) {
  msg::Skeletons skeletons;
  msg::Skeleton body;
  body.body_id = 3;
  for (int j = 0; j < msg::kJointCount; ++j) {
    // Optical frame, 2 m away: joint j at u = 319.5 + 525 * 0.02 j / 2.
    body.joints[j] = Eigen::Vector3d(0.02 * j, 0.0, 2.0);
    body.states[j] = msg::JointState::kTracked;
  }
  body.states[5] = msg::JointState::kInferred;          // the modality skips inferred joints
  body.joints[6] = Eigen::Vector3d(-1.2186, 0.0, 2.0);  // u = -0.4: patch crosses the left edge
  skeletons.bodies.push_back(body);
  const auto camera = CameraProjection::kinectFor(640, 480);
  const widgets::OverlayLayer layer = dressPatchLayer(skeletons, camera, QSize(640, 480), 5);
  EXPECT_EQ(layer.name, kDressPatchLayer);
  ASSERT_EQ(layer.items.size(), msg::kJointCount - 2);
  // Joint 0 at (319.5, 239.5) rounds to pixel (320, 240): pixels 318..322.
  const OverlayItem& first = layer.items[0];
  EXPECT_EQ(first.kind, OverlayItem::Kind::kRect);
  expectNear(first.points[0], QPointF(317.5, 237.5));
  expectNear(first.points[1], QPointF(322.5, 242.5));
  // Joint 1 at u = 324.75 -> 325; an even size grows to the next odd one.
  const widgets::OverlayLayer six = dressPatchLayer(skeletons, camera, QSize(640, 480), 6);
  expectNear(six.items[1].points[0], QPointF(321.5, 236.5));
  expectNear(six.items[1].points[1], QPointF(328.5, 243.5));
}

}  // namespace
}  // namespace attendant::gui
