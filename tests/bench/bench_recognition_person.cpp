// The whole recognition of one person in one camera frame, as the
// recognition stage runs it (PersonScorer, backend/recognition/stage): face
// detection in the head region and Fisherfaces (at the stage's face rate,
// 10 Hz per body, or on every frame), body-size features and SVM over the
// body's window, dress histograms at 20 joints, fuzzy fusion. Frames are
// rendered by the simulator from sessions/scenarios/recognition_crowd.yaml
// (the user and five others walking and facing the camera at 0.8-4 m); the
// user model is trained from the scenario's simulated enrollment capture
// against the configured ORL / UTKinect background, as at start-up.
//
// Target (issue 5): p99 <= 8 ms per person per frame on one core.
// Google Benchmark's time is the mean per frame (all its people); the
// counters are per person-frame, nearest-rank percentiles over every person
// of every frame:
//   p50_ms, p90_ms, p99_ms, max_ms   wall time
//   p50_cpu_ms, p99_cpu_ms           thread CPU time (immune to other load
//                                    on a shared machine)
//   person_frames, with_face         person-frames scored, share with a face score
// Arg face_every_frame=1 searches the face in every frame (the worst case;
// the stage does it at most face_rate times a second per body).
// Needs ../shared/data (ORL faces, UTKinect skeletons); skipped without.
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/recognition/dress/image_view.h"
#include "backend/recognition/enrollment/enrollment_session.h"
#include "backend/recognition/enrollment/stored_user_model.h"
#include "backend/recognition/stage/person_scorer.h"
#include "backend/runtime/bus.h"
#include "backend/runtime/command_queue.h"
#include "backend/sim/enrollment_capture.h"
#include "backend/sim/scenario_loader.h"
#include "backend/sim/simulator.h"
#include "tests/bench/bench_percentiles.h"

namespace attendant {
namespace {

using namespace recognition;

constexpr char kScenario[] = ATTENDANT_SOURCE_DIR "/sessions/scenarios/recognition_crowd.yaml";
// Camera frames scored per run: 30 s of the scenario at 30 Hz.
constexpr int kFrames = 900;

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// What the stage has after connect(): detector, extractor, fusion and the
// user's model trained from the scenario's enrollment capture.
struct Recognition {
  std::unique_ptr<FaceDetector> detector;
  std::unique_ptr<ObservationExtractor> extractor;
  std::unique_ptr<FuzzyFusion> fusion;
  std::unique_ptr<UserModel> model;
};

Result<Recognition> prepare(const Config& config) {
  auto scenario = sim::loadScenarioFile(kScenario);
  if (!scenario.isOk()) return scenario.status();
  Recognition r;
  auto detector = FaceDetector::create(FaceDetectorOptions::fromConfig(config));
  if (!detector.isOk()) return detector.status();
  r.detector = std::move(detector.value());
  const UserModelOptions options = UserModelOptions::fromConfig(config);
  r.extractor = std::make_unique<ObservationExtractor>(*r.detector, options.face, options.dress);
  auto fusion = FuzzyFusion::load(FuzzyFusionOptions::fromConfig(config));
  if (!fusion.isOk()) return fusion.status();
  r.fusion = std::move(fusion.value());
  auto capture = sim::captureEnrollment(
      scenario.value(), static_cast<int>(config.getInt("enrollment.capture_frames")),
      scenario.value().seed);
  if (!capture.isOk()) return capture.status();
  EnrollmentSession session(capture.value().person_name, *r.extractor,
                            EnrollmentQuality::fromConfig(config));
  for (const auto& frame : capture.value().frames) session.addFrame(frame.color, frame.skeletons);
  const UserModelTraining training = UserModelTraining::fromConfig(config, *r.detector);
  Rng rng(scenario.value().seed);
  auto trained = trainUserModel(session.finish(0, true), training, rng);
  if (!trained.isOk()) return trained.status();
  r.model = std::move(trained.value().model);
  return r;
}

// The scenario's camera frames one by one: the colour image and the
// skeletons of the same stamp.
class FrameFeed {
 public:
  static Result<std::unique_ptr<FrameFeed>> open(const Config& config) {
    auto simulator = sim::Simulator::fromScenarioFile(kScenario, std::nullopt, config);
    if (!simulator.isOk()) return simulator.status();
    std::unique_ptr<FrameFeed> feed(new FrameFeed(std::move(simulator.value())));
    if (Status s = feed->simulator_->connect(feed->bus_, feed->commands_); !s.isOk()) return s;
    feed->subs_.push_back(feed->bus_.subscribe(
        topics::kCameraColor,
        [f = feed.get()](const std::shared_ptr<const msg::RawImage>& c) { f->color_ = c; }));
    feed->subs_.push_back(feed->bus_.subscribe(
        topics::kSkeletons,
        [f = feed.get()](const std::shared_ptr<const msg::Skeletons>& s) { f->skeletons_ = s; }));
    return feed;
  }

  // Steps to the next frame with at least one skeleton; false at the end.
  bool next() {
    while (simulator_->step(bus_)) {
      if (skeletons_ && color_ && skeletons_->header.stamp == color_->header.stamp &&
          skeletons_ != last_) {
        last_ = skeletons_;
        if (!skeletons_->bodies.empty()) return true;
      }
    }
    return false;
  }
  const msg::RawImage& color() const { return *color_; }
  const msg::Skeletons& skeletons() const { return *skeletons_; }

 private:
  explicit FrameFeed(std::unique_ptr<sim::Simulator> simulator)
      : simulator_(std::move(simulator)) {}

  std::unique_ptr<sim::Simulator> simulator_;
  Bus bus_;
  CommandQueue commands_;
  std::vector<Subscription> subs_;
  std::shared_ptr<const msg::RawImage> color_;
  std::shared_ptr<const msg::Skeletons> skeletons_;
  std::shared_ptr<const msg::Skeletons> last_;
};

void BM_RecognitionPerPerson(benchmark::State& state) {
  // One core: OpenCV would otherwise spread the cascade over both.
  cv::setNumThreads(1);
  const Config config;
  auto recognition = prepare(config);
  if (!recognition.isOk()) return state.SkipWithError(recognition.status().message().c_str());
  auto feed = FrameFeed::open(config);
  if (!feed.isOk()) return state.SkipWithError(feed.status().message().c_str());
  Recognition& r = recognition.value();
  PersonScoringOptions options = PersonScoringOptions::fromConfig(config);
  if (state.range(0) != 0) options.face_rate = 1000.0;  // every frame
  PersonScorer scorer(*r.extractor, *r.fusion, options);
  scorer.setModel(r.model.get());

  std::vector<double> ms;
  std::vector<double> cpu_ms;
  int with_face = 0;
  int accepted = 0;
  for (auto _ : state) {
    if (!feed.value()->next()) return state.SkipWithError("the scenario ended before the run");
    const msg::Skeletons& skeletons = feed.value()->skeletons();
    auto view = imageView(feed.value()->color());
    const cv::Mat image = view.isOk() ? view.value() : cv::Mat();
    const Stamp stamp = skeletons.header.stamp;
    double frame_s = 0.0;
    for (const msg::Skeleton& body : skeletons.bodies) {
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = threadCpuMs();
      const PersonScore score = scorer.score(stamp, image, body);
      const double cpu = threadCpuMs() - cpu_start;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      benchmark::DoNotOptimize(score.fusion.score);
      ms.push_back(wall * 1e3);
      cpu_ms.push_back(cpu);
      frame_s += wall;
      with_face += score.scores.has_face ? 1 : 0;
      accepted += score.fusion.accepted ? 1 : 0;
    }
    scorer.forgetStale(stamp);
    state.SetIterationTime(frame_s);
  }
  const auto n = static_cast<double>(ms.size());
  state.counters["person_frames"] = n;
  state.counters["with_face"] = n > 0 ? with_face / n : 0.0;
  state.counters["accepted"] = n > 0 ? accepted / n : 0.0;
  state.counters["p50_ms"] = bench::nearestRankPercentile(ms, 0.50);
  state.counters["p90_ms"] = bench::nearestRankPercentile(ms, 0.90);
  state.counters["p99_ms"] = bench::nearestRankPercentile(ms, 0.99);
  state.counters["max_ms"] = bench::nearestRankPercentile(ms, 1.0);
  state.counters["p50_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.50);
  state.counters["p99_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.99);
}
BENCHMARK(BM_RecognitionPerPerson)
    ->ArgName("face_every_frame")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(kFrames)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attendant
