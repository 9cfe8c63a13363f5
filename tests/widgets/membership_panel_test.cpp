#include "widgets/membership_panel.h"

#include <gtest/gtest.h>

#include <QImage>
#include <cmath>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

MembershipVariable triangle(const QString& name) {
  return {name, 0.0, 1.0, {{"MEDIUM", {{0.0, 0.0}, {0.5, 1.0}, {1.0, 0.0}}}}};
}

TEST(MembershipPanelTest, MarksEachPersonsValueWhereTheAxisSays) {
  attendant::testing::qtTestApp();
  MembershipPanel panel;
  panel.resize(400, 240);
  panel.setVariables({triangle("face_distance"), triangle("body_similarity"),
                      triangle("dress_similarity"), triangle("user_score")});
  ASSERT_EQ(panel.variableCount(), 4);
  const QRectF body = panel.plotRect(1);
  EXPECT_NEAR(panel.pixelX(1, 0.0), body.left(), 1e-9);
  EXPECT_NEAR(panel.pixelX(1, 1.0), body.right(), 1e-9);
  EXPECT_NEAR(panel.pixelX(1, 0.25), body.left() + 0.25 * body.width(), 1e-9);
  // Plots do not overlap.
  EXPECT_FALSE(panel.plotRect(0).intersects(panel.plotRect(1)));
  EXPECT_FALSE(panel.plotRect(0).intersects(panel.plotRect(2)));

  const QColor user(255, 0, 0);
  panel.setMarkers("body_similarity", {{0.25, user, "1"}});
  panel.setMarkers("no_such_variable", {{0.5, user, "2"}});
  EXPECT_EQ(panel.markers("body_similarity").size(), 1);
  EXPECT_TRUE(panel.markers("face_distance").isEmpty());

  const QImage image = panel.grab().toImage();
  const int x = static_cast<int>(std::floor(panel.pixelX(1, 0.25)));
  const int y = static_cast<int>(body.center().y());
  EXPECT_EQ(image.pixelColor(x, y), user);
  // Nothing red at the same place on the face plot.
  const QRectF face = panel.plotRect(0);
  EXPECT_NE(image.pixelColor(static_cast<int>(std::floor(panel.pixelX(0, 0.25))),
                             static_cast<int>(face.center().y())),
            user);
}

// A triangle or trapezoid sampled like the fusion's curves (every 0.01).
MembershipTerm term(const QString& name, double a, double b, double c, double d) {
  MembershipTerm t{name, {}};
  for (int i = 0; i <= 100; ++i) {
    const double x = i / 100.0;
    double y = 0.0;
    if (x >= b && x <= c) {
      y = 1.0;
    } else if (x > a && x < b) {
      y = (x - a) / (b - a);
    } else if (x > c && x < d) {
      y = (d - x) / (d - c);
    }
    t.curve.append({x, y});
  }
  return t;
}

// The sets of resources/fusion/user_fusion.fll: five output sets 0.25
// apart, and the face sets squeezed into 0.42-0.62.
QVector<MembershipVariable> shippedSets() {
  const QVector<MembershipTerm> similarity = {term("LOW", -1.0, 0.0, 0.25, 0.45),
                                              term("MEDIUM", 0.25, 0.45, 0.45, 0.65),
                                              term("HIGH", 0.45, 0.65, 1.0, 2.0)};
  return {{"face_distance",
           0.0,
           1.0,
           {term("LOW", -1.0, 0.0, 0.42, 0.48), term("MEDIUM", 0.42, 0.48, 0.48, 0.62),
            term("HIGH", 0.48, 0.62, 1.0, 2.0)}},
          {"body_similarity", 0.0, 1.0, similarity},
          {"dress_similarity", 0.0, 1.0, similarity},
          {"user_score",
           0.0,
           1.0,
           {term("VERY_LOW", -0.25, 0.0, 0.0, 0.25), term("LOW", 0.0, 0.25, 0.25, 0.5),
            term("MEDIUM", 0.25, 0.5, 0.5, 0.75), term("HIGH", 0.5, 0.75, 0.75, 1.0),
            term("VERY_HIGH", 0.75, 1.0, 1.0, 1.25)}}};
}

TEST(MembershipPanelTest, SetNamesDoNotOverlapEvenWhereSetsAreClose) {
  attendant::testing::qtTestApp();
  // Dock widths seen in the console, down to the panel's minimum.
  for (const int width : {240, 300, 360, 480}) {
    MembershipPanel panel;
    panel.resize(width, 240);
    panel.setVariables(shippedSets());
    for (int v = 0; v < panel.variableCount(); ++v) {
      const QVector<QRectF> labels = panel.termLabelRects(v);
      ASSERT_EQ(labels.size(), shippedSets()[v].terms.size());
      const QRectF plot = panel.plotRect(v);
      for (int a = 0; a < labels.size(); ++a) {
        EXPECT_GE(labels[a].left(), plot.left() - 1e-9) << "width " << width << " var " << v;
        EXPECT_LE(labels[a].bottom(), plot.bottom()) << "width " << width << " var " << v;
        for (int b = a + 1; b < labels.size(); ++b) {
          EXPECT_FALSE(labels[a].intersects(labels[b]))
              << "width " << width << " variable " << v << " terms " << a << " and " << b;
        }
      }
    }
  }
}

TEST(MembershipPanelTest, SetNamesStayOverTheirPeak) {
  attendant::testing::qtTestApp();
  MembershipPanel panel;
  panel.resize(480, 240);
  panel.setVariables(shippedSets());
  const QVector<QRectF> output = panel.termLabelRects(3);
  // MEDIUM (peak 0.5) is centred on its peak; the names in the first row stay there.
  EXPECT_NEAR(output[2].center().x(), panel.pixelX(3, 0.5), 1.0);
  EXPECT_NEAR(output[0].top(), panel.plotRect(3).top(), 1e-9);
  // LOW of the face is a plateau 0-0.42: its name sits over the plateau's middle.
  EXPECT_NEAR(panel.termLabelRects(0)[0].center().x(), panel.pixelX(0, 0.21), 1.0);
}

}  // namespace
}  // namespace attendant::widgets
