// Fetching an object (seed 000, experiment VI.A): the floor object detector
// on a frame of the real simulator's head camera with a bottle on the floor,
// a cabinet and a wall in view (the frame the robot sees while it walks
// along the pointed direction).
#include <benchmark/benchmark.h>

#include <memory>

#include "backend/perception/escort/floor_object_detector.h"
#include "backend/sim/camera_rig.h"

namespace attendant {
namespace {

struct FetchFrame {
  sim::CameraCapture capture;
  perception::RgbdImages images;
};

std::unique_ptr<FetchFrame> renderFetchFrame() {
  sim::Scenario scenario;
  scenario.robot.type = sim::RobotType::kHumanoidWheelchair;
  scenario.walls.push_back({{4.2, -4}, {4.2, 4}, 0.2, 2.5});
  sim::BoxObstacle cabinet;
  cabinet.name = "cabinet";
  cabinet.center = {2.6, 1.1};
  cabinet.size = {1.0, 0.5, 0.9};
  scenario.boxes.push_back(cabinet);
  sim::PickableObject bottle;
  bottle.name = "bottle";
  bottle.position = {2.2, -0.3, 0.0};
  bottle.radius = 0.035;
  bottle.height = 0.22;
  scenario.objects.push_back(bottle);
  sim::CameraRig rig(scenario, Rng(5));
  auto frame = std::make_unique<FetchFrame>();
  frame->capture = rig.capture(Stamp(), Pose2D{}, std::nullopt, 0.9, {});
  frame->images = perception::wrapImages(frame->capture.color, frame->capture.depth).value();
  return frame;
}

void BM_FloorObjectDetection(benchmark::State& state) {
  static const std::unique_ptr<FetchFrame> frame = renderFetchFrame();
  const sim::CameraMount mount = sim::cameraMountFor(sim::RobotType::kHumanoidWheelchair);
  const perception::RgbdGeometry geometry(
      {}, perception::baseFromOpticalMount(mount.offset, mount.pitch));
  perception::FloorObjectDetector detector({});
  int candidates = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto objects = detector.detect(frame->images.depth_mm, geometry, &candidates);
    found = objects.size();
    benchmark::DoNotOptimize(objects.data());
  }
  state.counters["objects"] = static_cast<double>(found);
  state.counters["candidate_points"] = candidates;
}
BENCHMARK(BM_FloorObjectDetection)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attendant
