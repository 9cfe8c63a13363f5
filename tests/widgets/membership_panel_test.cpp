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

}  // namespace
}  // namespace attendant::widgets
