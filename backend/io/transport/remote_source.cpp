#include "backend/io/transport/remote_source.h"

#include <future>
#include <sstream>

#include "backend/core/logging.h"
#include "backend/runtime/bus.h"

namespace attendant::io {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::chrono::milliseconds toMilliseconds(Duration d) {
  return std::chrono::milliseconds(d.ns() / 1000000);
}

SteadyClock::duration toSteady(Duration d) { return std::chrono::nanoseconds(d.ns()); }

// Telemetry messages taken from the socket per link-loop turn, so requests
// and heartbeats are not starved by a burst.
constexpr int kTelemetryBurst = 200;
// A mirrored backend that does not say its step is stepped at 100 Hz.
constexpr std::int64_t kDefaultTickNs = 10000000;

RemoteReply errorReply(const std::string& error) {
  RemoteReply reply;
  reply.set_ok(false);
  reply.set_error(error);
  return reply;
}

}  // namespace

RemoteSourceOptions RemoteSourceOptions::fromConfig(const Config& config,
                                                    std::string console_name) {
  RemoteSourceOptions options;
  options.console_name = std::move(console_name);
  options.heartbeat_period = Duration::seconds(config.getDouble("transport.heartbeat_period"));
  options.link_timeout = Duration::seconds(config.getDouble("transport.link_timeout"));
  options.connect_timeout = Duration::seconds(config.getDouble("transport.connect_timeout"));
  // The robot answers a command within its reply_timeout; the margin covers the network.
  options.reply_timeout = Duration::seconds(config.getDouble("transport.reply_timeout") + 0.5);
  return options;
}

Result<std::unique_ptr<RemoteSource>> RemoteSource::open(const Endpoint& endpoint,
                                                         std::optional<ClientKeys> keys,
                                                         RemoteSourceOptions options) {
  const bool encrypted = keys.has_value();
  auto client = RemoteClient::connect(endpoint, std::move(keys));
  if (!client.isOk()) return client.status();
  client.value()->subscribe("");
  RemoteRequest describe;
  describe.mutable_describe();
  auto answer = client.value()->request(describe, toMilliseconds(options.connect_timeout));
  if (!answer.isOk()) {
    std::ostringstream why;
    why << "no answer from a backend at " << endpoint.telemetryUri() << " within "
        << options.connect_timeout.toSeconds() << " s: is `attendant-backend --listen` running "
        << "there";
    why << (encrypted ? ", and is this console's public key in its authorized_clients folder?"
                      : ", and does it run without --keys (this console has none)?");
    return Status(StatusCode::kUnavailable, why.str());
  }
  if (!answer.value().ok() || !answer.value().has_description()) {
    return Status(StatusCode::kUnavailable,
                  "the backend at " + endpoint.telemetryUri() +
                      " did not describe itself: " + answer.value().error());
  }
  std::unique_ptr<RemoteSource> source(
      new RemoteSource(endpoint, std::move(client.value()), std::move(options)));
  source->description_ = answer.value().description();
  const std::int64_t tick_ns = source->description_.tick_ns();
  source->tick_ = Duration::nanoseconds(tick_ns > 0 ? tick_ns : kDefaultTickNs);
  source->clock_.advanceTo(
      Stamp::fromNanoseconds(std::max<std::int64_t>(0, source->description_.now_ns())));
  source->link_ = std::thread([raw = source.get()] { raw->runLink(); });
  return source;
}

RemoteSource::RemoteSource(Endpoint endpoint, std::unique_ptr<RemoteClient> client,
                           RemoteSourceOptions options)
    : endpoint_(std::move(endpoint)),
      options_(std::move(options)),
      client_(std::move(client)),
      next_heartbeat_(SteadyClock::now()),
      last_telemetry_(SteadyClock::now()) {}

RemoteSource::~RemoteSource() {
  stopping_ = true;
  arrived_.notify_all();
  if (link_.joinable()) link_.join();
}

Result<Config> RemoteSource::remoteConfig() const {
  Config config;
  Status status =
      config.loadText(description_.config_yaml(), "the backend at " + endpoint_.telemetryUri());
  if (!status.isOk()) return status;
  return config;
}

RemoteLinkStats RemoteSource::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  RemoteLinkStats stats = stats_;
  stats.link_up = linkUp();
  return stats;
}

SourceInfo RemoteSource::info() const {
  SourceInfo info;
  info.kind = "remote";
  info.description = endpoint_.telemetryUri() + " (" + description_.source_kind() + ": " +
                     description_.source_description() + ")";
  // The behaviour runs on the robot; here nothing but the views.
  info.behavior = "none";
  return info;
}

Status RemoteSource::connect(Bus& /*bus*/, CommandQueue& /*commands*/) { return Status::ok(); }

bool RemoteSource::linkUp() const {
  return SteadyClock::now() - last_telemetry_ < toSteady(options_.link_timeout);
}

bool RemoteSource::step(Bus& bus) {
  std::deque<TelemetryMessage> telemetry;
  std::vector<msg::CommandReply> replies;
  bool up = false;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    arrived_.wait_for(lock, toSteady(tick_),
                      [this] { return !inbox_.empty() || !replies_.empty() || stopping_.load(); });
    telemetry.swap(inbox_);
    replies.swap(replies_);
    up = linkUp();
  }
  if (stopping_) return false;
  for (TelemetryMessage& message : telemetry) {
    const Stamp stamp = Stamp::fromNanoseconds(message.envelope.stamp_ns());
    if (stamp > clock_.now()) clock_.advanceTo(stamp);
    bus.publishErased(*message.info, std::move(message.message));
  }
  for (msg::CommandReply& reply : replies) bus.publish(topics::kCommandReply, std::move(reply));
  if (up != reported_link_up_) publishLinkChange(bus, up);
  return true;
}

void RemoteSource::publishLinkChange(Bus& bus, bool up) {
  reported_link_up_ = up;
  msg::Event event;
  event.header.stamp = clock_.now();
  event.kind = up ? "connection_restored" : "connection_lost";
  std::ostringstream detail;
  if (up) {
    detail << "telemetry from " << endpoint_.telemetryUri() << " again";
  } else {
    detail << "no telemetry from " << endpoint_.telemetryUri() << " for "
           << options_.link_timeout.toSeconds() << " s: views frozen, commands disabled";
  }
  event.detail = detail.str();
  event.source = "console";
  moduleLogger("transport")->warn("{}", event.detail);
  bus.publish(topics::kEvents, std::move(event));
}

std::optional<std::uint64_t> RemoteSource::forwardCommand(const msg::Command& command) {
  std::uint64_t id = 0;
  bool up = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_command_id_++;
    up = linkUp();
  }
  // An emergency stop goes out whatever the link looks like: it may get through.
  if (!up && command.kind != Command_Kind_EMERGENCY_STOP) {
    std::lock_guard<std::mutex> lock(mutex_);
    replies_.push_back(msg::CommandReply{
        id, false,
        "not sent: the link to " + endpoint_.telemetryUri() + " is down (no telemetry for " +
            std::to_string(options_.link_timeout.toSeconds()) + " s)",
        ""});
    arrived_.notify_all();
    return id;
  }
  RemoteRequest request;
  request.mutable_command()->set_kind(command.kind);
  request.mutable_command()->set_source(Command_Source_REMOTE);
  request.mutable_command()->set_issuer(command.issuer);
  request.mutable_command()->set_argument(command.argument);
  enqueue(std::move(request), [this, id](const RemoteReply& reply) {
    msg::CommandReply answer;
    answer.command_id = id;
    answer.accepted = reply.ok() && reply.command_reply().accepted();
    answer.reason = reply.ok() ? reply.command_reply().reason() : reply.error();
    answer.state_after = reply.command_reply().state_after();
    std::lock_guard<std::mutex> lock(mutex_);
    replies_.push_back(std::move(answer));
    arrived_.notify_all();
  });
  return id;
}

std::optional<Status> RemoteSource::forwardParameter(const std::string& key,
                                                     const std::string& value_text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!linkUp()) {
      return Status(StatusCode::kUnavailable, "parameter '" + key + "' not sent: the link to " +
                                                  endpoint_.telemetryUri() + " is down");
    }
  }
  RemoteRequest request;
  request.mutable_parameter()->set_key(key);
  request.mutable_parameter()->set_value(value_text);
  auto promise = std::make_shared<std::promise<RemoteReply>>();
  std::future<RemoteReply> answer = promise->get_future();
  enqueue(std::move(request), [promise](const RemoteReply& reply) { promise->set_value(reply); });
  // The handler always runs: with the reply, or with a timeout error.
  const RemoteReply reply = answer.get();
  if (reply.ok()) return Status::ok();
  return Status(StatusCode::kFailedPrecondition, "the backend at " + endpoint_.telemetryUri() +
                                                     " refused '" + key + "': " + reply.error());
}

void RemoteSource::enqueue(RemoteRequest request, ReplyHandler on_reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) {
    on_reply(errorReply("the console is closing"));
    return;
  }
  outbox_.push_back(Outgoing{std::move(request), std::move(on_reply)});
}

void RemoteSource::runLink() {
  while (!stopping_) {
    sendQueued();
    const auto now = SteadyClock::now();
    sendHeartbeatIfDue(now);
    readReplies();
    expireRequests(now);
    readTelemetry();
  }
  // Nobody will answer now: release whoever waits.
  std::deque<Outgoing> left;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    left.swap(outbox_);
  }
  for (Outgoing& outgoing : left) outgoing.on_reply(errorReply("the console is closing"));
  for (auto& entry : pending_) entry.second.on_reply(errorReply("the console is closing"));
  pending_.clear();
}

void RemoteSource::sendQueued() {
  std::deque<Outgoing> queued;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queued.swap(outbox_);
  }
  for (Outgoing& outgoing : queued) {
    auto correlation = client_->send(std::move(outgoing.request));
    if (!correlation.isOk()) {
      outgoing.on_reply(errorReply(correlation.status().message()));
      continue;
    }
    pending_[correlation.value()] = Pending{std::move(outgoing.on_reply),
                                            SteadyClock::now() + toSteady(options_.reply_timeout)};
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.requests;
  }
}

void RemoteSource::sendHeartbeatIfDue(SteadyClock::time_point now) {
  if (now < next_heartbeat_) return;
  next_heartbeat_ = now + toSteady(options_.heartbeat_period);
  RemoteRequest request;
  request.mutable_heartbeat()->set_console(options_.console_name);
  auto correlation = client_->send(std::move(request));
  if (!correlation.isOk()) return;  // the link being down shows in the telemetry
  // The lease is held only while heartbeats are answered in time; a late
  // answer after a timeout is dropped with its handler.
  pending_[correlation.value()] = Pending{[this](const RemoteReply& reply) {
                                            std::lock_guard<std::mutex> lock(mutex_);
                                            stats_.lease_held = reply.ok() && reply.lease_held();
                                          },
                                          now + toSteady(options_.heartbeat_period * 3)};
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.requests;
}

void RemoteSource::readReplies() {
  while (auto reply = client_->pollReply(std::chrono::milliseconds(0))) {
    const auto it = pending_.find(reply->correlation_id());
    if (it == pending_.end()) continue;  // answered after its timeout, or unreadable
    it->second.on_reply(*reply);
    pending_.erase(it);
  }
}

void RemoteSource::expireRequests(SteadyClock::time_point now) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.deadline > now) {
      ++it;
      continue;
    }
    it->second.on_reply(errorReply("no reply from " + endpoint_.telemetryUri() + " in time"));
    it = pending_.erase(it);
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.request_timeouts;
  }
}

void RemoteSource::readTelemetry() {
  // The wait bounds how late a queued request leaves: 5 ms.
  auto message = client_->receive(std::chrono::milliseconds(5));
  for (int taken = 0; message && taken < kTelemetryBurst; ++taken) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last_telemetry_ = SteadyClock::now();
      // The robot's replies carry its own command ids; this console's answers
      // come back on the request socket instead (forwardCommand).
      if (message->info == nullptr || !message->message) {
        ++stats_.unknown_topics;
      } else if (message->envelope.topic() != topics::kCommandReply.name) {
        if (inbox_.size() >= options_.inbox_capacity) {
          inbox_.pop_front();
          ++stats_.inbox_dropped;
        }
        inbox_.push_back(std::move(*message));
        ++stats_.received;
      }
    }
    arrived_.notify_all();
    message = client_->receive(std::chrono::milliseconds(0));
  }
}

}  // namespace attendant::io
