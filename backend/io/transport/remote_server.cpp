#include "backend/io/transport/remote_server.h"

#include <cstdio>

#include "attendant/envelope.pb.h"
#include "backend/core/logging.h"
#include "backend/msgs/schema_version.h"

namespace attendant::io {
namespace {

constexpr const char* kRequestTopic = "/remote/request";
constexpr const char* kReplyTopic = "/remote/reply";
constexpr const char* kZapDomain = "attendant";
constexpr int kPollMs = 5;

std::string hex(const std::string& bytes) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += kDigits[c >> 4];
    out += kDigits[c & 15];
  }
  return out;
}

void setCommonOptions(zmq::socket_t& socket, const RemoteServerOptions& options) {
  socket.set(zmq::sockopt::linger, 0);
  socket.set(zmq::sockopt::sndhwm, options.send_hwm);
  socket.set(zmq::sockopt::rcvhwm, options.send_hwm);
}

}  // namespace

RemoteServerOptions RemoteServerOptions::fromConfig(const Config& config) {
  RemoteServerOptions options;
  options.reply_timeout = Duration::seconds(config.getDouble("transport.reply_timeout"));
  options.queue_capacity = static_cast<std::size_t>(config.getInt("transport.queue_capacity"));
  options.send_hwm = static_cast<int>(config.getInt("transport.send_hwm"));
  options.max_message_size = config.getInt("transport.max_message_size");
  return options;
}

Result<ServerKeys> ServerKeys::loadDirectory(const std::string& dir) {
  auto server = CurveCertificate::load(KeyDirectoryLayout::serverSecret(dir));
  if (!server.isOk()) return server.status();
  if (server.value().secret_key.empty()) {
    return invalidArgument(KeyDirectoryLayout::serverSecret(dir) + ": no curve secret-key");
  }
  auto authorized = loadAuthorizedClients(KeyDirectoryLayout::authorizedDir(dir));
  if (!authorized.isOk()) return authorized.status();
  return ServerKeys{std::move(server.value()), std::move(authorized.value())};
}

RemoteServer::RemoteServer(Backend& backend, std::shared_ptr<LeaseBook> leases,
                           RemoteServerOptions options)
    : backend_(backend), leases_(std::move(leases)), options_(options) {}

Result<std::unique_ptr<RemoteServer>> RemoteServer::start(Backend& backend,
                                                          std::shared_ptr<LeaseBook> leases,
                                                          const Endpoint& endpoint,
                                                          std::optional<ServerKeys> keys,
                                                          RemoteServerOptions options) {
  if (!keys && !endpoint.isLoopback()) {
    return invalidArgument("refusing to listen on '" + endpoint.telemetryUri() +
                           "' without keys: unencrypted remote operation is allowed on loopback "
                           "(127.0.0.1) only; create keys with `attendant-backend keygen DIR` "
                           "and pass --keys DIR");
  }
  if (!leases) return invalidArgument("remote server needs the lease book of its RemoteLeaseStage");
  std::unique_ptr<RemoteServer> server(new RemoteServer(backend, std::move(leases), options));
  Status status = server->bind(endpoint, keys);
  if (!status.isOk()) return status;
  return server;
}

Status RemoteServer::bind(const Endpoint& endpoint, const std::optional<ServerKeys>& keys) {
  endpoint_ = endpoint;
  zmq::socket_t publisher(context_, zmq::socket_type::pub);
  router_ = zmq::socket_t(context_, zmq::socket_type::router);
  try {
    if (keys) {
      // The ZAP handler must be bound before any CURVE handshake can start.
      zap_ = std::make_unique<ZapHandler>(keys->authorized);
      zap_socket_ = zmq::socket_t(context_, zmq::socket_type::rep);
      zap_socket_.set(zmq::sockopt::linger, 0);
      zap_socket_.bind(kZapEndpoint);
    }
    for (zmq::socket_t* socket : {&publisher, &router_}) {
      setCommonOptions(*socket, options_);
      if (keys) {
        socket->set(zmq::sockopt::curve_server, 1);
        socket->set(zmq::sockopt::curve_secretkey, keys->server.secret_key);
        socket->set(zmq::sockopt::zap_domain, kZapDomain);
      }
    }
    // A hard ceiling well above the checked limit: libzmq drops the peer
    // beyond it, so no frame can exhaust memory; below it, an error reply.
    router_.set(zmq::sockopt::maxmsgsize, options_.max_message_size * 2);
    router_.set(zmq::sockopt::router_mandatory, 0);
    // The PUB socket only ever receives subscriptions (topic names).
    publisher.set(zmq::sockopt::maxmsgsize, std::int64_t{4096});
    publisher.bind(endpoint.telemetryUri());
    router_.bind(endpoint.requestUri());
  } catch (const zmq::error_t& e) {
    return Status(StatusCode::kUnavailable, "cannot listen on " + endpoint.telemetryUri() +
                                                " and " + endpoint.requestUri() + ": " + e.what());
  }
  telemetry_ = std::make_shared<TelemetryPublisher>(std::move(publisher), options_.queue_capacity);
  reply_subscription_ =
      backend_.subscribe(topics::kCommandReply, [inbox = inbox_](const auto& reply) {
        std::lock_guard<std::mutex> lock(inbox->mutex);
        inbox->replies.push_back(*reply);
      });
  telemetry_subscription_ =
      backend_.subscribeAll([publisher = telemetry_, &backend = backend_](
                                const TopicInfo& info, const ErasedMessage& message) {
        publisher->offer(info, message, backend.now());
      });
  leases_->setSafeStop(
      [this] { backend_.sendCommand(Command_Kind_STOP, Command_Source_REMOTE, "dead-man"); });
  thread_ = std::thread([this] { run(); });
  moduleLogger("transport")
      ->info("remote operation: telemetry on {}, requests on {}, {}", endpoint.telemetryUri(),
             endpoint.requestUri(), keys ? "CURVE" : "unencrypted (loopback)");
  return Status::ok();
}

RemoteServer::~RemoteServer() {
  leases_->setSafeStop(nullptr);
  telemetry_subscription_.reset();
  reply_subscription_.reset();
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  // Closes the PUB socket before the context terminates.
  telemetry_->stop();
}

RemoteServerStats RemoteServer::stats() const {
  RemoteServerStats s;
  if (telemetry_) s.telemetry = telemetry_->stats();
  s.requests = requests_;
  s.replies = replies_sent_;
  s.malformed = malformed_;
  s.schema_mismatch = schema_mismatch_;
  s.unknown_request = unknown_request_;
  s.oversize = oversize_;
  s.commands_refused = commands_refused_;
  s.reply_timeouts = reply_timeouts_;
  if (zap_) {
    s.auth_accepted = zap_->accepted();
    s.auth_refused = zap_->refused();
  }
  return s;
}

void RemoteServer::run() {
  auto log = moduleLogger("transport");
  while (!stopping_) {
    std::vector<zmq::pollitem_t> items = {{router_.handle(), 0, ZMQ_POLLIN, 0}};
    if (zap_) items.push_back({zap_socket_.handle(), 0, ZMQ_POLLIN, 0});
    try {
      zmq::poll(items, std::chrono::milliseconds(kPollMs));
      if (zap_ && (items[1].revents & ZMQ_POLLIN)) zap_->handleOne(zap_socket_);
      if (items[0].revents & ZMQ_POLLIN) readRequest();
      completeReplies();
    } catch (const zmq::error_t& e) {
      // A peer's misbehaviour must not end the service.
      log->warn("remote operation: socket error: {}", e.what());
    }
  }
}

void RemoteServer::readRequest() {
  std::vector<zmq::message_t> frames;
  while (true) {
    zmq::message_t frame;
    if (!router_.recv(frame, zmq::recv_flags::dontwait)) break;
    const bool more = frame.more();
    frames.push_back(std::move(frame));
    if (!more) break;
  }
  if (frames.empty()) return;
  ++requests_;
  Peer peer;
  peer.routing_id = frames[0].to_string();
  // zmq_msg_gets rather than message_t::gets: the property is absent without CURVE.
  const char* user_id = zmq_msg_gets(frames.back().handle(), "User-Id");
  if (user_id != nullptr && *user_id != '\0') {
    peer.client_id = user_id;
    peer.key_prefix = peer.client_id.substr(0, 8);
  } else {
    peer.client_id = "anonymous-" + hex(peer.routing_id);
    peer.key_prefix = "nokey";
  }
  // A DEALER sends [payload]; a REQ-style peer [empty, payload].
  std::size_t payload_index = 1;
  if (frames.size() == 3 && frames[1].size() == 0) payload_index = 2;
  if (frames.size() != payload_index + 1) {
    replyError(peer, 0, "expected one frame holding an Envelope", &malformed_);
    return;
  }
  const zmq::message_t& payload = frames[payload_index];
  if (static_cast<std::int64_t>(payload.size()) > options_.max_message_size) {
    replyError(peer, 0,
               "request of " + std::to_string(payload.size()) + " bytes exceeds the limit of " +
                   std::to_string(options_.max_message_size) + " bytes",
               &oversize_);
    return;
  }
  Envelope envelope;
  if (!envelope.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    replyError(peer, 0, "request is not a serialized attendant.Envelope", &malformed_);
    return;
  }
  if (envelope.schema_version() != kSchemaVersion) {
    replyError(peer, 0,
               "schema version " + std::to_string(envelope.schema_version()) +
                   " not supported; this backend speaks version " + std::to_string(kSchemaVersion),
               &schema_mismatch_);
    return;
  }
  RemoteRequest request;
  if (envelope.topic() != kRequestTopic || !request.ParseFromString(envelope.payload())) {
    replyError(peer, 0,
               "expected an Envelope on topic '" + std::string(kRequestTopic) +
                   "' carrying an attendant.RemoteRequest (got topic '" + envelope.topic() + "')",
               &malformed_);
    return;
  }
  handleRequest(peer, request);
}

std::string RemoteServer::consoleLabel(const Peer& peer) const {
  std::string name;
  const auto it = console_names_.find(peer.client_id);
  if (it != console_names_.end()) name = it->second;
  if (name.empty() && zap_) name = zap_->nameOf(peer.client_id);
  if (name.empty()) name = "remote";
  return name + "@" + peer.key_prefix;
}

void RemoteServer::handleRequest(const Peer& peer, const RemoteRequest& request) {
  RemoteReply out;
  out.set_correlation_id(request.correlation_id());
  switch (request.body_case()) {
    case RemoteRequest::kHeartbeat: {
      if (!request.heartbeat().console().empty()) {
        console_names_[peer.client_id] = request.heartbeat().console();
      }
      const bool held = leases_->heartbeat(peer.client_id, consoleLabel(peer), backend_.now());
      out.set_ok(true);
      out.set_lease_held(held);
      if (!held) out.set_error("motion lease held by '" + leases_->holder().value_or("?") + "'");
      reply(peer, out);
      return;
    }
    case RemoteRequest::kParameter: {
      const Status status =
          backend_.setParameter(request.parameter().key(), request.parameter().value());
      out.set_ok(status.isOk());
      if (!status.isOk()) out.set_error(status.toString());
      out.set_lease_held(leases_->holds(peer.client_id, backend_.now()));
      reply(peer, out);
      return;
    }
    case RemoteRequest::kCommand:
      handleCommand(peer, request);
      return;
    case RemoteRequest::kDescribe:
      describe(out.mutable_description());
      out.set_ok(true);
      out.set_lease_held(leases_->holds(peer.client_id, backend_.now()));
      reply(peer, out);
      return;
    case RemoteRequest::BODY_NOT_SET:
      break;
  }
  replyError(peer, request.correlation_id(),
             "unknown request: expected a command, heartbeat, parameter or describe body",
             &unknown_request_);
}

void RemoteServer::describe(BackendDescription* out) const {
  const SourceInfo info = backend_.sourceInfo();
  out->set_source_kind(info.kind);
  out->set_source_description(info.description);
  out->set_behavior(info.behavior);
  out->set_now_ns(backend_.now().ns());
  out->set_tick_ns(backend_.tick().ns());
  out->set_config_yaml(backend_.config().toYaml());
  out->set_seed(backend_.seed());
}

void RemoteServer::handleCommand(const Peer& peer, const RemoteRequest& request) {
  const auto kind = request.command().kind();
  if (!Command_Kind_IsValid(kind) || kind == Command_Kind_KIND_UNSPECIFIED) {
    replyError(peer, request.correlation_id(),
               "command kind " + std::to_string(static_cast<int>(kind)) + " is not a command",
               &unknown_request_);
    return;
  }
  const std::string label = consoleLabel(peer);
  const Stamp now = backend_.now();
  if (isMotionCommand(kind) && !leases_->holds(peer.client_id, now)) {
    const std::string reason =
        "command " + msg::commandKindName(kind) + " from console '" + label +
        "' refused: motion needs the motion lease (now " +
        (leases_->holder() ? "held by '" + *leases_->holder() + "'" : std::string("free")) +
        "); send heartbeats to take it";
    msg::Event event;
    event.header.stamp = now;
    event.kind = "command_refused";
    event.detail = reason;
    event.source = label;
    backend_.bus().publish(topics::kEvents, std::move(event));
    moduleLogger("transport")->warn("{}", reason);
    replyError(peer, request.correlation_id(), reason, &commands_refused_);
    return;
  }
  const std::uint64_t id =
      backend_.sendCommand(kind, Command_Source_REMOTE, label, request.command().argument());
  pending_[id] = Pending{
      peer, request.correlation_id(),
      std::chrono::steady_clock::now() + std::chrono::nanoseconds(options_.reply_timeout.ns())};
}

void RemoteServer::completeReplies() {
  std::vector<msg::CommandReply> replies;
  {
    std::lock_guard<std::mutex> lock(inbox_->mutex);
    replies.swap(inbox_->replies);
  }
  for (const msg::CommandReply& command_reply : replies) {
    const auto it = pending_.find(command_reply.command_id);
    if (it == pending_.end()) continue;  // another issuer's command
    RemoteReply out;
    out.set_correlation_id(it->second.correlation_id);
    out.set_ok(true);
    CommandReply* carried = out.mutable_command_reply();
    carried->set_command_id(command_reply.command_id);
    carried->set_accepted(command_reply.accepted);
    carried->set_reason(command_reply.reason);
    carried->set_state_after(command_reply.state_after);
    out.set_lease_held(leases_->holds(it->second.peer.client_id, backend_.now()));
    reply(it->second.peer, out);
    pending_.erase(it);
  }
  const auto now = std::chrono::steady_clock::now();
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.deadline > now) {
      ++it;
      continue;
    }
    replyError(it->second.peer, it->second.correlation_id,
               "command " + std::to_string(it->first) +
                   " was queued but the backend did not "
                   "answer in time (is it paused?)",
               &reply_timeouts_);
    it = pending_.erase(it);
  }
}

void RemoteServer::replyError(const Peer& peer, std::uint64_t correlation_id,
                              const std::string& error, std::atomic<std::uint64_t>* counter) {
  if (counter != nullptr) ++*counter;
  RemoteReply out;
  out.set_correlation_id(correlation_id);
  out.set_ok(false);
  out.set_error(error);
  out.set_lease_held(leases_->holds(peer.client_id, backend_.now()));
  reply(peer, out);
}

void RemoteServer::reply(const Peer& peer, const RemoteReply& reply) {
  Envelope envelope;
  envelope.set_schema_version(kSchemaVersion);
  envelope.set_topic(kReplyTopic);
  envelope.set_schema_name(RemoteReply::descriptor()->full_name());
  envelope.set_stamp_ns(backend_.now().ns());
  envelope.set_sequence(++reply_sequence_);
  envelope.set_payload(reply.SerializeAsString());
  const std::string bytes = envelope.SerializeAsString();
  // Never block the request thread on a slow or vanished peer.
  if (router_.send(zmq::buffer(peer.routing_id),
                   zmq::send_flags::sndmore | zmq::send_flags::dontwait) &&
      router_.send(zmq::buffer(bytes), zmq::send_flags::dontwait)) {
    ++replies_sent_;
  }
}

}  // namespace attendant::io
