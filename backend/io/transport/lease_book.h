// The motion lease of remote consoles (dead-man), shared by the server's
// request thread (heartbeats, command checks) and RemoteLeaseStage (lapse
// check on the pipeline's thread).
#pragma once

#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "backend/core/time.h"
#include "backend/msgs/operation_msgs.h"

namespace attendant::io {

// Commands that can move the robot need the lease; stopping never does,
// nor does enrolling or deleting a user (the robot does not move for it).
inline bool isMotionCommand(msg::CommandKind kind) {
  return kind != Command_Kind_STOP && kind != Command_Kind_EMERGENCY_STOP &&
         !msg::isEnrollmentCommand(kind);
}

// Thread-safe. All stamps are backend (simulated) time.
class LeaseBook {
 public:
  struct Lapse {
    std::string console;   // label of the console whose lease lapsed
    Stamp last_heartbeat;  // backend time of its last heartbeat
  };

  explicit LeaseBook(Duration timeout) : timeout_(timeout) {}

  Duration timeout() const { return timeout_; }
  // A heartbeat from `console_id` (its key) at `now`: takes the lease when
  // free, renews it when held by this console. Returns whether it holds it.
  bool heartbeat(const std::string& console_id, const std::string& label, Stamp now);
  // Whether `console_id` holds a live lease at `now`.
  bool holds(const std::string& console_id, Stamp now) const;
  // The current holder's label, if any.
  std::optional<std::string> holder() const;
  // When the holder's last heartbeat is more than timeout() before `now`:
  // frees the lease and returns who lapsed.
  std::optional<Lapse> takeLapse(Stamp now);

  // What a lapse does to the robot (the server installs Backend::sendCommand
  // of a STOP); called by RemoteLeaseStage. No-op until set.
  void setSafeStop(std::function<void()> safe_stop);
  void safeStop();

 private:
  const Duration timeout_;
  mutable std::mutex mutex_;
  std::string holder_id_;  // empty when free
  std::string holder_label_;
  Stamp last_heartbeat_;
  std::function<void()> safe_stop_;
};

}  // namespace attendant::io
