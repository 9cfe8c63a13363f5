// The 3D scene's update rate cap: a refresh that comes too soon keeps its
// items for the next update, and a timer hands them over when no refresh
// follows (a paused review that seeks once).
#include "gui/scene_feeder.h"

#include <gtest/gtest.h>
#include <QTest>

#include <cstring>
#include <memory>

#include "tests/widgets/qt_test_app.h"
#include "widgets/scene3d_view.h"

namespace attendant::gui {
namespace {

std::shared_ptr<const msg::RawImage> flatDepth(int width, int height) {
  auto image = std::make_shared<msg::RawImage>();
  image->width = width;
  image->height = height;
  image->encoding = "16UC1";
  image->step = 2 * width;
  image->data.resize(static_cast<std::size_t>(image->step) * height);
  const std::uint16_t mm = 2000;
  for (int i = 0; i < width * height; ++i) std::memcpy(image->data.data() + 2 * i, &mm, 2);
  return image;
}

TEST(SceneFeederTest, AtMostTheRateAndNothingLost) {
  attendant::testing::qtTestApp();
  widgets::Scene3dView view;
  view.resize(320, 240);
  view.show();
  SceneFeeder feeder(Config(), "following");
  feeder.setMaxRate(5.0);  // 200 ms apart
  BridgeFrame first;
  first.depth = flatDepth(40, 30);
  feeder.feed(first, view);
  EXPECT_EQ(view.cloudPoints(), 40u * 30u);  // the first goes through
  BridgeFrame second;
  second.depth = flatDepth(20, 10);
  feeder.feed(second, view);
  EXPECT_EQ(view.cloudPoints(), 40u * 30u);  // too soon: kept
  QTest::qWait(400);
  EXPECT_EQ(view.cloudPoints(), 20u * 10u);  // handed over by the timer

  feeder.setMaxRate(0.0);  // every feed
  BridgeFrame third;
  third.depth = flatDepth(10, 10);
  feeder.feed(third, view);
  EXPECT_EQ(view.cloudPoints(), 10u * 10u);
}

}  // namespace
}  // namespace attendant::gui
