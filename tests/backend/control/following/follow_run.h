// Runs a following scenario deterministically and scores it against the
// simulator's ground truth: distance to the user, time in the 1.5-2.1 m
// band, the person actually followed, recognition decisions per skeleton,
// lost/reacquired events and id switches of the user's track.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/control/following/follow_metrics.h"

namespace attendant::testing {

struct FollowRunOptions {
  std::string scenario;  // file under sessions/scenarios
  std::optional<std::uint64_t> seed;
  double until = 0.0;               // s; 0 = the whole scenario
  std::vector<std::string> config;  // "key=value"
};

using control::FollowSample;

// The shared following metrics (backend/control/following/follow_metrics.h)
// plus what the tests print.
struct FollowMetrics : control::FollowMetrics {
  bool created = false;
  std::string error;
  std::string enrollment;  // the enrollment report event
  std::vector<std::string> events;
  double wall_seconds = 0.0;
  std::string summary() const;
};

FollowMetrics runFollowScenario(const FollowRunOptions& options);

// Writes the trace as CSV to $ATTENDANT_FOLLOW_TRACE_DIR/<name>.csv when
// that variable is set (for tuning by eye); does nothing otherwise.
void writeTraceIfRequested(const FollowMetrics& metrics, const std::string& name);

}  // namespace attendant::testing
