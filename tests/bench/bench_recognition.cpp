// Recognition benchmarks (Release, one thread):
//  BM_FaceDetectHeadRegion       Haar search in the square around the projected head joint,
//                                over the face-size band expected from its depth;
//  BM_FaceDetectHeadRegion_Peer  the same cascade and parameters over the whole 640x480 frame.
//    Counters on BM_FaceDetectHeadRegion: speedup (full-frame time / head-region time,
//    measured on the same images) and recall (share of the faces the full-frame search finds
//    that the head-region search finds too, IoU > 0.5), over 30 scenes: ORL faces s1..s30
//    pasted at 0.55x (a ~50 px face, a person about 1.7 m away) into textured 640x480
//    backgrounds at varying places.
//  BM_FisherfacesPredict         one 32x40 face against ORL 30 people x 5 faces.
//  BM_BodyFeaturesSvm            improved body-size score of a 15-frame UTKinect window.
//  BM_DressHistograms20Joints    H and S histograms of 20 5x5 patches + cosine similarity.
//  BM_FuzzyFusion                one fuse() of three modality scores (27 Mamdani rules).
// The whole per-person path on simulator frames, with p50/p99, is BM_RecognitionPerPerson
// (bench_recognition_person.cpp).
// Each also reports per-call p50 / p99 / max (counters p50_us ... or p50_ms ...; steady
// clock around every call).
// Data from ../shared/data (ORL, UTKinect); a benchmark whose data is missing is skipped.
#include <benchmark/benchmark.h>

#include <chrono>
#include <functional>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "backend/core/data_paths.h"
#include "backend/recognition/body/body_recognizer.h"
#include "backend/recognition/body/utkinect_reader.h"
#include "backend/recognition/dress/dress_colour_features.h"
#include "backend/recognition/face/face_detector.h"
#include "backend/recognition/face/face_recognizer.h"
#include "backend/recognition/fusion/fuzzy_fusion.h"
#include "tests/backend/recognition/face_scene.h"
#include "tests/bench/bench_percentiles.h"

namespace {

using attendant::Result;
using namespace attendant::recognition;

std::string dataPath(const std::string& relative) {
  const std::string root = attendant::sharedDataDirectory();
  return root.empty() ? std::string() : root + "/" + relative;
}

cv::Mat orlFace(int subject, int image) {
  return cv::imread(
      dataPath("faces/orl/s" + std::to_string(subject) + "/" + std::to_string(image) + ".pgm"),
      cv::IMREAD_GRAYSCALE);
}

struct Scene {
  cv::Mat image;
  HeadRegionQuery head;
};

// 30 scenes; the head joint is put where a skeleton tracker would report it
// (the face centre, off by a few pixels) with the face size a depth
// reading would predict (the cascade's box on an ORL image is about as wide
// as the image, centred at 0.5 / 0.55 of its width / height).
std::vector<Scene> makeScenes() {
  std::vector<Scene> scenes;
  for (int s = 1; s <= 30; ++s) {
    const cv::Mat face = orlFace(s, 1);
    if (face.empty()) return {};
    const cv::Point at(40 + (s * 97) % 420, 30 + (s * 53) % 240);
    const test_data::FaceScene scene = test_data::makeFaceScene(face, 0.55, at, s);
    const cv::Rect& p = scene.pasted;
    const cv::Point2d head(p.x + p.width / 2.0 + (s % 5) - 2, p.y + p.height * 0.55 + (s % 7) - 3);
    scenes.push_back({scene.image, {head, static_cast<double>(p.width)}});
  }
  return scenes;
}

std::unique_ptr<FaceDetector> makeDetector(benchmark::State& state) {
  // One thread: OpenCV would otherwise spread the full-frame search over
  // every core, and the backend runs face detection on one worker.
  cv::setNumThreads(1);
  Result<std::unique_ptr<FaceDetector>> d = FaceDetector::create(FaceDetectorOptions{});
  if (!d.isOk()) {
    state.SkipWithError(d.status().message().c_str());
    return nullptr;
  }
  return std::move(d).value();
}

double secondsPerCall(const std::function<void()>& f, int calls) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i) f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls;
}

void BM_FaceDetectHeadRegion(benchmark::State& state) {
  const std::vector<Scene> scenes = makeScenes();
  if (scenes.empty()) return state.SkipWithError("ORL faces not found under ../shared/data");
  std::unique_ptr<FaceDetector> detector = makeDetector(state);
  if (!detector) return;
  int found_full = 0;
  int found_both = 0;
  double t_full = 0.0;
  double t_head = 0.0;
  for (const Scene& s : scenes) {
    const std::vector<cv::Rect> full = detector->detectFullFrame(s.image);
    const std::optional<cv::Rect> near = detector->detectNearHead(s.image, s.head);
    for (const cv::Rect& f : full) {
      const cv::Point2d c(f.x + f.width / 2.0, f.y + f.height / 2.0);
      if (cv::norm(c - s.head.head_px) > s.head.expected_face_px) continue;  // not this face
      ++found_full;
      if (near && test_data::intersectionOverUnion(*near, f) > 0.5) ++found_both;
      break;
    }
    t_full +=
        secondsPerCall([&] { benchmark::DoNotOptimize(detector->detectFullFrame(s.image)); }, 1);
    t_head += secondsPerCall(
        [&] { benchmark::DoNotOptimize(detector->detectNearHead(s.image, s.head)); }, 5);
  }
  std::size_t i = 0;
  attendant::bench::CallTimes calls("ms");
  for (auto _ : state) {
    calls.time([&] {
      benchmark::DoNotOptimize(detector->detectNearHead(scenes[i].image, scenes[i].head));
    });
    i = (i + 1) % scenes.size();
  }
  calls.report(state);
  state.counters["speedup"] = t_full / t_head;
  state.counters["recall"] = found_full > 0 ? static_cast<double>(found_both) / found_full : 0.0;
  state.counters["full_frame_found"] = found_full;
}
BENCHMARK(BM_FaceDetectHeadRegion)->Unit(benchmark::kMillisecond);

void BM_FaceDetectHeadRegion_Peer(benchmark::State& state) {
  const std::vector<Scene> scenes = makeScenes();
  if (scenes.empty()) return state.SkipWithError("ORL faces not found under ../shared/data");
  std::unique_ptr<FaceDetector> detector = makeDetector(state);
  if (!detector) return;
  std::size_t i = 0;
  attendant::bench::CallTimes calls("ms");
  for (auto _ : state) {
    calls.time([&] { benchmark::DoNotOptimize(detector->detectFullFrame(scenes[i].image)); });
    i = (i + 1) % scenes.size();
  }
  calls.report(state);
}
BENCHMARK(BM_FaceDetectHeadRegion_Peer)->Unit(benchmark::kMillisecond);

void BM_FisherfacesPredict(benchmark::State& state) {
  cv::setNumThreads(1);
  FaceRecognizer recognizer;
  std::vector<cv::Mat> faces;
  std::vector<int> labels;
  for (int s = 1; s <= 30; ++s) {
    for (int i = 1; i <= 5; ++i) {
      const cv::Mat img = orlFace(s, i);
      if (img.empty()) return state.SkipWithError("ORL faces not found under ../shared/data");
      faces.push_back(recognizer.options().prepare(img, cv::Rect()));
      labels.push_back(s);
    }
  }
  if (!recognizer.train(faces, labels).isOk()) return state.SkipWithError("training failed");
  const cv::Mat query = recognizer.options().prepare(orlFace(7, 8), cv::Rect());
  attendant::bench::CallTimes calls;
  for (auto _ : state) calls.time([&] { benchmark::DoNotOptimize(recognizer.score(query, 7)); });
  calls.report(state);
}
BENCHMARK(BM_FisherfacesPredict)->Unit(benchmark::kMicrosecond);

void BM_BodyFeaturesSvm(benchmark::State& state) {
  std::vector<BodyTrainingSequence> sequences;
  for (int s = 1; s <= 10; ++s) {
    const std::string id = (s < 10 ? "0" : "") + std::to_string(s);
    Result<SkeletonTake> take =
        readUtKinectTake(dataPath("skeletons/utkinect/joints_s" + id + "_e01.txt"));
    if (!take.isOk()) return state.SkipWithError("UTKinect not found under ../shared/data");
    sequences.push_back({take->frames, s == 1});
  }
  BodyRecognizer recognizer;
  attendant::Rng rng(1);
  if (!recognizer.train(sequences, rng).isOk()) return state.SkipWithError("training failed");
  std::vector<const attendant::msg::Skeleton*> window;
  for (int i = 100; i < 115; ++i) window.push_back(&sequences[0].frames[i]);
  attendant::bench::CallTimes calls;
  for (auto _ : state)
    calls.time([&] { benchmark::DoNotOptimize(recognizer.scoreWindow(window)); });
  calls.report(state);
}
BENCHMARK(BM_BodyFeaturesSvm)->Unit(benchmark::kMicrosecond);

void BM_DressHistograms20Joints(benchmark::State& state) {
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
  JointPixels joints;
  for (int j = 0; j < attendant::msg::kJointCount; ++j) {
    joints.px[j] = cv::Point2d(250 + 7 * (j % 5), 100 + 15 * j);
    joints.tracked.set(j);
  }
  const DressColourFeatures features;
  const DressSignature enrolled = features.extract(image, ColourOrder::kRgb, joints);
  attendant::bench::CallTimes calls;
  for (auto _ : state) {
    calls.time([&] {
      const DressSignature now = features.extract(image, ColourOrder::kRgb, joints);
      benchmark::DoNotOptimize(dressSimilarity(now, enrolled));
    });
  }
  calls.report(state);
}
BENCHMARK(BM_DressHistograms20Joints)->Unit(benchmark::kMicrosecond);

void BM_FuzzyFusion(benchmark::State& state) {
  Result<std::unique_ptr<FuzzyFusion>> fusion = FuzzyFusion::load(FuzzyFusionOptions{});
  if (!fusion.isOk()) return state.SkipWithError(fusion.status().message().c_str());
  attendant::bench::CallTimes calls;
  for (auto _ : state) {
    calls.time([&] { benchmark::DoNotOptimize(fusion.value()->fuse({0.48, 0.7, 0.55})); });
  }
  calls.report(state);
}
BENCHMARK(BM_FuzzyFusion)->Unit(benchmark::kMicrosecond);

}  // namespace
