// Replaying recorded sessions through the Backend: view mode shows the
// recorded outputs, re-run reproduces them exactly with the recorded config
// and changes them with another one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <string>
#include <vector>

#include "backend/io/session/mcap_reader.h"
#include "backend/io/session/session_recorder.h"
#include "backend/io/session/session_source.h"
#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

constexpr double kRunSeconds = 5.0;

// The outputs a re-run must reproduce: behaviour, its commands to the robot,
// the attitude monitor and every event, in publish order.
bool isDecisionTopic(const std::string& name) {
  return name == topics::kBehaviorState.name || name == topics::kCmdVel.name ||
         name == topics::kCommandReply.name || name == topics::kAttitude.name ||
         name == topics::kSpeech.name || name == "/events";
}

struct Captured {
  std::vector<std::string> topics;
  std::vector<std::string> bytes;
};

Subscription capture(Backend& backend, Captured* out) {
  return backend.subscribeAll([out](const TopicInfo& info, const ErasedMessage& message) {
    if (!isDecisionTopic(info.name)) return;
    out->topics.push_back(info.name);
    out->bytes.push_back(info.encode(message.get()));
  });
}

Result<std::unique_ptr<session::SessionRecorder>> startRecording(Backend& backend,
                                                                 const std::string& path,
                                                                 const std::string& scenario) {
  auto options = session::RecorderOptions::fromConfig(backend.config());
  if (!options.isOk()) return options.status();
  options->lossless = true;
  session::SessionDescription description;
  description.config_yaml = backend.config().toYaml();
  description.scenario_path = scenario;
  description.seed = backend.seed();
  description.source = backend.sourceInfo().kind;
  description.behavior = backend.sourceInfo().behavior;
  description.tick_ns = backend.tick().ns();
  return session::SessionRecorder::start(backend.bus(), backend.clock(), path, options.value(),
                                         description);
}

// Records kRunSeconds of the escort scenario with an operator's GO_FORWARD
// at 1 s, capturing the decisions as they were published live.
class SessionReplayTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = testing::sourceDir() + "/sessions/scenarios/wheelchair_human_led.yaml";
    // Per process: ctest runs each test in its own process, in parallel, and
    // scratchDir() empties the folder it returns.
    path_ = testing::scratchDir("SessionReplayTest_" + std::to_string(getpid())) + "/escort.mcap";
    BackendOptions options;
    options.scenario_path = scenario_;
    auto backend = Backend::create(std::move(options));
    ASSERT_TRUE(backend.isOk()) << backend.status().toString();
    Backend& live = *backend.value();
    auto recorder = startRecording(live, path_, scenario_);
    ASSERT_TRUE(recorder.isOk()) << recorder.status().toString();
    auto subscription = capture(live, &live_);
    live.runUntil(Stamp::fromSeconds(1.0));
    live.sendCommand(::attendant::Command_Kind_GO_FORWARD, ::attendant::Command_Source_OPERATOR,
                     "replay-test");
    live.runUntil(Stamp::fromSeconds(kRunSeconds));
    const Status status = recorder.value()->stop();
    ASSERT_TRUE(status.isOk()) << status.toString();
    ASSERT_EQ(recorder.value()->stats().dropped_total, 0u);
  }

  static std::string scenario_;
  static std::string path_;
  static Captured live_;
};
std::string SessionReplayTest::scenario_;
std::string SessionReplayTest::path_;
Captured SessionReplayTest::live_;

TEST_F(SessionReplayTest, RecordedRunDescribesItself) {
  auto reader = mcap::McapReader::open(path_);
  ASSERT_TRUE(reader.isOk()) << reader.status().toString();
  auto run = session::readRecordedRun(*reader.value());
  ASSERT_TRUE(run.isOk()) << run.status().toString();
  EXPECT_EQ(run->behavior, "escort");
  EXPECT_EQ(run->scenario_path, scenario_);
  EXPECT_GT(run->tick.ns(), 0);
  EXPECT_LT(run->start.toSeconds(), 0.1);
  EXPECT_NEAR(run->end.toSeconds(), kRunSeconds, 0.1);
}

// Same sensors, same commands, same config and seed: the same decisions,
// byte for byte.
TEST_F(SessionReplayTest, RerunWithTheRecordedConfigReproducesTheDecisions) {
  BackendOptions options;
  options.session_path = path_;
  options.replay_mode = "rerun";
  auto backend = Backend::create(std::move(options));
  ASSERT_TRUE(backend.isOk()) << backend.status().toString();
  EXPECT_EQ(backend.value()->sourceInfo().behavior, "escort");
  Captured rerun;
  auto subscription = capture(*backend.value(), &rerun);
  while (backend.value()->step()) {
  }
  ASSERT_GT(rerun.bytes.size(), 50u);
  ASSERT_EQ(rerun.topics, live_.topics);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < rerun.bytes.size(); ++i) {
    differing += rerun.bytes[i] != live_.bytes[i];
  }
  EXPECT_EQ(differing, 0u);
  // The operator's command was resubmitted and answered again (besides
  // those the re-run perception recognised from the user's gestures).
  int replies = 0;
  for (const auto& topic : rerun.topics) replies += topic == topics::kCommandReply.name;
  EXPECT_GE(replies, 1);
}

TEST_F(SessionReplayTest, RerunWithAnotherThresholdChangesTheAttitudeMonitor) {
  BackendOptions options;
  options.session_path = path_;
  options.replay_mode = "rerun";
  // Only the change to the defaults is applied over the recorded config.
  ASSERT_TRUE(options.config.set("attitude.threshold", "0.5").isOk());
  auto backend = Backend::create(std::move(options));
  ASSERT_TRUE(backend.isOk()) << backend.status().toString();
  EXPECT_DOUBLE_EQ(backend.value()->config().getDouble("attitude.threshold"), 0.5);
  Captured rerun;
  auto subscription = capture(*backend.value(), &rerun);
  while (backend.value()->step()) {
  }
  EXPECT_NE(rerun.bytes, live_.bytes);
}

TEST_F(SessionReplayTest, ViewPublishesTheRecordedOutputsAndSeeks) {
  BackendOptions options;
  options.session_path = path_;
  auto backend = Backend::create(std::move(options));
  ASSERT_TRUE(backend.isOk()) << backend.status().toString();
  EXPECT_EQ(backend.value()->sourceInfo().behavior, "none");
  Captured viewed;
  auto subscription = capture(*backend.value(), &viewed);
  while (backend.value()->step()) {
  }
  // Every recorded decision comes out as it was, except command replies
  // (view publishes the recorded audit events instead); no behaviour runs,
  // so nothing new is added.
  Captured expected;
  for (std::size_t i = 0; i < live_.topics.size(); ++i) {
    if (live_.topics[i] == topics::kCommandReply.name) continue;
    expected.topics.push_back(live_.topics[i]);
    expected.bytes.push_back(live_.bytes[i]);
  }
  ASSERT_EQ(viewed.topics, expected.topics);
  EXPECT_EQ(viewed.bytes, expected.bytes);

  std::map<std::string, int> after_seek;
  auto counting = backend.value()->subscribeAll(
      [&](const TopicInfo& info, const ErasedMessage&) { ++after_seek[info.name]; });
  ASSERT_TRUE(backend.value()->seek(Stamp::fromSeconds(3.0)).isOk());
  EXPECT_EQ(backend.value()->now(), Stamp::fromSeconds(3.0));
  // One latest message per recorded topic with a message before 3 s.
  EXPECT_EQ(after_seek[std::string(topics::kCameraColor.name)], 1);
  EXPECT_EQ(after_seek[std::string(topics::kBehaviorState.name)], 1);
  EXPECT_TRUE(backend.value()->step());
  EXPECT_GT(backend.value()->now(), Stamp::fromSeconds(3.0));
}

// Viewing runs no stage, so a parameter that is not live may change there
// (for a re-run from the console); a re-run's stages refuse it as live runs do.
TEST_F(SessionReplayTest, ViewingAcceptsEveryParameterARerunOnlyLiveOnes) {
  for (const char* mode : {"view", "rerun"}) {
    BackendOptions options;
    options.session_path = path_;
    options.replay_mode = mode;
    auto backend = Backend::create(std::move(options));
    ASSERT_TRUE(backend.isOk()) << backend.status().toString();
    const bool viewing = std::string(mode) == "view";
    EXPECT_EQ(backend.value()->everyParameterEditable(), viewing) << mode;
    const Status status = backend.value()->setParameter("escort.gesture_forward_min_deg", "170");
    EXPECT_EQ(status.isOk(), viewing) << mode << ": " << status.toString();
    EXPECT_TRUE(backend.value()->setParameter("attitude.threshold", "3").isOk()) << mode;
  }
}

TEST(SessionReplayErrors, BadFileAndModeAreInvalidArguments) {
  BackendOptions missing;
  missing.session_path = "/nonexistent/session.mcap";
  auto backend = Backend::create(std::move(missing));
  ASSERT_FALSE(backend.isOk());
  EXPECT_NE(backend.status().message().find("/nonexistent/session.mcap"), std::string::npos);
  EXPECT_EQ(session::parseReplayMode("fast").status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace attendant
