// Where sensor data comes from: the simulator, a recorded session, an
// imported log or real devices. Downstream stages cannot tell them apart.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "backend/core/clock.h"
#include "backend/core/status.h"
#include "backend/core/time.h"
#include "backend/msgs/operation_msgs.h"

namespace attendant {

class Bus;
class CommandQueue;

struct SourceInfo {
  std::string kind;         // "simulator", "session", "bag", "carmen", "devices"
  std::string description;  // e.g. the scenario file and its title
  std::string behavior;     // the robot behaviour it calls for: "escort", "following", "none"
  Duration duration;        // nominal length; zero when unbounded
};

// Not thread-safe: the pipeline calls it from one thread at a time, except
// the forward* methods, which any thread may call.
class Source {
 public:
  virtual ~Source() = default;
  virtual SourceInfo info() const = 0;
  // Called once before the first step: subscribe to what the source consumes
  // (actuation commands for a simulated robot). Commands the source itself
  // issues (timed in a scenario) go through `commands`, the same path as the
  // operator's.
  virtual Status connect(Bus& bus, CommandQueue& commands) = 0;
  // Advances by one tick and publishes every message due in it. Returns
  // false, publishing nothing, once the source is exhausted.
  virtual bool step(Bus& bus) = 0;
  // The source's time; the backend's clock in deterministic and replay runs.
  virtual const Clock& clock() const = 0;
  virtual Duration tick() const = 0;
  // Random access, for recorded sources: publishes the state at `t` (the
  // latest message of every topic) and continues from there.
  virtual Status seek(Bus& /*bus*/, Stamp /*t*/) {
    return failedPrecondition("the source '" + info().kind + "' cannot seek");
  }

  // A source that mirrors another backend (a remote robot) relays that
  // backend's diagnostics and is paced by its messages, so the pipeline
  // neither publishes its own diagnostics nor sleeps between steps.
  virtual bool mirrorsBackend() const { return false; }
  // A mirroring source carries the operator's commands and parameter changes
  // to the backend it mirrors. nullopt: handle them locally (every other
  // source). A forwarded command's reply arrives on /command_reply with the
  // returned id.
  virtual std::optional<std::uint64_t> forwardCommand(const msg::Command& /*command*/) {
    return std::nullopt;
  }
  virtual std::optional<Status> forwardParameter(const std::string& /*key*/,
                                                 const std::string& /*value_text*/) {
    return std::nullopt;
  }
};

}  // namespace attendant
