// Live enrollment's training worker: the model is trained off the caller's
// thread and handed over at the fixed swap point (capture end +
// swap_delay), never earlier even when the worker is done, and at that
// point poll() waits for a worker that is not. The training's background
// loader is gated by the test, so how long training takes is under the
// test's control rather than the machine's; nothing asserts on wall time.
// Then, through the whole backend: the stage keeps scoring with the old
// model while the new one trains, and two runs of the same scenario and
// seed give the same outputs.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <thread>
#include <vector>

#include "backend/recognition/stage/live_enrollment.h"
#include "backend/sim/enrollment_capture.h"
#include "backend/sim/scenario_loader.h"
#include "tests/backend/recognition/stage/enrollment_run.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition {
namespace {

using State = msg::EnrollmentStatus::State;
using ::attendant::testing::scratchDir;
using ::attendant::testing::sourceDir;
using testing::EnrollmentRun;
using testing::personsScored;

constexpr auto kStart = ::attendant::Command_Kind_ENROLL_START;
constexpr auto kCancel = ::attendant::Command_Kind_ENROLL_CANCEL;
constexpr int kCaptureFrames = 30;
constexpr double kSwapDelay = 1.0;  // s of source time

// Opens once; whoever waits on it blocks until then.
class Gate {
 public:
  Gate() : future_(promise_.get_future().share()) {}
  void open() {
    if (!opened_.exchange(true)) promise_.set_value();
  }
  bool opened() const { return opened_.load(); }
  std::shared_future<void> future() const { return future_; }

 private:
  std::promise<void> promise_;
  std::shared_future<void> future_;
  std::atomic<bool> opened_{false};
};

// Opens `gate` after 30 s unless destroyed first: a poll() that wrongly
// blocks on the gated training returns (and fails the test) instead of
// hanging it.
class Watchdog {
 public:
  explicit Watchdog(Gate& gate)
      : thread_([&gate, stop = stop_.get_future()] {
          stop.wait_for(std::chrono::seconds(30));
          gate.open();
        }) {}
  ~Watchdog() {
    stop_.set_value();
    thread_.join();
  }

 private:
  std::promise<void> stop_;
  std::thread thread_;
};

// Waits, without a deadline assertion, until `done` holds (at most a minute,
// so a broken worker fails the test instead of hanging it).
template <typename Done>
bool waitFor(Done done) {
  for (int i = 0; i < 6000 && !done(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

// A LiveEnrollment on a bare bus, fed with the simulated enrollment capture
// of recognition_crowd's user, whose training waits for `gate` before it
// loads the background people.
class GatedEnrollment {
 public:
  GatedEnrollment() {
    auto scenario =
        sim::loadScenarioFile(sourceDir() + "/sessions/scenarios/recognition_crowd.yaml");
    if (!scenario.isOk()) {
      error = scenario.status().toString();
      return;
    }
    auto capture = sim::captureEnrollment(scenario.value(), kCaptureFrames, 7);
    auto detector = FaceDetector::create(FaceDetectorOptions::fromConfig(config_));
    if (!capture.isOk() || !detector.isOk()) {
      error = !capture.isOk() ? capture.status().toString() : detector.status().toString();
      return;
    }
    frames = std::move(capture.value().frames);
    detector_ = std::move(detector.value());
    const UserModelOptions model = UserModelOptions::fromConfig(config_);
    extractor_ = std::make_unique<ObservationExtractor>(*detector_, model.face, model.dress);
    training_ = UserModelTraining::standalone(config_);
    auto load = training_.background;
    std::shared_future<void> opened = gate.future();
    training_.background = [load, opened]() {
      opened.wait();
      return load();
    };
    LiveEnrollmentOptions options = LiveEnrollmentOptions::fromConfig(config_);
    options.capture_frames = kCaptureFrames;
    options.swap_delay = kSwapDelay;
    options.store_path.clear();
    enrollment = std::make_unique<LiveEnrollment>(bus, options, Rng(3));
    enrollment->setTools(extractor_.get(), &training_);
    subs_.push_back(bus.subscribe(
        topics::kEnrollmentStatus,
        [this](const std::shared_ptr<const msg::EnrollmentStatus>& s) { status.push_back(*s); }));
    subs_.push_back(bus.subscribe(
        topics::kCommandReply,
        [this](const std::shared_ptr<const msg::CommandReply>& r) { replies.push_back(*r); }));
  }
  ~GatedEnrollment() {
    gate.open();  // a worker still waiting must end for the destructor to return
    enrollment.reset();
  }

  void command(msg::CommandKind kind, const std::string& argument, Stamp now) {
    msg::Command c;
    c.id = ++next_id_;
    c.kind = kind;
    c.argument = argument;
    enrollment->handle(now, c);
  }
  // Feeds the whole capture; returns the stamp of its last frame.
  Stamp capture() {
    for (const auto& frame : frames) enrollment->addFrame(frame.color, frame.skeletons);
    return frames.back().skeletons.header.stamp;
  }

  Gate gate;
  Bus bus;
  std::unique_ptr<LiveEnrollment> enrollment;
  std::vector<sim::EnrollmentCaptureFrame> frames;
  std::vector<msg::EnrollmentStatus> status;
  std::vector<msg::CommandReply> replies;
  std::string error;

 private:
  Config config_;
  std::unique_ptr<FaceDetector> detector_;
  std::unique_ptr<ObservationExtractor> extractor_;
  UserModelTraining training_;
  std::vector<Subscription> subs_;
  std::uint64_t next_id_ = 0;
};

TEST(LiveEnrollmentTraining, TrainsOffTheCallersThreadAndSwapsOnlyAtTheSwapPoint) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  GatedEnrollment e;
  ASSERT_TRUE(e.enrollment) << e.error;
  // A capture or poll() that wrongly waited for the gated training returns
  // once the watchdog opens the gate, and the checks below fail.
  const Watchdog watchdog(e.gate);
  e.command(kStart, "alice", Stamp());
  const Stamp end = e.capture();
  EXPECT_FALSE(e.gate.opened()) << "the capture's last frame waited for the training";
  ASSERT_FALSE(e.status.empty());
  EXPECT_EQ(e.status.back().state, State::kTraining);
  EXPECT_GT(e.status.back().face_samples, 0) << e.status.back().detail;
  ASSERT_TRUE(e.enrollment->training());
  ASSERT_TRUE(e.enrollment->swapAt().has_value());
  EXPECT_EQ(*e.enrollment->swapAt(), end + Duration::seconds(kSwapDelay));

  // The training is held at the gate: before the swap point poll() returns
  // at once with nothing.
  EXPECT_FALSE(e.enrollment->poll(end).has_value());
  EXPECT_FALSE(e.enrollment->poll(end + Duration::seconds(kSwapDelay * 0.5)).has_value());
  EXPECT_FALSE(e.gate.opened()) << "poll() waited for the training before the swap point";
  EXPECT_EQ(e.status.back().state, State::kTraining);

  // ENROLL_START is refused while training, with the reason.
  e.command(kStart, "bob", end);
  ASSERT_FALSE(e.replies.empty());
  EXPECT_FALSE(e.replies.back().accepted);
  EXPECT_NE(e.replies.back().reason.find("still training"), std::string::npos)
      << e.replies.back().reason;

  // Finished early: still not handed over before the swap point.
  e.gate.open();
  ASSERT_TRUE(waitFor([&] { return e.enrollment->trainingFinished(); }));
  const Stamp just_before = end + Duration::seconds(kSwapDelay) - Duration::nanoseconds(1);
  EXPECT_FALSE(e.enrollment->poll(just_before).has_value());
  EXPECT_EQ(e.status.back().state, State::kTraining);

  auto trained = e.enrollment->poll(end + Duration::seconds(kSwapDelay));
  ASSERT_TRUE(trained.has_value()) << e.status.back().detail;
  ASSERT_NE(trained->model, nullptr);
  EXPECT_TRUE(trained->model->hasFace());
  EXPECT_EQ(trained->model->name(), "alice");
  EXPECT_EQ(e.status.back().state, State::kDone);
  EXPECT_EQ(e.status.back().header.stamp, end + Duration::seconds(kSwapDelay));
  EXPECT_FALSE(e.enrollment->training());
  // Once only.
  EXPECT_FALSE(e.enrollment->poll(end + Duration::seconds(10)).has_value());
}

TEST(LiveEnrollmentTraining, AtTheSwapPointPollWaitsForAnUnfinishedTraining) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  GatedEnrollment e;
  ASSERT_TRUE(e.enrollment) << e.error;
  const Watchdog watchdog(e.gate);
  e.command(kStart, "alice", Stamp());
  const Stamp end = e.capture();
  ASSERT_TRUE(e.enrollment->training());
  EXPECT_FALSE(e.enrollment->trainingFinished());
  // The gate opens from another thread while this one is (about to be)
  // inside poll(); the model can only come back if poll() waited for it.
  std::thread opener([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    e.gate.open();
  });
  auto trained = e.enrollment->poll(end + Duration::seconds(kSwapDelay + 0.5));
  opener.join();
  ASSERT_TRUE(trained.has_value()) << e.status.back().detail;
  EXPECT_NE(trained->model, nullptr);
  EXPECT_EQ(e.status.back().state, State::kDone);
  EXPECT_EQ(e.status.back().header.stamp, end + Duration::seconds(kSwapDelay + 0.5));
}

TEST(LiveEnrollmentTraining, CancelWhileTrainingDropsTheModel) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  GatedEnrollment e;
  ASSERT_TRUE(e.enrollment) << e.error;
  const Watchdog watchdog(e.gate);
  e.command(kStart, "alice", Stamp());
  const Stamp end = e.capture();
  ASSERT_TRUE(e.enrollment->training());
  e.command(kCancel, "", end);
  ASSERT_FALSE(e.replies.empty());
  EXPECT_TRUE(e.replies.back().accepted) << e.replies.back().reason;
  EXPECT_NE(e.replies.back().reason.find("while training"), std::string::npos)
      << e.replies.back().reason;
  EXPECT_EQ(e.status.back().state, State::kIdle);
  EXPECT_FALSE(e.enrollment->training());
  // The worker ends later; its model is never handed over, and a new
  // enrollment may start meanwhile.
  e.gate.open();
  EXPECT_FALSE(e.enrollment->poll(end + Duration::seconds(kSwapDelay)).has_value());
  e.command(kStart, "alice", end + Duration::seconds(kSwapDelay));
  EXPECT_TRUE(e.replies.back().accepted) << e.replies.back().reason;
  EXPECT_TRUE(e.enrollment->capturing());
}

// Through the backend: carol is enrolled, then enrolled again under another
// name; while the second model trains, every camera frame is still scored,
// with carol's model.
TEST(LiveEnrollmentTraining, TheStageKeepsScoringWithTheOldModelWhileTraining) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  EnrollmentRun run("follow_short.yaml", scratchDir("live_enrollment_keeps_scoring") + "/users.db",
                    {"enrollment.capture_frames=" + std::to_string(kCaptureFrames),
                     "enrollment.model_swap_delay=" + std::to_string(kSwapDelay)});
  ASSERT_TRUE(run.backend) << run.error;
  run.send(kStart, "carol");
  ASSERT_TRUE(run.stepUntil(8.0, [&] { return run.settled(); }));
  ASSERT_EQ(run.lastState(), State::kDone) << run.rec.status.back().detail;
  run.send(kStart, "carol-again");
  ASSERT_TRUE(run.stepUntil(8.0, [&] { return run.lastState() == State::kTraining; }));
  const Stamp training = run.rec.status.back().header.stamp;
  ASSERT_TRUE(run.stepUntil(8.0, [&] { return run.settled(); }));
  ASSERT_EQ(run.lastState(), State::kDone) << run.rec.status.back().detail;
  const Stamp done = run.rec.status.back().header.stamp;
  EXPECT_GE((done - training).toSeconds(), kSwapDelay);

  std::vector<msg::ModalityScores> during;
  for (const auto& s : run.rec.scores) {
    if (s.header.stamp > training && s.header.stamp < done) during.push_back(s);
  }
  // follow_short's camera runs at 15 Hz: about 15 frames in the second.
  EXPECT_GE(during.size(), 10u);
  EXPECT_GT(personsScored(during), static_cast<int>(during.size()) / 2);
}

// The same scenario and seed: the same status stamps and the same fused
// scores, frame by frame, although the trainings took different wall times.
TEST(LiveEnrollmentTraining, TwoRunsOfTheSameScenarioGiveTheSameOutputs) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  std::vector<std::unique_ptr<EnrollmentRun>> runs;
  for (int i = 0; i < 2; ++i) {
    runs.push_back(std::make_unique<EnrollmentRun>(
        "follow_short.yaml",
        scratchDir("live_enrollment_determinism_" + std::to_string(i)) + "/users.db",
        std::vector<std::string>{"enrollment.capture_frames=" + std::to_string(kCaptureFrames),
                                 "enrollment.model_swap_delay=" + std::to_string(kSwapDelay)}));
    EnrollmentRun& run = *runs.back();
    ASSERT_TRUE(run.backend) << run.error;
    run.send(kStart, "carol");
    ASSERT_TRUE(run.stepUntil(8.0, [&] { return run.settled(); }));
    run.stepFor(1.5);
  }
  const auto& a = runs[0]->rec;
  const auto& b = runs[1]->rec;
  ASSERT_EQ(a.status.size(), b.status.size());
  for (std::size_t i = 0; i < a.status.size(); ++i) {
    EXPECT_EQ(a.status[i].header.stamp, b.status[i].header.stamp) << i;
    EXPECT_EQ(a.status[i].state, b.status[i].state) << i;
  }
  ASSERT_EQ(a.fusion.size(), b.fusion.size());
  int compared = 0;
  for (std::size_t i = 0; i < a.fusion.size(); ++i) {
    ASSERT_EQ(a.fusion[i].people.size(), b.fusion[i].people.size()) << i;
    for (std::size_t k = 0; k < a.fusion[i].people.size(); ++k) {
      EXPECT_EQ(a.fusion[i].people[k].score, b.fusion[i].people[k].score) << i;
      EXPECT_EQ(a.fusion[i].people[k].accepted, b.fusion[i].people[k].accepted) << i;
      compared += a.fusion[i].people[k].rule_block != "none" ? 1 : 0;
    }
  }
  EXPECT_GT(compared, 10);
}

}  // namespace
}  // namespace attendant::recognition
