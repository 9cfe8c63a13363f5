#include "widgets/camera_view.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QPixmap>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

class CameraViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    view_.resize(660, 520);
    view_.show();
    QImage black(64, 48, QImage::Format_RGB32);
    black.fill(Qt::black);
    view_.setImage(black);
  }
  // The colour drawn at image pixel `pixel`.
  QColor colorAt(const QPointF& pixel) {
    QApplication::processEvents();
    const QImage grabbed = view_.canvas()->grab().toImage();
    return grabbed.pixelColor(view_.imageToWidget(pixel).toPoint());
  }

  QApplication& app_ = attendant::testing::qtTestApp();  // before any widget
  CameraView view_{"test"};
};

TEST_F(CameraViewTest, ImageFillsTheCanvasWithItsAspectRatio) {
  const QSize canvas = view_.canvas()->size();
  const QPointF top_left = view_.imageToWidget(QPointF(-0.5, -0.5));
  const QPointF bottom_right = view_.imageToWidget(QPointF(63.5, 47.5));
  const double width = bottom_right.x() - top_left.x();
  const double height = bottom_right.y() - top_left.y();
  EXPECT_NEAR(width / height, 64.0 / 48.0, 1e-6);
  EXPECT_TRUE(std::abs(width - canvas.width()) < 1.0 || std::abs(height - canvas.height()) < 1.0);
}

TEST_F(CameraViewTest, PointsAreDrawnWhereTheDataSays) {
  OverlayLayer layer{"marks", {}};
  layer.items.append({OverlayItem::Kind::kPoints, {QPointF(10, 20)}, QColor(255, 0, 0), 12.0, {}});
  view_.setLayer(layer);
  const QColor at = colorAt(QPointF(10, 20));
  EXPECT_GT(at.red(), 200);
  EXPECT_LT(at.green(), 40);
  const QColor elsewhere = colorAt(QPointF(40, 10));
  EXPECT_LT(elsewhere.red(), 30);
}

TEST_F(CameraViewTest, LinesAndHiddenLayers) {
  OverlayLayer layer{"bones", {}};
  layer.items.append(
      {OverlayItem::Kind::kLines, {QPointF(5, 24), QPointF(60, 24)}, QColor(0, 255, 0), 4.0, {}});
  view_.setLayer(layer);
  EXPECT_GT(colorAt(QPointF(30, 24)).green(), 200);
  EXPECT_LT(colorAt(QPointF(30, 10)).green(), 30);

  view_.setLayerVisible("bones", false);
  EXPECT_FALSE(view_.layerVisible("bones"));
  EXPECT_LT(colorAt(QPointF(30, 24)).green(), 30);
  view_.setLayerVisible("bones", true);
  EXPECT_GT(colorAt(QPointF(30, 24)).green(), 200);
}

// Thin segments on a full-size camera image, as the bar filter's straight
// edges are drawn: each lands where its endpoints say, nothing between them,
// and the layer's toolbar toggle hides and shows them.
TEST(CameraViewEdgesTest, ThinSegmentsLandWhereTheDataSaysAndHideWithTheirToggle) {
  QApplication& app = attendant::testing::qtTestApp();
  (void)app;
  CameraView view("camera");
  view.resize(700, 560);
  view.show();
  QImage black(640, 480, QImage::Format_RGB32);
  black.fill(Qt::black);
  view.setImage(black);
  const QVector<QPointF> segments{{100, 100}, {300, 100},   // horizontal
                                  {500, 60},  {500, 400},   // vertical
                                  {80, 420},  {380, 180}};  // diagonal
  OverlayLayer layer{"straight edges", {}};
  layer.items.append({OverlayItem::Kind::kLines, segments, QColor(255, 255, 255, 230), 1.5, {}});
  view.setLayer(layer);
  const auto grabbed = [&view] {
    QApplication::processEvents();
    return view.canvas()->grab().toImage();
  };
  // A line 1.5 px wide seldom covers one screen pixel fully (the image is
  // scaled): it is looked for within a pixel of where it should be.
  const auto drawnAt = [&view](const QImage& image, const QPointF& pixel) {
    const QPoint centre = view.imageToWidget(pixel).toPoint();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const QColor c = image.pixelColor(centre + QPoint(dx, dy));
        if (c.value() > 120) return true;
      }
    }
    return false;
  };
  // Every quarter along each segment.
  const auto along = [&](const QImage& image) {
    int hits = 0;
    for (int i = 0; i + 1 < segments.size(); i += 2) {
      for (double t : {0.25, 0.5, 0.75}) {
        hits += drawnAt(image, segments[i] + t * (segments[i + 1] - segments[i])) ? 1 : 0;
      }
    }
    return hits;
  };
  QImage image = grabbed();
  EXPECT_EQ(along(image), 9);
  // Off the segments, a few pixels aside and between them: the black image.
  for (const QPointF& off : {QPointF(200, 106), QPointF(494, 230), QPointF(200, 300),
                             QPointF(230, 306), QPointF(400, 100), QPointF(500, 440)}) {
    EXPECT_FALSE(drawnAt(image, off)) << off.x() << "," << off.y();
  }
  QAction* toggle = view.findChild<QAction*>("layer_straight edges");
  ASSERT_NE(toggle, nullptr);
  toggle->trigger();
  EXPECT_FALSE(view.layerVisible("straight edges"));
  EXPECT_EQ(along(grabbed()), 0);
  toggle->trigger();
  EXPECT_EQ(along(grabbed()), 9);
  // An empty layer (a frame without edges) draws nothing.
  view.setLayer({"straight edges", {}});
  EXPECT_EQ(along(grabbed()), 0);
}

TEST_F(CameraViewTest, LayerTogglesAreListedOnceEach) {
  view_.setLayer({"a", {}});
  view_.setLayer({"b", {}});
  view_.setLayer({"a", {}});
  EXPECT_EQ(view_.layerNames(), QStringList({"a", "b"}));
}

}  // namespace
}  // namespace attendant::widgets
