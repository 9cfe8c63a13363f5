// The console's side of remote operation as a Source: the telemetry of a
// backend elsewhere (`attendant-backend --listen`) is published on the local
// bus as if it had been produced here, and the operator's commands and
// parameter changes go to that backend. Views, the recorder and the review
// tools work on it unchanged; no behaviour runs locally.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "attendant/envelope.pb.h"
#include "backend/core/config/config.h"
#include "backend/io/transport/remote_client.h"
#include "backend/runtime/source.h"

namespace attendant::io {

struct RemoteSourceOptions {
  std::string console_name = "console";  // shown in the robot's audit log
  Duration heartbeat_period = Duration::seconds(0.1);
  Duration link_timeout = Duration::seconds(1.0);     // wall time without telemetry
  Duration connect_timeout = Duration::seconds(3.0);  // for the first answer
  Duration reply_timeout = Duration::seconds(2.5);    // the robot's own wait plus a margin
  std::size_t inbox_capacity = 4096;                  // messages waiting for the pipeline
  static RemoteSourceOptions fromConfig(const Config& config, std::string console_name);
};

struct RemoteLinkStats {
  std::uint64_t received = 0;        // telemetry messages published locally
  std::uint64_t unknown_topics = 0;  // topics this build cannot decode
  std::uint64_t inbox_dropped = 0;   // oldest messages dropped: the pipeline fell behind
  std::uint64_t requests = 0;        // commands, parameters and heartbeats sent
  std::uint64_t request_timeouts = 0;
  bool link_up = false;
  bool lease_held = false;
};

// Thread-safety: the Source methods from the pipeline's thread, the forward*
// methods and stats() from any thread. A link thread owns the sockets.
class RemoteSource final : public Source {
 public:
  // Connects, asks the backend to describe itself and starts the link. Fails
  // naming the endpoint when nothing answers in time: no backend listening
  // there, or (with CURVE) a console key it does not authorise.
  static Result<std::unique_ptr<RemoteSource>> open(const Endpoint& endpoint,
                                                    std::optional<ClientKeys> keys,
                                                    RemoteSourceOptions options);
  ~RemoteSource() override;
  RemoteSource(const RemoteSource&) = delete;
  RemoteSource& operator=(const RemoteSource&) = delete;

  // What the backend said when connecting.
  const BackendDescription& description() const { return description_; }
  // The backend's config in force when connecting, on this build's defaults.
  Result<Config> remoteConfig() const;
  RemoteLinkStats stats() const;

  SourceInfo info() const override;
  Status connect(Bus& bus, CommandQueue& commands) override;
  // Waits up to one tick of wall time for telemetry, then publishes what came.
  bool step(Bus& bus) override;
  const Clock& clock() const override { return clock_; }
  Duration tick() const override { return tick_; }
  bool mirrorsBackend() const override { return true; }
  std::optional<std::uint64_t> forwardCommand(const msg::Command& command) override;
  std::optional<Status> forwardParameter(const std::string& key,
                                         const std::string& value_text) override;

 private:
  using ReplyHandler = std::function<void(const RemoteReply&)>;
  struct Outgoing {
    RemoteRequest request;
    ReplyHandler on_reply;
  };
  struct Pending {
    ReplyHandler on_reply;
    std::chrono::steady_clock::time_point deadline;
  };

  RemoteSource(Endpoint endpoint, std::unique_ptr<RemoteClient> client,
               RemoteSourceOptions options);
  void runLink();
  void sendQueued();
  void sendHeartbeatIfDue(std::chrono::steady_clock::time_point now);
  void readReplies();
  void expireRequests(std::chrono::steady_clock::time_point now);
  void readTelemetry();
  void enqueue(RemoteRequest request, ReplyHandler on_reply);
  bool linkUp() const;  // with mutex_ held
  void publishLinkChange(Bus& bus, bool up);

  const Endpoint endpoint_;
  const RemoteSourceOptions options_;
  BackendDescription description_;
  Duration tick_;
  SimClock clock_;

  std::unique_ptr<RemoteClient> client_;      // the link thread's alone once it runs
  std::map<std::uint64_t, Pending> pending_;  // correlation id -> handler; link thread
  std::chrono::steady_clock::time_point next_heartbeat_;

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<TelemetryMessage> inbox_;
  std::vector<msg::CommandReply> replies_;  // forwarded commands' answers, local ids
  std::deque<Outgoing> outbox_;
  std::chrono::steady_clock::time_point last_telemetry_;
  std::uint64_t next_command_id_ = 1;
  RemoteLinkStats stats_;

  bool reported_link_up_ = true;  // pipeline thread: the last state announced
  std::atomic<bool> stopping_{false};
  std::thread link_;
};

}  // namespace attendant::io
