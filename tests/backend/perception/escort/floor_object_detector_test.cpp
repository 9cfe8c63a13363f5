// The floor object detector on frames of the real simulator's head camera
// (the humanoid's mount): a bottle on the floor among a wall and a cabinet.
#include "backend/perception/escort/floor_object_detector.h"

#include <gtest/gtest.h>

#include "backend/perception/escort/rgbd_geometry.h"
#include "backend/sim/camera_rig.h"

namespace attendant::perception {
namespace {

struct Rendered {
  sim::CameraCapture capture;
  RgbdImages images;
};

// The humanoid at the origin facing +x, nothing but the floor, a far wall,
// a cabinet to the left and the given objects.
Rendered render(const std::vector<sim::PickableObject>& objects) {
  sim::Scenario scenario;
  scenario.robot.type = sim::RobotType::kHumanoidWheelchair;
  scenario.walls.push_back({{4.2, -4}, {4.2, 4}, 0.2, 2.5});
  sim::BoxObstacle cabinet;
  cabinet.name = "cabinet";
  cabinet.center = {2.6, 1.1};
  cabinet.size = {1.0, 0.5, 0.9};
  scenario.boxes.push_back(cabinet);
  scenario.objects = objects;
  sim::CameraRig rig(scenario, Rng(5));
  Rendered out;
  out.capture = rig.capture(Stamp(), Pose2D{}, std::nullopt, 0.9, {});
  out.images = wrapImages(out.capture.color, out.capture.depth).value();
  return out;
}

RgbdGeometry humanoidGeometry() {
  const sim::CameraMount mount = sim::cameraMountFor(sim::RobotType::kHumanoidWheelchair);
  return RgbdGeometry(PinholeIntrinsics{}, baseFromOpticalMount(mount.offset, mount.pitch));
}

sim::PickableObject bottleAt(double x, double y) {
  sim::PickableObject bottle;
  bottle.name = "bottle";
  bottle.position = {x, y, 0.0};
  bottle.radius = 0.035;
  bottle.height = 0.22;
  return bottle;
}

TEST(FloorObjectDetectorTest, FindsABottleOnTheFloorAndNotTheWallOrTheCabinet) {
  const Rendered frame = render({bottleAt(2.2, -0.3)});
  FloorObjectDetector detector(FloorObjectOptions{});
  int candidates = 0;
  const auto objects = detector.detect(frame.images.depth_mm, humanoidGeometry(), &candidates);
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
  const Rendered two = render({bottleAt(3.0, 0.4), bottleAt(2.0, -0.5)});
  FloorObjectDetector detector(FloorObjectOptions{});
  const auto objects = detector.detect(two.images.depth_mm, humanoidGeometry());
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_NEAR(objects[0].centroid.y(), -0.5, 0.03);
  EXPECT_NEAR(objects[1].centroid.y(), 0.4, 0.03);

  const Rendered bare = render({});
  EXPECT_TRUE(detector.detect(bare.images.depth_mm, humanoidGeometry()).empty());
}

TEST(FloorObjectDetectorTest, AnObjectBelowTheViewIsNotSeen) {
  // The head camera looks down at 28 deg: the floor closer than about 1.2 m is out of view.
  const Rendered frame = render({bottleAt(0.7, 0.0)});
  FloorObjectDetector detector(FloorObjectOptions{});
  EXPECT_TRUE(detector.detect(frame.images.depth_mm, humanoidGeometry()).empty());
}

}  // namespace
}  // namespace attendant::perception
