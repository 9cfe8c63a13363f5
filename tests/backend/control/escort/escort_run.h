// Test fixture: runs the whole escort pipeline on a simulator scenario
// (deterministic Backend::runUntil) and records what the escort tests look at.
#pragma once

#include <string>
#include <vector>

#include "backend/msgs/manipulation_msgs.h"
#include "backend/runtime/backend.h"
#include "backend/sim/scenario.h"

namespace attendant::testing {

// Everything the tests look at, recorded from the bus.
struct Run {
  struct Pose {
    double t, x, y, yaw;
  };
  std::vector<msg::Command> commands;
  std::vector<msg::CommandReply> replies;
  std::vector<msg::BehaviorState> states;
  std::vector<msg::Gesture> gestures;
  std::vector<msg::ObstacleEstimate> obstacles;
  std::vector<msg::GaitState> gait;
  std::vector<Pose> truth;
  std::vector<std::string> contacts;
  std::vector<msg::StageLatency> latencies;
  std::vector<msg::FaceEstimate> faces;
  std::vector<msg::AttitudeMonitor> outliers;  // attitude samples that raised an outlier
  std::vector<msg::WheelchairEstimate> bars;
  std::vector<msg::GroundTruth> truth_messages;  // people left out
  std::vector<msg::ArmState> arm_states;
  std::vector<msg::ArmCommand> arm_commands;
  std::vector<msg::DetectedObjects> objects;

  // First time at or after `from` that a confirmed gesture of `kind` was published.
  double firstGesture(msg::GestureKind kind, double from) const {
    for (const auto& g : gestures) {
      const double t = g.header.stamp.toSeconds();
      if (t >= from && g.kind == kind) return t;
    }
    return -1.0;
  }
  // The newest ground truth at or before t.
  const msg::GroundTruth& truthAt(double t) const {
    const msg::GroundTruth* best = &truth_messages.front();
    for (const auto& m : truth_messages) {
      if (m.header.stamp.toSeconds() <= t + 1e-9) best = &m;
    }
    return *best;
  }
  Pose poseAt(double t) const {
    Pose best = truth.front();
    for (const Pose& p : truth) {
      if (p.t <= t + 1e-9) best = p;
    }
    return best;
  }
  std::vector<msg::CommandKind> gestureCommands() const {
    std::vector<msg::CommandKind> out;
    for (const auto& c : commands) {
      if (c.source == ::attendant::Command_Source_GESTURE) out.push_back(c.kind);
    }
    return out;
  }
  const msg::StageLatency* latency(const std::string& stage) const {
    for (const auto& l : latencies) {
      if (l.stage == stage) return &l;
    }
    return nullptr;
  }
};

// Runs `scenario` until `until` (s) with the default config.
Run runEscortScenario(const sim::Scenario& scenario, double until);

}  // namespace attendant::testing
