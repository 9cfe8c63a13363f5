#include "tests/backend/control/escort/escort_run.h"

#include <gtest/gtest.h>

#include "backend/msgs/manipulation_topics.h"
#include "backend/sim/simulator.h"

namespace attendant::testing {

Run runEscortScenario(const sim::Scenario& scenario, double until) {
  Run run;
  auto simulator = sim::Simulator::fromScenario(scenario, std::nullopt, Config());
  EXPECT_TRUE(simulator.isOk()) << simulator.status().toString();
  if (!simulator.isOk()) return run;
  auto created = Backend::createWithSource(std::move(simulator.value()), Config(), scenario.seed);
  EXPECT_TRUE(created.isOk()) << created.status().toString();
  if (!created.isOk()) return run;
  Backend& backend = *created.value();
  std::vector<Subscription> subs;
  subs.push_back(
      backend.subscribe(topics::kCommand, [&](const auto& m) { run.commands.push_back(*m); }));
  subs.push_back(
      backend.subscribe(topics::kCommandReply, [&](const auto& m) { run.replies.push_back(*m); }));
  subs.push_back(
      backend.subscribe(topics::kBehaviorState, [&](const auto& m) { run.states.push_back(*m); }));
  subs.push_back(backend.subscribe(topics::kGesture, [&](const auto& m) {
    msg::Gesture g = *m;
    g.points.clear();  // not needed here; keeps the record small
    run.gestures.push_back(std::move(g));
  }));
  subs.push_back(backend.subscribe(topics::kFace, [&](const auto& m) { run.faces.push_back(*m); }));
  subs.push_back(backend.subscribe(topics::kAttitude, [&](const auto& m) {
    if (m->outlier) run.outliers.push_back(*m);
  }));
  subs.push_back(
      backend.subscribe(topics::kObstacle, [&](const auto& m) { run.obstacles.push_back(*m); }));
  subs.push_back(backend.subscribe(topics::kGaitState, [&](const auto& m) {
    msg::GaitState s = *m;
    s.footsteps.clear();
    run.gait.push_back(std::move(s));
  }));
  subs.push_back(backend.subscribe(topics::kGroundTruth, [&](const auto& m) {
    const Pose2D p = toPose2D(m->robot);
    run.truth.push_back({m->header.stamp.toSeconds(), p.x, p.y, p.yaw});
    run.contacts = m->contacts;
    msg::GroundTruth truth = *m;
    truth.people.clear();
    run.truth_messages.push_back(std::move(truth));
  }));
  subs.push_back(
      backend.subscribe(topics::kWheelchair, [&](const auto& m) { run.bars.push_back(*m); }));
  subs.push_back(
      backend.subscribe(topics::kArmState, [&](const auto& m) { run.arm_states.push_back(*m); }));
  subs.push_back(backend.subscribe(topics::kArmCommand,
                                   [&](const auto& m) { run.arm_commands.push_back(*m); }));
  subs.push_back(
      backend.subscribe(topics::kObjects, [&](const auto& m) { run.objects.push_back(*m); }));
  backend.runUntil(Stamp::fromSeconds(until));
  run.latencies = backend.stageLatencies();
  return run;
}

}  // namespace attendant::testing
