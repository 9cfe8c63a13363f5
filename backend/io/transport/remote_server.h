// Remote operation over ZeroMQ: telemetry on a PUB socket at PORT, requests
// (commands, heartbeats, parameters) on a ROUTER socket at PORT+1, both with
// CURVE when keys are given, clients authenticated by a ZAP handler.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>
#include <zmq.hpp>

#include "backend/core/config/config.h"
#include "backend/io/transport/curve_certificate.h"
#include "backend/io/transport/endpoint.h"
#include "backend/io/transport/lease_book.h"
#include "backend/io/transport/telemetry_publisher.h"
#include "backend/io/transport/zap_handler.h"
#include "backend/runtime/backend.h"

namespace attendant {
class BackendDescription;
class RemoteRequest;
class RemoteReply;
}  // namespace attendant

namespace attendant::io {

struct RemoteServerOptions {
  Duration reply_timeout = Duration::seconds(2.0);  // wall time a command waits for its reply
  std::size_t queue_capacity = 256;                 // light telemetry messages waiting
  int send_hwm = 200;                               // messages per subscriber / peer
  std::int64_t max_message_size = 65536;            // bytes of one request frame
  static RemoteServerOptions fromConfig(const Config& config);
};

// The server's certificate and the consoles allowed in.
struct ServerKeys {
  CurveCertificate server;  // with its secret key
  std::vector<CurveCertificate> authorized;
  // Reads DIR/server.cert_secret and DIR/authorized_clients/ (see keygen).
  static Result<ServerKeys> loadDirectory(const std::string& dir);
};

struct RemoteServerStats {
  TelemetryStats telemetry;
  std::uint64_t requests = 0;          // request frames read
  std::uint64_t replies = 0;           // replies sent
  std::uint64_t malformed = 0;         // unreadable frames or envelopes, wrong topic
  std::uint64_t schema_mismatch = 0;   // envelopes of another kSchemaVersion
  std::uint64_t unknown_request = 0;   // a RemoteRequest with no known body
  std::uint64_t oversize = 0;          // frames above max_message_size
  std::uint64_t commands_refused = 0;  // motion commands without the lease
  std::uint64_t reply_timeouts = 0;    // commands the backend did not answer in time
  std::uint64_t auth_accepted = 0;
  std::uint64_t auth_refused = 0;
};

// Thread-safety: start() and the destructor from one thread; stats() from any.
// The server runs two threads (requests + ZAP, telemetry) and must be
// destroyed before the Backend it serves.
class RemoteServer {
 public:
  // Binds and starts. Without keys only loopback addresses are allowed.
  static Result<std::unique_ptr<RemoteServer>> start(Backend& backend,
                                                     std::shared_ptr<LeaseBook> leases,
                                                     const Endpoint& endpoint,
                                                     std::optional<ServerKeys> keys,
                                                     RemoteServerOptions options);
  ~RemoteServer();
  RemoteServer(const RemoteServer&) = delete;
  RemoteServer& operator=(const RemoteServer&) = delete;

  RemoteServerStats stats() const;
  const Endpoint& endpoint() const { return endpoint_; }

 private:
  struct Peer {
    std::string routing_id;
    std::string client_id;  // Z85 key with CURVE, else derived from the routing id
    std::string key_prefix;
  };
  struct Pending {
    Peer peer;
    std::uint64_t correlation_id = 0;
    std::chrono::steady_clock::time_point deadline;
  };

  RemoteServer(Backend& backend, std::shared_ptr<LeaseBook> leases, RemoteServerOptions options);
  Status bind(const Endpoint& endpoint, const std::optional<ServerKeys>& keys);
  void run();
  void readRequest();
  void handleRequest(const Peer& peer, const RemoteRequest& request);
  void handleCommand(const Peer& peer, const RemoteRequest& request);
  void describe(BackendDescription* out) const;
  void completeReplies();
  void reply(const Peer& peer, const RemoteReply& reply);
  void replyError(const Peer& peer, std::uint64_t correlation_id, const std::string& error,
                  std::atomic<std::uint64_t>* counter);
  std::string consoleLabel(const Peer& peer) const;

  Backend& backend_;
  std::shared_ptr<LeaseBook> leases_;
  RemoteServerOptions options_;
  Endpoint endpoint_;
  zmq::context_t context_;
  std::unique_ptr<ZapHandler> zap_;
  zmq::socket_t zap_socket_;
  zmq::socket_t router_;
  // Shared with the bus callbacks: one may still run after its subscription
  // is cancelled (see Bus), so they must not point into the server.
  std::shared_ptr<TelemetryPublisher> telemetry_;
  struct ReplyInbox {
    std::mutex mutex;
    std::vector<msg::CommandReply> replies;  // drained by the request thread
  };
  std::shared_ptr<ReplyInbox> inbox_ = std::make_shared<ReplyInbox>();
  std::map<std::string, std::string> console_names_;  // client id -> name from heartbeats
  std::map<std::uint64_t, Pending> pending_;          // command id -> waiting request
  std::uint64_t reply_sequence_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> requests_{0}, replies_sent_{0}, malformed_{0}, schema_mismatch_{0},
      unknown_request_{0}, oversize_{0}, commands_refused_{0}, reply_timeouts_{0};
  Subscription telemetry_subscription_;
  Subscription reply_subscription_;
  std::thread thread_;
};

}  // namespace attendant::io
