#include "widgets/gait_top_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QPixmap>
#include <cmath>
#include <functional>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

constexpr double kLength = 0.24;  // m
constexpr double kWidth = 0.14;   // m
constexpr int kSize = 400;        // px: 500 px per metre (the view spans 0.8 m)

// Standing with the left foot at y = +0.1 m and the right one at -0.1 m, heading +x.
GaitTopState standing(bool left_on_ground, bool right_on_ground) {
  GaitTopState s;
  s.time_s = 1.0;
  s.left_foot = {0.0, 0.1, 0.0, true};
  s.right_foot = {0.0, -0.1, 0.0, false};
  s.left_on_ground = left_on_ground;
  s.right_on_ground = right_on_ground;
  s.foot_length = kLength;
  s.foot_width = kWidth;
  // The polygon is the caller's (the adapter's); here the soles' bounding rectangles.
  const double lo = right_on_ground ? -0.1 - kWidth / 2 : 0.1 - kWidth / 2;
  const double hi = left_on_ground ? 0.1 + kWidth / 2 : -0.1 + kWidth / 2;
  s.support_polygon << QPointF(-kLength / 2, lo) << QPointF(kLength / 2, lo)
                    << QPointF(kLength / 2, hi) << QPointF(-kLength / 2, hi);
  s.zmp_reference = {0.06, 0.1};
  s.zmp_actual = {-0.06, 0.1};
  s.cog = {0.0, 0.03};
  return s;
}

class GaitTopViewTest : public ::testing::Test {
 protected:
  GaitTopViewTest() {
    view_.resize(kSize, kSize);
    view_.show();
    QApplication::processEvents();
  }

  QImage shown(const GaitTopState& state) {
    view_.setState(state);
    return view_.grab().toImage();
  }

  // Pixels within `radius` px of where the walking-frame point is drawn that pass `test`.
  int count(const QImage& image, QPointF walking_m, int radius,
            const std::function<bool(const QColor&)>& test) const {
    return count(image, walking_m, radius, radius, test);
  }
  // The same in a box `rx` px to either side and `ry` px above and below.
  int count(const QImage& image, QPointF walking_m, int rx, int ry,
            const std::function<bool(const QColor&)>& test) const {
    const QPointF c = view_.toWidget(walking_m);
    int n = 0;
    for (int y = static_cast<int>(c.y()) - ry; y <= c.y() + ry; ++y) {
      for (int x = static_cast<int>(c.x()) - rx; x <= c.x() + rx; ++x) {
        if (image.valid(x, y) && test(image.pixelColor(x, y))) ++n;
      }
    }
    return n;
  }

  QApplication& app_ = attendant::testing::qtTestApp();  // before any widget
  GaitTopView view_;
};

// The support fill lifts the dark background (sum about 75, grid lines 115) to above 200.
bool filled(const QColor& c) { return c.red() + c.green() + c.blue() > 160; }
bool leftBlue(const QColor& c) { return c.blue() > 170 && c.blue() > c.red() + 90; }
bool rightGreen(const QColor& c) {
  return c.green() > 140 && c.green() > c.red() + 60 && c.green() > c.blue() + 40;
}
bool orange(const QColor& c) { return c.red() > 200 && c.green() > 140 && c.blue() < 140; }
bool white(const QColor& c) { return c.red() > 200 && c.green() > 200 && c.blue() > 200; }
bool cogBlue(const QColor& c) {
  return c.blue() > 200 && c.red() > 90 && c.red() < 170 && c.green() > 150 && c.green() < 210;
}

TEST_F(GaitTopViewTest, ViewIsCentredBetweenTheFeetWithTheHeadingUp) {
  view_.setState(standing(true, true));
  // 500 px per metre; the stance at the centre column, 58 % down.
  EXPECT_NEAR(view_.pixelsPerMetre(), 500.0, 1e-9);
  const QPointF stance = view_.toWidget({0.0, 0.0});
  EXPECT_NEAR(stance.x(), 200.0, 1e-9);
  EXPECT_NEAR(stance.y(), 232.0, 1e-9);
  // Forward (+x) is up, the robot's left (+y) is to the left.
  EXPECT_NEAR(view_.toWidget({0.1, 0.0}).y(), 182.0, 1e-9);
  EXPECT_NEAR(view_.toWidget({0.0, 0.1}).x(), 150.0, 1e-9);

  // Walking along +y of the walking frame: its +y is now up, its -x to the left.
  GaitTopState turned = standing(true, true);
  turned.time_s = 50.0;  // a long pause: the view has caught up
  turned.heading = M_PI / 2;
  turned.left_foot = {-0.1, 2.0, M_PI / 2, true};
  turned.right_foot = {0.1, 2.0, M_PI / 2, false};
  view_.setState(turned);
  EXPECT_NEAR(view_.toWidget({0.0, 2.0}).x(), 200.0, 1e-6);
  EXPECT_NEAR(view_.toWidget({0.0, 2.1}).y(), 182.0, 1e-6);
  EXPECT_NEAR(view_.toWidget({-0.1, 2.0}).x(), 150.0, 1e-6);
}

TEST_F(GaitTopViewTest, SingleSupportFillsOnlyAroundTheStanceFoot) {
  const QImage image = shown(standing(true, false));
  // Behind the foot's centre (its letter) and ahead of the ZMP markers.
  const int area = 7 * 7;
  EXPECT_GT(count(image, {-0.09, 0.1}, 3, filled), area * 9 / 10);
  EXPECT_GT(count(image, {0.095, 0.07}, 3, filled), area * 9 / 10);
  EXPECT_EQ(count(image, {-0.09, -0.1}, 3, filled), 0) << "the swinging right foot";
  EXPECT_EQ(count(image, {-0.09, 0.0}, 3, filled), 0) << "between the feet";
  EXPECT_EQ(count(image, {-0.2, 0.1}, 3, filled), 0) << "behind the left heel";
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(image.save(QString(ATTENDANT_SCREENSHOT_DIR) + "/gait_top_view_single_left.png"));
}

TEST_F(GaitTopViewTest, DoubleSupportFillsTheHullOfBothFeet) {
  const QImage image = shown(standing(true, true));
  const int area = 7 * 7;
  EXPECT_GT(count(image, {-0.09, 0.1}, 3, filled), area * 9 / 10);
  EXPECT_GT(count(image, {-0.09, -0.1}, 3, filled), area * 9 / 10);
  EXPECT_GT(count(image, {-0.09, -0.01}, 3, filled), area * 9 / 10);
  EXPECT_EQ(count(image, {-0.09, 0.22}, 3, filled), 0) << "outside the left foot";
}

TEST_F(GaitTopViewTest, FeetAreDrawnInTheirOwnColours) {
  GaitTopState state = standing(false, true);
  state.planned = {{0.3, 0.1, 0.0, true}};  // the left foot's swing target
  const QImage image = shown(state);
  // The toe edges (35 px wide): the left (swinging, dotted) blue, the right (standing) green.
  EXPECT_GT(count(image, {kLength / 2, 0.1}, 12, 2, leftBlue), 6);
  EXPECT_EQ(count(image, {kLength / 2, 0.1}, 12, 2, rightGreen), 0);
  EXPECT_GT(count(image, {kLength / 2, -0.1}, 12, 2, rightGreen), 20);
  EXPECT_EQ(count(image, {kLength / 2, -0.1}, 12, 2, leftBlue), 0);
  // The planned step's heel edge, dashed in its foot's colour; nothing between the feet.
  EXPECT_GT(count(image, {0.3 - kLength / 2, 0.1}, 2, leftBlue), 3);
  EXPECT_EQ(count(image, {0.3, 0.0}, 4, leftBlue), 0);
  EXPECT_EQ(count(image, {-0.05, 0.0}, 4, rightGreen), 0);
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(image.save(QString(ATTENDANT_SCREENSHOT_DIR) + "/gait_top_view_single_right.png"));
}

TEST_F(GaitTopViewTest, ZmpAndCogMarkersAreWhereTheirPointsAre) {
  const QImage image = shown(standing(true, true));
  // The reference is a ring around its point, the actual ZMP a dot on its point.
  EXPECT_GT(count(image, {0.06, 0.1}, 8, orange), 10);
  EXPECT_EQ(count(image, {0.06, 0.1}, 1, orange), 0) << "the ring's centre is open";
  EXPECT_EQ(count(image, {-0.06, 0.1}, 8, orange), 0);
  EXPECT_GT(count(image, {-0.06, 0.1}, 1, white), 5);
  EXPECT_EQ(count(image, {0.06, 0.1}, 3, white), 0);
  EXPECT_GT(count(image, {0.0, 0.03}, 6, cogBlue), 10);
  EXPECT_EQ(count(image, {0.06, 0.1}, 8, cogBlue), 0);
}

TEST_F(GaitTopViewTest, TrailKeepsTheLastSecondAndAHalf) {
  GaitTopState state = standing(true, true);
  for (int i = 0; i < 400; ++i) {
    state.time_s = 1.0 + 0.01 * i;
    state.zmp_actual = {0.0, 0.1 * std::sin(i * 0.05)};
    view_.setState(state);
  }
  EXPECT_GE(view_.trailSize(), 150);
  EXPECT_LE(view_.trailSize(), 152);
  // A restarted source starts the trail again.
  state.time_s = 0.01;
  view_.setState(state);
  EXPECT_EQ(view_.trailSize(), 1);
  view_.clear();
  EXPECT_FALSE(view_.hasState());
  EXPECT_EQ(view_.trailSize(), 0);
}

}  // namespace
}  // namespace attendant::widgets
