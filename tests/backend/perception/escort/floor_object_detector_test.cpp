// The floor object detector on frames of the real simulator's head camera
// (the humanoid's mount): a bottle on the floor among a wall and a cabinet.
#include "backend/perception/escort/floor_object_detector.h"

#include <gtest/gtest.h>

#include "tests/support/fetch_scene.h"

namespace attendant::perception {
namespace {

using testing::bottleAt;
using testing::FetchFrame;

TEST(FloorObjectDetectorTest, FindsABottleOnTheFloorAndNotTheWallOrTheCabinet) {
  FetchFrame frame;
  testing::renderFetchScene({bottleAt(2.2, -0.3)}, &frame);
  FloorObjectDetector detector(FloorObjectOptions{});
  int candidates = 0;
  const auto objects =
      detector.detect(frame.images.depth_mm, testing::humanoidCameraGeometry(), &candidates);
  EXPECT_GT(candidates, 100);  // the wall and the cabinet are above the floor too
  ASSERT_EQ(objects.size(), 1u);
  // The visible half of the cylinder: its centroid is a little nearer than the axis.
  EXPECT_NEAR(objects[0].centroid.x(), 2.2, 0.05);
  EXPECT_NEAR(objects[0].centroid.y(), -0.3, 0.03);
  EXPECT_NEAR(objects[0].centroid.z(), 0.12, 0.04);
  EXPECT_LT(objects[0].size.x(), 0.1);
  EXPECT_GT(objects[0].size.z(), 0.12);
}

TEST(FloorObjectDetectorTest, TwoObjectsComeNearestFirstAndNothingIsFoundOnABareFloor) {
  FetchFrame two;
  testing::renderFetchScene({bottleAt(3.0, 0.4), bottleAt(2.0, -0.5)}, &two);
  FloorObjectDetector detector(FloorObjectOptions{});
  const auto objects = detector.detect(two.images.depth_mm, testing::humanoidCameraGeometry());
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_NEAR(objects[0].centroid.y(), -0.5, 0.03);
  EXPECT_NEAR(objects[1].centroid.y(), 0.4, 0.03);

  FetchFrame bare;
  testing::renderFetchScene({}, &bare);
  EXPECT_TRUE(detector.detect(bare.images.depth_mm, testing::humanoidCameraGeometry()).empty());
}

TEST(FloorObjectDetectorTest, AnObjectBelowTheViewIsNotSeen) {
  // The head camera looks down at 28 deg: the floor closer than about 1.2 m is out of view.
  FetchFrame frame;
  testing::renderFetchScene({bottleAt(0.7, 0.0)}, &frame);
  FloorObjectDetector detector(FloorObjectOptions{});
  EXPECT_TRUE(detector.detect(frame.images.depth_mm, testing::humanoidCameraGeometry()).empty());
}

}  // namespace
}  // namespace attendant::perception
