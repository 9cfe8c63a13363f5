// Native operation messages: commands, replies, behaviour state, speech,
// events and diagnostics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "attendant/operation.pb.h"
#include "backend/msgs/header.h"

namespace attendant::msg {

// The command vocabulary is defined once, in operation.proto.
using CommandKind = ::attendant::Command_Kind;
using CommandSource = ::attendant::Command_Source;
// "GO_FORWARD"; and back, false for an unknown name.
std::string commandKindName(CommandKind kind);
bool parseCommandKind(const std::string& name, CommandKind* kind);
std::string commandSourceName(CommandSource source);

struct Command {
  std::uint64_t id = 0;
  Stamp stamp;
  CommandKind kind = ::attendant::Command_Kind_KIND_UNSPECIFIED;
  CommandSource source = ::attendant::Command_Source_SOURCE_UNSPECIFIED;
  std::string issuer;
  std::string argument;  // ENROLL_START: person name; ENROLL_DELETE: user id or name
};

// ENROLL_START, ENROLL_CANCEL, ENROLL_DELETE: answered by the recognition
// stage, not by the behaviour.
bool isEnrollmentCommand(CommandKind kind);

struct CommandReply {
  std::uint64_t command_id = 0;
  bool accepted = false;
  std::string reason;
  std::string state_after;
};

struct BehaviorState {
  Header header;
  std::string behavior;
  std::string state;
  std::string reason;
  Stamp since;
  std::vector<std::string> allowed_commands;
};

struct Speech {
  Header header;
  std::string text;
};

struct Event {
  Header header;
  std::string kind;
  std::string detail;
  std::string source;
};

struct StageLatency {
  std::string stage;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  std::uint64_t count = 0;
};

struct TopicDrops {
  std::string topic;
  std::uint64_t dropped = 0;
};

// The SDEM monitor's judgement of one IMU sample.
struct AttitudeMonitor {
  Header header;
  double theta = 0.0;      // rad
  double mu = 0.0;         // rad
  double sigma = 0.0;      // rad
  double d = 0.0;          // 1
  double threshold = 0.0;  // 1
  enum class State { kIdle = 0, kLearning = 1, kMonitoring = 2, kOutlier = 3 };
  State state = State::kIdle;
  bool outlier = false;
};

struct Diagnostics {
  Header header;
  std::vector<StageLatency> stages;
  double end_to_end_p50_ms = 0.0;
  double end_to_end_p99_ms = 0.0;
  std::vector<TopicDrops> drops;
  double step_rate_hz = 0.0;
  double real_time_factor = 0.0;
};

}  // namespace attendant::msg
