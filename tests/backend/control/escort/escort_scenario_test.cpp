// The shipped human-led wheelchair scenario (seed 000, experiment VI.B) end
// to end, with the measurements the escort reports: gesture recognition
// against the script, the stop distances and the perception's cost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

}  // namespace
}  // namespace attendant::control
