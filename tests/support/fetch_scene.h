// The fetch scene of the floor-object test and benchmark: the humanoid at
// the origin facing +x, nothing but the floor, a far wall, a cabinet to the
// left and the given objects on the floor, rendered by the simulator's head
// camera. Header-only: the tests and the benchmark link the sim and
// perception libraries themselves.
#pragma once

#include <vector>

#include "backend/perception/escort/rgbd_geometry.h"
#include "backend/sim/camera_rig.h"

namespace attendant::testing {

struct FetchFrame {
  sim::CameraCapture capture;
  perception::RgbdImages images;  // views into capture
};

inline sim::PickableObject bottleAt(double x, double y) {
  sim::PickableObject bottle;
  bottle.name = "bottle";
  bottle.position = {x, y, 0.0};
  bottle.radius = 0.035;
  bottle.height = 0.22;
  return bottle;
}

// Fills `out` in place: its images point into its capture.
inline void renderFetchScene(const std::vector<sim::PickableObject>& objects, FetchFrame* out) {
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
  out->capture = rig.capture(Stamp(), Pose2D{}, std::nullopt, 0.9, {});
  out->images = perception::wrapImages(out->capture.color, out->capture.depth).value();
}

inline perception::RgbdGeometry humanoidCameraGeometry() {
  const sim::CameraMount mount = sim::cameraMountFor(sim::RobotType::kHumanoidWheelchair);
  return perception::RgbdGeometry(perception::PinholeIntrinsics{},
                                  perception::baseFromOpticalMount(mount.offset, mount.pitch));
}

}  // namespace attendant::testing
