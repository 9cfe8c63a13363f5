// Fetching an object (seed 000, experiment VI.A): the floor object detector
// on a frame of the real simulator's head camera with a bottle on the floor,
// a cabinet and a wall in view (the frame the robot sees while it walks
// along the pointed direction).
#include <benchmark/benchmark.h>

#include <memory>

#include "backend/perception/escort/floor_object_detector.h"
#include "tests/support/fetch_scene.h"

namespace attendant {
namespace {

std::unique_ptr<testing::FetchFrame> renderFetchFrame() {
  auto frame = std::make_unique<testing::FetchFrame>();
  testing::renderFetchScene({testing::bottleAt(2.2, -0.3)}, frame.get());
  return frame;
}

void BM_FloorObjectDetection(benchmark::State& state) {
  static const std::unique_ptr<testing::FetchFrame> frame = renderFetchFrame();
  const perception::RgbdGeometry geometry = testing::humanoidCameraGeometry();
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
