// The 3D scene view rendered by VTK (needs an X server: run under xvfb-run).
#include "widgets/scene3d_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <algorithm>
#include <cmath>
#include <random>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

constexpr int kWidth = 800;
constexpr int kHeight = 600;
// The top view shows this many metres from the robot to the top edge.
constexpr double kTopHalfHeight = 5.0;

QApplication* vtkApp() {
  if (qApp == nullptr) {
    if (qEnvironmentVariableIsEmpty("DISPLAY")) return nullptr;
    // VTK needs a real GL surface: the X server, not the offscreen platform.
    qputenv("QT_QPA_PLATFORM", "xcb");
    Scene3dView::useVtkSurfaceFormat();
  }
  return &attendant::testing::qtTestApp();
}

bool isUserRed(QRgb c) { return qRed(c) > 150 && qGreen(c) < 110 && qBlue(c) < 90; }
// Other people: a dark slate body (bluish, darker than mid grey, but not
// the background's (28, 31, 36)) with a light slate outline.
bool isDarkSlate(QRgb c) {
  return qBlue(c) >= qRed(c) + 8 && qBlue(c) >= 44 &&
         std::max({qRed(c), qGreen(c), qBlue(c)}) < 110;
}
bool isLightSlate(QRgb c) { return qBlue(c) > 140 && qRed(c) > 100 && qBlue(c) >= qRed(c); }

// Pixels satisfying `pred` in a square of half-size `r` around (x, y).
template <typename Pred>
int countAround(const QImage& image, int x, int y, int r, Pred pred) {
  int n = 0;
  for (int v = std::max(0, y - r); v <= std::min(image.height() - 1, y + r); ++v) {
    for (int u = std::max(0, x - r); u <= std::min(image.width() - 1, x + r); ++u) {
      n += pred(image.pixel(u, v)) ? 1 : 0;
    }
  }
  return n;
}

SceneCloud syntheticCloud(std::size_t n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(0.5f, 5.0f), y(-2.5f, 2.5f), z(0.0f, 2.0f);
  SceneCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.xyz.insert(cloud.xyz.end(), {x(rng), y(rng), z(rng)});
    cloud.rgb.insert(cloud.rgb.end(), {40, 160, 200});
  }
  return cloud;
}

class Scene3dViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (vtkApp() == nullptr) GTEST_SKIP() << "no X server (run under xvfb-run)";
    view_ = std::make_unique<Scene3dView>();
    view_->resize(kWidth, kHeight);
    view_->show();
    QApplication::processEvents();
  }
  QImage frame() {
    view_->renderNow();
    return view_->grabFrame().convertToFormat(QImage::Format_RGB32);
  }
  void save(const QImage& image, const QString& name) {
    QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
    EXPECT_TRUE(image.save(QString(ATTENDANT_SCREENSHOT_DIR) + "/" + name + ".png"));
  }

  std::unique_ptr<Scene3dView> view_;
};

TEST_F(Scene3dViewTest, TopViewShowsTheUserCylinderAheadAndOthersToTheLeft) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  ScenePerson user;
  user.id = 1;
  user.x = 2.0;  // 2 m ahead: above the robot in the top view (forward up)
  user.color = QColor(255, 90, 40);
  user.is_user = true;
  user.trail = {QPointF(1.0, -1.0), QPointF(1.5, -0.5), QPointF(2.0, 0.0)};
  ScenePerson other;
  other.id = 2;
  other.y = 2.5;  // 2.5 m to the robot's left: left of it on screen
  other.color = QColor(52, 60, 76);
  other.outline = QColor(150, 166, 192);
  view_->setPeople({user, other});
  view_->setPreset(Scene3dView::Preset::kTop);
  const QImage image = frame();
  save(image, "scene3d_top");
  ASSERT_FALSE(image.isNull());

  // Orthographic top view: kTopHalfHeight metres from the centre to the top
  // edge, the robot at the centre, its x axis up and y axis to the left.
  const double px_per_m = 0.5 * image.height() / kTopHalfHeight;
  const int cx = image.width() / 2;
  const int cy = image.height() / 2;
  const int user_x = cx;
  const int user_y = static_cast<int>(std::lround(cy - 2.0 * px_per_m));
  const int other_x = static_cast<int>(std::lround(cx - 2.5 * px_per_m));
  EXPECT_TRUE(isUserRed(image.pixel(user_x, user_y)))
      << std::hex << image.pixel(user_x, user_y) << " at " << std::dec << user_x << "," << user_y;
  EXPECT_GT(countAround(image, user_x, user_y, 5, isUserRed), 100);
  // Nothing red where the user is not: mirrored ahead/behind and left/right.
  EXPECT_EQ(countAround(image, cx, static_cast<int>(cy + 2.0 * px_per_m), 8, isUserRed), 0);
  EXPECT_EQ(countAround(image, other_x, cy, 5, isUserRed), 0);
  // The other person dark inside, the light ring round its edge (0.22 m).
  EXPECT_GT(countAround(image, other_x, cy, 5, isDarkSlate), 100)
      << std::hex << image.pixel(other_x, cy);
  EXPECT_EQ(countAround(image, other_x, cy, 5, isLightSlate), 0);
  const int ring = static_cast<int>(std::lround(0.22 * px_per_m));
  EXPECT_GT(countAround(image, other_x, cy, ring + 3, isLightSlate), 4 * ring);
  // The user has no ring: nothing light slate there.
  EXPECT_EQ(countAround(image, user_x, user_y, ring + 3, isLightSlate), 0);
  // The robot model (white) at the centre.
  EXPECT_GT(countAround(image, cx, cy, 4, [](QRgb c) { return qGray(c) > 180; }), 20);
}

TEST_F(Scene3dViewTest, RobotFrameLayersMoveWithTheRobot) {
  // The robot at (3, 1) facing +y; a laser return 2 m ahead of it is at
  // world (3, 3). The top view turns with the robot, so it is still above it.
  view_->setRobot({3.0, 1.0, 0.5 * M_PI}, SceneRobotKind::kHumanoid);
  std::vector<float> laser;
  for (int i = -5; i <= 5; ++i) laser.insert(laser.end(), {2.0f, 0.02f * i, 0.3f});
  view_->setLaser(laser);
  view_->setPreset(Scene3dView::Preset::kTop);
  const QImage image = frame();
  const double px_per_m = 0.5 * image.height() / kTopHalfHeight;
  const auto laser_red = [](QRgb c) { return qRed(c) > 200 && qGreen(c) < 120; };
  EXPECT_GT(
      countAround(image, image.width() / 2,
                  static_cast<int>(std::lround(image.height() / 2 - 2.0 * px_per_m)), 6, laser_red),
      5);
  EXPECT_EQ(
      countAround(image, image.width() / 2,
                  static_cast<int>(std::lround(image.height() / 2 + 2.0 * px_per_m)), 6, laser_red),
      0);
}

TEST_F(Scene3dViewTest, FullSceneRendersAndReportsItsRenderTime) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kHumanoid);
  view_->setCloud(syntheticCloud(20000));
  view_->setWheelchair(ScenePose{0.45, 0.0, 0.0});
  SceneParticles particles;
  for (int i = 0; i < 300; ++i) particles.xyz.insert(particles.xyz.end(), {0.45f, 0.0f, 0.95f});
  particles.color = Qt::cyan;
  view_->setParticles("wheelchair_bar", particles);
  view_->setFootsteps({{{0.0, 0.1, 0.0}, true, false},
                       {{0.0, -0.1, 0.0}, false, false},
                       {{0.25, 0.1, 0.0}, true, true}});
  view_->setGoal(QPointF(3.0, 0.5));
  ScenePerson user;
  user.x = 2.5;
  user.color = QColor(255, 90, 40);
  view_->setPeople({user});
  view_->setPreset(Scene3dView::Preset::kBehindRobot);
  EXPECT_EQ(view_->cloudPoints(), 20000u);

  // Each frame re-uploads the cloud, as the console does at the camera rate.
  constexpr int kFrames = 20;
  const auto measure = [this](const SceneCloud& cloud, const char* what) {
    double total_ms = 0.0;
    double max_ms = 0.0;
    for (int i = 0; i < kFrames; ++i) {
      QElapsedTimer timer;
      timer.start();
      view_->setCloud(cloud);
      view_->renderNow();
      const double ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
      total_ms += ms;
      max_ms = std::max(max_ms, ms);
    }
    RecordProperty(std::string("set_and_render_ms_") + what, std::to_string(total_ms / kFrames));
    std::printf("scene3d %s: set + render %.1f ms mean, %.1f ms max (%d frames)\n", what,
                total_ms / kFrames, max_ms, kFrames);
  };
  measure(SceneCloud{}, "no_cloud");
  measure(syntheticCloud(20000), "cloud_20k");
  EXPECT_GT(view_->lastRenderMs(), 0.0);
  const QImage image = frame();
  save(image, "scene3d_behind");
  // Not a blank frame: the cloud's colour is there.
  int cloud_pixels = 0;
  for (int v = 0; v < image.height(); v += 2) {
    for (int u = 0; u < image.width(); u += 2) {
      const QRgb c = image.pixel(u, v);
      cloud_pixels += (qBlue(c) > 150 && qGreen(c) > 120 && qRed(c) < 80) ? 1 : 0;
    }
  }
  EXPECT_GT(cloud_pixels, 500);
}

// A 5 m x 5 m map at 5 cm around the origin: the left half (y > 0) unknown,
// the right half free, with an occupied block covering grid x 1.0..1.5 m,
// y -1.0..-0.5 m.
SceneOccupancyGrid knownMap() {
  SceneOccupancyGrid grid;
  grid.width = 100;
  grid.height = 100;
  grid.resolution = 0.05;
  grid.origin_x = -2.5;
  grid.origin_y = -2.5;
  grid.cells.assign(100 * 100, 0);
  for (int row = 0; row < 100; ++row) {
    for (int col = 0; col < 100; ++col) {
      const double x = grid.origin_x + (col + 0.5) * grid.resolution;
      const double y = grid.origin_y + (row + 0.5) * grid.resolution;
      std::int8_t& cell = grid.cells[static_cast<std::size_t>(row) * 100 + col];
      if (y > 0.0) cell = -1;
      if (x > 1.0 && x < 1.5 && y > -1.0 && y < -0.5) cell = 100;
    }
  }
  return grid;
}

// Occupied cells are near black; the background (28, 31, 36) is not.
bool isOccupiedDark(QRgb c) { return std::max({qRed(c), qGreen(c), qBlue(c)}) < 26; }
bool isFreeLight(QRgb c) { return qGray(c) > 180; }

class Scene3dMapTest : public Scene3dViewTest {
 protected:
  // The screen pixel of world point (x, y) in the top view of a robot at the
  // origin facing +x: forward up, left to the left.
  QPoint topViewPixel(const QImage& image, double x, double y) const {
    const double px_per_m = 0.5 * image.height() / kTopHalfHeight;
    return {static_cast<int>(std::lround(image.width() / 2 - y * px_per_m)),
            static_cast<int>(std::lround(image.height() / 2 - x * px_per_m))};
  }
  // How many pixels in a 9 x 9 square around world (x, y) satisfy `pred`.
  template <typename Pred>
  int around(const QImage& image, double x, double y, Pred pred) const {
    const QPoint p = topViewPixel(image, x, y);
    return countAround(image, p.x(), p.y(), 4, pred);
  }
};

TEST_F(Scene3dMapTest, OccupiedCellsAreDarkAndFreeLightWhereTheGridSaysInTheTopView) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  view_->setOccupancyGrid(knownMap());
  view_->setPreset(Scene3dView::Preset::kTop);
  const QImage image = frame();
  save(image, "scene3d_map_top");
  // 9 x 9 = 81 pixels; a few may be grid lines (only at whole metres, which
  // these squares avoid).
  EXPECT_GT(around(image, 1.25, -0.75, isOccupiedDark), 75);
  EXPECT_GT(around(image, -1.5, -1.5, isFreeLight), 75);
  EXPECT_GT(around(image, 0.5, -1.7, isFreeLight), 75);
  // Mirrored positions are not occupied: x and y are not swapped or flipped.
  EXPECT_EQ(around(image, -1.25, -0.75, isOccupiedDark), 0);
  EXPECT_EQ(around(image, 1.25, 0.75, isOccupiedDark), 0);
  EXPECT_EQ(around(image, -0.75, -1.25, isOccupiedDark), 0);
  // Unknown cells are neither free nor occupied (a faint tint).
  EXPECT_EQ(around(image, 1.5, 1.5, isFreeLight), 0);
  EXPECT_EQ(around(image, 1.5, 1.5, isOccupiedDark), 0);
  // The block's edges are where its cells end: 1.0 m and 1.5 m ahead.
  EXPECT_TRUE(isOccupiedDark(image.pixel(topViewPixel(image, 1.05, -0.75))));
  EXPECT_TRUE(isFreeLight(image.pixel(topViewPixel(image, 0.95, -0.75))));
  EXPECT_TRUE(isFreeLight(image.pixel(topViewPixel(image, 1.55, -0.75))));
}

TEST_F(Scene3dMapTest, GridPoseMovesAndTurnsTheMapIntoTheWorldFrame) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  view_->setOccupancyGrid(knownMap());
  // World <- grid: turned a quarter left and shifted by (0.5, -0.5). The
  // block's centre (1.25, -0.75) lands on (0.5 + 0.75, -0.5 + 1.25).
  view_->setOccupancyGridPose({0.5, -0.5, 0.5 * M_PI});
  view_->setPreset(Scene3dView::Preset::kTop);
  const QImage image = frame();
  save(image, "scene3d_map_posed");
  EXPECT_GT(around(image, 1.25, 0.75, isOccupiedDark), 75);
  EXPECT_EQ(around(image, 1.25, -0.75, isOccupiedDark), 0);
}

TEST_F(Scene3dMapTest, TheLayerToggleHidesTheMapAndAnEmptyGridClearsIt) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  view_->setOccupancyGrid(knownMap());
  view_->setPreset(Scene3dView::Preset::kTop);
  EXPECT_TRUE(view_->layerVisible(Scene3dView::Layer::kMap));
  view_->setLayerVisible(Scene3dView::Layer::kMap, false);
  EXPECT_FALSE(view_->layerVisible(Scene3dView::Layer::kMap));
  QImage image = frame();
  EXPECT_EQ(around(image, 1.25, -0.75, isOccupiedDark), 0);
  EXPECT_EQ(around(image, -1.5, -1.5, isFreeLight), 0);
  view_->setLayerVisible(Scene3dView::Layer::kMap, true);
  image = frame();
  EXPECT_GT(around(image, 1.25, -0.75, isOccupiedDark), 75);
  view_->setOccupancyGrid({});
  image = frame();
  EXPECT_EQ(around(image, 1.25, -0.75, isOccupiedDark), 0);
}

TEST_F(Scene3dMapTest, ANewMapReplacesTheOldOneEvenWhenItGrew) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  view_->setOccupancyGrid(knownMap());
  view_->setPreset(Scene3dView::Preset::kTop);
  EXPECT_GT(around(frame(), 1.25, -0.75, isOccupiedDark), 75);
  // The next map has grown by 1 m on every side and its block has moved
  // 2 m to the left: the old block's place is free now.
  SceneOccupancyGrid grown;
  grown.width = 140;
  grown.height = 140;
  grown.origin_x = -3.5;
  grown.origin_y = -3.5;
  grown.cells.assign(140 * 140, 0);
  for (int row = 0; row < 140; ++row) {
    for (int col = 0; col < 140; ++col) {
      const double x = grown.origin_x + (col + 0.5) * grown.resolution;
      const double y = grown.origin_y + (row + 0.5) * grown.resolution;
      if (x > 1.0 && x < 1.5 && y > 1.0 && y < 1.5) grown.cells[row * 140 + col] = 100;
    }
  }
  view_->setOccupancyGrid(grown);
  const QImage image = frame();
  EXPECT_GT(around(image, 1.25, 1.25, isOccupiedDark), 75);
  EXPECT_EQ(around(image, 1.25, -0.75, isOccupiedDark), 0);
  EXPECT_GT(around(image, -3.2, -3.2, isFreeLight), 75);  // only in the grown part
}

TEST_F(Scene3dMapTest, ParticlesWithHeadingsAreDrawnAsPoseArrows) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kHumanoid);
  SceneParticles particles;
  particles.color = QColor(60, 220, 230);
  // One particle 2 m ahead heading left (+y): its arrow runs to the left on
  // screen, none of it to the right.
  particles.xyz = {2.0f, 0.0f, 1.0f};
  particles.yaw = {static_cast<float>(0.5 * M_PI)};
  view_->setParticles("wheelchair_bar", particles);
  view_->setPreset(Scene3dView::Preset::kTop);
  const QImage image = frame();
  const auto cyan = [](QRgb c) { return qBlue(c) > 150 && qGreen(c) > 150 && qRed(c) < 120; };
  EXPECT_GT(around(image, 2.0, 0.06, cyan), 2);
  EXPECT_EQ(around(image, 2.0, -0.10, cyan), 0);
  view_->setLayerVisible(Scene3dView::Layer::kParticles, false);
  EXPECT_EQ(around(frame(), 2.0, 0.06, cyan), 0);
}

TEST_F(Scene3dMapTest, RenderCostWithAndWithoutALargeMap) {
  view_->setRobot({0.0, 0.0, 0.0}, SceneRobotKind::kBase);
  view_->setCloud(syntheticCloud(20000));
  view_->setPreset(Scene3dView::Preset::kBehindRobot);
  // The size the lobby scenario's map reaches: 350 x 360 cells at 5 cm.
  SceneOccupancyGrid large;
  large.width = 350;
  large.height = 360;
  large.origin_x = -8.75;
  large.origin_y = -9.0;
  large.cells.resize(350 * 360);
  for (std::size_t i = 0; i < large.cells.size(); ++i) {
    large.cells[i] = static_cast<std::int8_t>(i % 7 == 0 ? 100 : (i % 3 == 0 ? -1 : 0));
  }
  constexpr int kFrames = 20;
  const auto measure = [&](const char* what) {
    double total_ms = 0.0;
    for (int i = 0; i < kFrames; ++i) total_ms += view_->renderNow();
    std::printf("scene3d %s: render %.1f ms mean (%d frames)\n", what, total_ms / kFrames, kFrames);
    RecordProperty(std::string("render_ms_") + what, std::to_string(total_ms / kFrames));
  };
  measure("cloud_20k_no_map");
  // A new map each time, as at 1 Hz: the texture is rebuilt and uploaded.
  // The first includes compiling the textured shader (once per run).
  for (int i = 0; i < 4; ++i) {
    large.cells[static_cast<std::size_t>(i)] = 100;
    QElapsedTimer timer;
    timer.start();
    view_->setOccupancyGrid(large);
    const double set_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    const double render_ms = view_->renderNow();
    std::printf("scene3d new 350x360 map %d: set %.2f ms, next render %.1f ms\n", i, set_ms,
                render_ms);
  }
  measure("cloud_20k_map_350x360");
  view_->setLayerVisible(Scene3dView::Layer::kMap, false);
  measure("cloud_20k_map_hidden");
  EXPECT_GT(view_->lastRenderMs(), 0.0);
}

}  // namespace
}  // namespace attendant::widgets
