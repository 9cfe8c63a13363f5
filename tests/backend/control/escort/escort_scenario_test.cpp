// The shipped wheelchair scenarios end to end: human-led pushing (seed 000,
// experiment VI.B) with the measurements the escort reports (gesture
// recognition against the script, the stop distances, the perception's
// cost), and picking up and handing over (experiment VI.A).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "backend/msgs/manipulation_msgs.h"
#include "backend/sim/gesture_script_score.h"
#include "backend/sim/robot_body.h"
#include "backend/sim/scenario_loader.h"
#include "tests/backend/control/escort/escort_run.h"
#include "tests/support/test_paths.h"

namespace attendant::control {
namespace {

TEST(EscortScenarioTest, HumanLedReproducesExperimentVIB) {
  const std::string path = testing::sourceDir() + "/sessions/scenarios/wheelchair_human_led.yaml";
  auto scenario = sim::loadScenarioFile(path);
  ASSERT_TRUE(scenario.isOk()) << scenario.status().toString();
  const testing::Run run = testing::runEscortScenario(scenario.value(), scenario->duration);

  // The behaviour's sequence of states, as in the paper.
  std::vector<std::string> sequence;
  for (const auto& s : run.states) {
    const std::string entry = s.state + (s.state == "suspended" ? " (" + s.reason + ")" : "");
    if (sequence.empty() || sequence.back() != entry) sequence.push_back(entry);
    std::printf("%6.2f s  %-24s %s\n", s.header.stamp.toSeconds(), s.state.c_str(),
                s.reason.c_str());
  }
  const std::vector<std::string> expected{"waiting_for_instruction",
                                          "pushing_forward",
                                          "suspended (collision detected from attitude)",
                                          "pushing_forward",
                                          "suspended (obstacle ahead)",
                                          "pushing_backward",
                                          "suspended (emergency stop)",
                                          "turning_right"};
  EXPECT_EQ(sequence, expected);
  EXPECT_TRUE(run.contacts.empty()) << "the wheelchair touched " << run.contacts.front();

  // Gesture accuracy: each scripted instruction sent once as the right
  // command within 1 s of its start; any other gesture command is spurious.
  const sim::GestureScore gestures =
      sim::scoreGestures(sim::scriptedInstructions(scenario.value()), run.commands);
  for (const auto& match : gestures.matches) {
    std::printf("scripted %s at %.1f s: recognised after %.2f s\n",
                msg::commandKindName(match.scripted.kind).c_str(), match.scripted.at_s,
                match.latency_s);
  }
  for (const auto& command : gestures.spurious) {
    std::printf("spurious %s at %.2f s\n", msg::commandKindName(command.kind).c_str(),
                command.stamp.toSeconds());
  }
  std::printf("gesture_accuracy_frac %.3f (%d of %zu), spurious gesture commands %zu\n",
              gestures.accuracy(), gestures.recognised(), gestures.matches.size(),
              gestures.spurious.size());
  EXPECT_EQ(gestures.matches.size(), 5u);
  EXPECT_EQ(gestures.recognised(), static_cast<int>(gestures.matches.size()));
  EXPECT_TRUE(gestures.spurious.empty());

  // The obstacle stop: the visual estimate when it fired, the gap left.
  for (const auto& o : run.obstacles) {
    if (!o.stop) continue;
    const testing::Run::Pose at = run.poseAt(o.header.stamp.toSeconds());
    std::printf("visual obstacle stop at %.2f s: distance %.3f m (threshold %.2f), robot x %.2f\n",
                o.header.stamp.toSeconds(), o.distance, o.stop_distance, at.x);
    break;
  }
  ASSERT_EQ(scenario->boxes.size(), 1u);
  const double box_face = scenario->boxes[0].center.x() - 0.5 * scenario->boxes[0].size.x();
  double min_gap = 1e9;
  for (const auto& p : run.truth) {
    min_gap = std::min(min_gap, box_face - (p.x + scenario->robot.push_distance +
                                            sim::RobotBody::kWheelchairLength));
  }
  std::printf("closest approach of the chair's front to the box: %.3f m\n", min_gap);
  EXPECT_GT(min_gap, 0.3);
  for (const auto& o : run.outliers) {
    std::printf("attitude outlier at %.2f s (d %.2f)\n", o.header.stamp.toSeconds(), o.d);
  }
  for (const auto& l : run.latencies) {
    std::printf("stage %-18s p50 %.2f ms p99 %.2f ms (%llu updates)\n", l.stage.c_str(), l.p50_ms,
                l.p99_ms, static_cast<unsigned long long>(l.count));
  }
}

// The bar model frame (floor below the bar's centre) in the base frame, truly.
Pose2D trueBarInBase(const msg::GroundTruth& truth) {
  return toPose2D(truth.robot.inverse() * truth.wheelchair);
}

TEST(EscortScenarioTest, PickAndHandReproducesExperimentVIA) {
  const std::string path =
      testing::sourceDir() + "/sessions/scenarios/wheelchair_pick_and_hand.yaml";
  auto scenario = sim::loadScenarioFile(path);
  ASSERT_TRUE(scenario.isOk()) << scenario.status().toString();
  const testing::Run run = testing::runEscortScenario(scenario.value(), scenario->duration);

  std::vector<std::string> sequence;
  for (const auto& s : run.states) {
    if (sequence.empty() || sequence.back() != s.state) sequence.push_back(s.state);
    std::printf("%6.2f s  %-24s %s\n", s.header.stamp.toSeconds(), s.state.c_str(),
                s.reason.c_str());
  }
  // Point, leave, pick up, return, find the bar (stepping up to it as often
  // as needed), grasp, hand over when the user looks back.
  const std::vector<std::string> head{"waiting_for_instruction",
                                      "waiting_for_pointing",
                                      "walking_to_object",
                                      "picking_up",
                                      "returning",
                                      "recognising_bar"};
  const std::vector<std::string> tail{"grasping", "waiting_for_face", "waiting_for_instruction"};
  ASSERT_GE(sequence.size(), head.size() + tail.size());
  EXPECT_EQ(std::vector<std::string>(sequence.begin(), sequence.begin() + head.size()), head);
  EXPECT_EQ(std::vector<std::string>(sequence.end() - tail.size(), sequence.end()), tail);
  for (auto it = sequence.begin() + head.size(); it != sequence.end() - tail.size(); ++it) {
    EXPECT_TRUE(*it == "returning" || *it == "recognising_bar") << *it;
  }
  EXPECT_EQ(run.states.back().reason, "the user looked back: object handed over");
  EXPECT_TRUE(run.contacts.empty()) << "touched " << run.contacts.front();

  // Where the robot came back to, against where it let go of the bar: the
  // odometry's drift is why the bar must be recognised.
  const msg::ArmCommand* release = nullptr;
  const msg::ArmCommand* grasp = nullptr;
  for (const auto& c : run.arm_commands) {
    if (c.action == msg::ArmAction::kReleaseBar && release == nullptr) release = &c;
    if (c.action == msg::ArmAction::kGraspBar) grasp = &c;
  }
  ASSERT_NE(release, nullptr);
  ASSERT_NE(grasp, nullptr);
  double arrived_at = -1.0;
  for (const auto& s : run.states) {
    if (s.state == "recognising_bar" && arrived_at < 0.0) arrived_at = s.header.stamp.toSeconds();
  }
  const testing::Run::Pose left = run.poseAt(release->header.stamp.toSeconds());
  const testing::Run::Pose back = run.poseAt(arrived_at);
  std::printf("came back %.3f m and %.2f deg from where the bar was let go\n",
              std::hypot(back.x - left.x, back.y - left.y),
              radToDeg(std::abs(normalizeAngle(back.yaw - left.yaw))));

  // The bar estimate the hands were sent to, against the truth (3 cm, 3 deg).
  const Pose2D truth = trueBarInBase(run.truthAt(grasp->header.stamp.toSeconds()));
  const double position_error = (grasp->bar.position() - truth.position()).norm();
  const double yaw_error = std::abs(normalizeAngle(grasp->bar.yaw - truth.yaw));
  std::printf("bar_position_error_m %.4f bar_yaw_error_deg %.2f\n", position_error,
              radToDeg(yaw_error));
  EXPECT_LE(position_error, 0.03);
  EXPECT_LE(radToDeg(yaw_error), 3.0);

  // The arms: holding the bar again, the bottle handed over.
  ASSERT_FALSE(run.arm_states.empty());
  const msg::ArmState& arm = run.arm_states.back();
  EXPECT_TRUE(arm.holding_bar);
  EXPECT_FALSE(arm.holding_object);
  EXPECT_EQ(arm.last_result, "handed bottle over");

  // The hand-over follows the user's look back within 2 s (counted from when
  // the robot was ready for it, if the user looked back earlier).
  double look_back_at = -1.0;
  for (const auto& step : scenario->people[0].script) {
    if (step.action == sim::ActionType::kLookBack) look_back_at = step.at;
  }
  double ready_at = -1.0;
  for (const auto& s : run.states) {
    if (s.state == "waiting_for_face") ready_at = s.header.stamp.toSeconds();
  }
  ASSERT_GT(look_back_at, 0.0);
  ASSERT_GT(ready_at, 0.0);
  const double handed_at = run.states.back().header.stamp.toSeconds();
  std::printf(
      "ready for the hand-over at %.2f s, user looks back at %.2f s, handed over at %.2f s\n",
      ready_at, look_back_at, handed_at);
  std::printf("face_found_delay_s %.2f\n", handed_at - std::max(look_back_at, ready_at));
  EXPECT_GE(handed_at, look_back_at);
  EXPECT_LE(handed_at - std::max(look_back_at, ready_at), 2.0);
}

}  // namespace
}  // namespace attendant::control
