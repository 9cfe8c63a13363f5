// The escort perception stage on frames of the simulator's head camera,
// wired to a bare bus: what it publishes and which commands it sends.
#include "backend/perception/escort/escort_perception_stage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "backend/sim/camera_rig.h"
#include "tests/backend/perception/escort/escort_sim_scene.h"

namespace attendant::perception {
namespace {

using testing::EscortSimScene;
using testing::seated;

// One stage on its own bus, fed simulator frames one tick at a time.
class StageHarness {
 public:
  explicit StageHarness(std::uint64_t seed, std::vector<sim::BoxObstacle> boxes = {},
                        const std::vector<std::pair<std::string, std::string>>& settings = {})
      : scene_(seed, std::move(boxes)) {
    for (const auto& [key, value] : settings) {
      const Status set = config_.set(key, value, "test");
      EXPECT_TRUE(set.isOk()) << set.toString();
    }
    subscriptions_.push_back(
        bus_.subscribe(topics::kCommand, [this](const auto& c) { commands.push_back(*c); }));
    subscriptions_.push_back(
        bus_.subscribe(topics::kGesture, [this](const auto& g) { gestures.push_back(*g); }));
    subscriptions_.push_back(
        bus_.subscribe(topics::kObstacle, [this](const auto& o) { obstacles.push_back(*o); }));
    subscriptions_.push_back(
        bus_.subscribe(topics::kWheelchair, [this](const auto& w) { chairs.push_back(*w); }));
    subscriptions_.push_back(
        bus_.subscribe(topics::kFace, [this](const auto& f) { faces.push_back(*f); }));
    subscriptions_.push_back(bus_.subscribe(
        topics::kWheelchairParticles, [this](const auto& p) { bar_particles.push_back(*p); }));
    subscriptions_.push_back(bus_.subscribe(
        topics::kFaceParticles, [this](const auto& p) { face_particles.push_back(*p); }));
    StageContext context(bus_, config_, Rng(seed), clock_, nullptr, stage_.name(), 8);
    const Status status = stage_.connect(context);
    EXPECT_TRUE(status.isOk()) << status.toString();
  }

  // Renders `frames` frames of the user doing `activity` and runs the stage
  // on each; returns the mean wall time per processed frame (ms).
  double run(const sim::PersonActivity& activity, int frames,
             const Pose2D& chair = EscortSimScene::nominalChair()) {
    double total_ms = 0.0;
    for (int i = 0; i < frames; ++i) {
      testing::EscortFrame frame = scene_.render(chair, activity);
      clock_.advanceTo(frame.capture.color.header.stamp);
      bus_.publish(topics::kCameraColor, frame.capture.color);
      bus_.publish(topics::kCameraDepth, frame.capture.depth);
      const auto start = std::chrono::steady_clock::now();
      stage_.update(clock_.now());
      total_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
    }
    return total_ms / frames;
  }

  std::vector<msg::Command> commands;
  std::vector<msg::Gesture> gestures;
  std::vector<msg::ObstacleEstimate> obstacles;
  std::vector<msg::WheelchairEstimate> chairs;
  std::vector<msg::FaceEstimate> faces;
  std::vector<msg::ParticleSet> bar_particles;
  std::vector<msg::ParticleSet> face_particles;
  EscortPerceptionStage& stage() { return stage_; }
  EscortSimScene& scene() { return scene_; }

 private:
  Bus bus_;
  Config config_;
  SimClock clock_;
  EscortSimScene scene_;
  EscortPerceptionStage stage_;
  std::vector<Subscription> subscriptions_;
};

TEST(EscortPerceptionStageTest, ConfigCameraMountIsTheSimulatorsHeadCamera) {
  const EscortPerceptionOptions options = EscortPerceptionOptions::fromConfig(Config());
  const sim::CameraMount mount = sim::cameraMountFor(sim::RobotType::kHumanoidWheelchair);
  EXPECT_NEAR((options.camera_offset - mount.offset).norm(), 0.0, 1e-9);
  EXPECT_NEAR(options.camera_pitch, mount.pitch, 1e-9);
  // The bar prior is where the simulator's grip bar is when the hands hold it.
  const Pose2D bar = EscortSimScene::barOf(EscortSimScene::nominalChair());
  EXPECT_NEAR(options.bar_prior.x, bar.x, 1e-9);
  EXPECT_NEAR(options.bar_prior.y, bar.y, 1e-9);
}

TEST(EscortPerceptionStageTest, HeldPointingIsOneGestureCommand) {
  StageHarness h(61);
  const double ms = h.run(seated(false, false, true, sim::PointDirection::kRight), 20);
  std::printf("escort perception: %.1f ms per 640x480 frame (mean of 20)\n", ms);
  ASSERT_EQ(h.gestures.size(), 20u);
  EXPECT_EQ(h.gestures.back().kind, msg::GestureKind::kTurnRight);
  EXPECT_GT(h.gestures.back().points.size(), 10u);
  ASSERT_EQ(h.commands.size(), 1u);
  EXPECT_EQ(h.commands[0].kind, ::attendant::Command_Kind_TURN_RIGHT);
  EXPECT_EQ(h.commands[0].source, ::attendant::Command_Source_GESTURE);
  EXPECT_GE(h.commands[0].id, kGestureCommandIdBase);
  // Particle sets on every third frame; the bar filter's are full poses.
  EXPECT_EQ(h.bar_particles.size(), 7u);
  EXPECT_EQ(h.chairs.size(), 7u);  // the bar filter runs on every third frame
  EXPECT_TRUE(h.bar_particles[0].has_yaw);
  EXPECT_EQ(h.bar_particles[0].particles.size(), 500u);
  EXPECT_EQ(h.face_particles[0].particles.size(), 300u);
  EXPECT_EQ(h.stage().framesProcessed(), 20u);
}

TEST(EscortPerceptionStageTest, EachNewGestureIsSentAndARepeatNeedsARelease) {
  StageHarness h(62);
  h.run(seated(false, false, true, sim::PointDirection::kForward), 6);
  h.run(seated(false, true), 6);  // raised hand: emergency stop
  h.run(seated(), 4);             // shorter than the release: no re-arm
  h.run(seated(false, true), 6);
  h.run(seated(), 12);  // released
  h.run(seated(false, true), 6);
  ASSERT_EQ(h.commands.size(), 3u);
  EXPECT_EQ(h.commands[0].kind, ::attendant::Command_Kind_GO_FORWARD);
  EXPECT_EQ(h.commands[1].kind, ::attendant::Command_Kind_EMERGENCY_STOP);
  EXPECT_EQ(h.commands[2].kind, ::attendant::Command_Kind_EMERGENCY_STOP);
  EXPECT_NE(h.commands[1].id, h.commands[2].id);
}

// The face filter runs on the skin colour model of the default config; the
// simulated user's face is in the default skin tone.
TEST(EscortPerceptionStageTest, LookingBackIsGoBackward) {
  StageHarness h(63);
  if (!h.scene().hasFaces()) GTEST_SKIP() << "ORL faces not found under ../shared/data";
  h.run(seated(), 10);
  EXPECT_FALSE(h.faces.back().looking_back) << "weight sum " << h.faces.back().weight_sum;
  EXPECT_TRUE(h.commands.empty());
  h.run(seated(true), 15);
  EXPECT_TRUE(h.faces.back().looking_back) << "weight sum " << h.faces.back().weight_sum;
  ASSERT_EQ(h.commands.size(), 1u);
  EXPECT_EQ(h.commands[0].kind, ::attendant::Command_Kind_GO_BACKWARD);
}

TEST(EscortPerceptionStageTest, ObstacleAheadOfTheChairStops) {
  sim::BoxObstacle box;
  box.name = "box";
  box.center = {2.05, 0.0};
  box.size = {0.3, 0.6, 0.4};
  StageHarness h(64, {box});
  h.run(seated(), 2);
  ASSERT_EQ(h.obstacles.size(), 2u);
  const msg::ObstacleEstimate& o = h.obstacles.back();
  EXPECT_TRUE(o.found);
  EXPECT_TRUE(o.stop);
  EXPECT_NEAR(o.nearest.x(), 1.9, 0.04);
  EXPECT_EQ(o.header.frame_id, "base_link");
}

TEST(EscortPerceptionStageTest, BarEstimateConvergesOnTheHeldBar) {
  StageHarness h(65, {}, {{"escort.bar_every_frames", "1"}});
  h.run(seated(), 30);
  ASSERT_EQ(h.chairs.size(), 30u);
  // The last converged estimate (convergence is a spread test on a noisy cloud).
  auto last = std::find_if(h.chairs.rbegin(), h.chairs.rend(),
                           [](const msg::WheelchairEstimate& w) { return w.converged; });
  ASSERT_NE(last, h.chairs.rend()) << "never converged; last spread " << h.chairs.back().spread_xy
                                   << " m " << h.chairs.back().spread_yaw << " rad";
  const msg::WheelchairEstimate& e = *last;
  const Pose2D truth = EscortSimScene::barOf(EscortSimScene::nominalChair());
  std::printf("bar estimate (%.3f %.3f %.2f deg) truth (%.3f %.3f), spread %.3f m\n", e.pose.x,
              e.pose.y, radToDeg(e.pose.yaw), truth.x, truth.y, e.spread_xy);
  EXPECT_LT(std::hypot(e.pose.x - truth.x, e.pose.y - truth.y), 0.03);
  EXPECT_LT(std::abs(e.pose.yaw), degToRad(3.0));
  EXPECT_NEAR(e.grip_bar.translation().z(), sim::RobotBody::kGripBarHeight, 1e-6);
}

// The estimate carries the straight edges themselves (image pixels), at
// most kMaxWheelchairEdges of them, and `lines` still counts all.
TEST(EscortPerceptionStageTest, BarEstimateCarriesItsStraightEdges) {
  StageHarness h(66, {}, {{"escort.bar_every_frames", "1"}});
  h.run(seated(), 5);
  ASSERT_EQ(h.chairs.size(), 5u);
  for (const msg::WheelchairEstimate& e : h.chairs) {
    EXPECT_GT(e.lines, 0u);
    EXPECT_EQ(e.edges.size(), std::min<std::size_t>(e.lines, msg::kMaxWheelchairEdges));
    for (const msg::ImageSegment& edge : e.edges) {
      for (const Eigen::Vector2f& p : {edge.from, edge.to}) {
        EXPECT_GE(p.x(), 0.0f);
        EXPECT_LT(p.x(), 640.0f);
        EXPECT_GE(p.y(), 0.0f);
        EXPECT_LT(p.y(), 480.0f);
      }
      // HoughLinesP's minimum length (escort.bar_hough_min_length, 20 px),
      // less a pixel for the rounding of the endpoints.
      EXPECT_GE((edge.to - edge.from).norm(), 19.0f);
    }
  }
}

}  // namespace
}  // namespace attendant::perception
