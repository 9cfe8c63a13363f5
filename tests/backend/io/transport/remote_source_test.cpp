// The console's mirror of a remote backend: a real RemoteServer over the
// deterministic test source on loopback, a local Backend over RemoteSource.
#include "backend/io/transport/remote_source.h"

#include <gtest/gtest.h>

#include <thread>

#include "tests/backend/io/transport/transport_harness.h"
#include "tests/support/test_paths.h"

namespace attendant::io {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

std::string makeKeys(const std::string& name) {
  const std::string dir = attendant::testing::scratchDir(name) + "/keys";
  EXPECT_TRUE(generateKeyDirectory(dir).isOk());
  return dir;
}

RemoteSourceOptions fastOptions() {
  RemoteSourceOptions options = RemoteSourceOptions::fromConfig(Config(), "desk");
  options.link_timeout = Duration::seconds(0.5);
  return options;
}

// Polls `done` every 5 ms for up to `limit`; the limits are generous bounds
// for a loaded machine, not timing assertions.
template <typename Predicate>
bool eventually(Predicate done, milliseconds limit = milliseconds(10000)) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(milliseconds(5));
  }
  return done();
}

// A robot backend serving on loopback with keys, running in real time, and
// the console's mirror of it.
struct Link {
  std::string keys;
  testing::Harness robot;
  std::unique_ptr<Backend> mirror;
  RemoteSource* source = nullptr;

  static Link open(const std::string& name) {
    Link link;
    link.keys = makeKeys(name);
    auto harness = testing::Harness::create(link.keys);
    EXPECT_TRUE(harness.isOk()) << harness.status().toString();
    link.robot = std::move(harness.value());
    link.robot.backend->start(1.0);
    auto client_keys = ClientKeys::loadDirectory(link.keys);
    EXPECT_TRUE(client_keys.isOk());
    auto remote = RemoteSource::open(link.robot.endpoint, client_keys.value(), fastOptions());
    EXPECT_TRUE(remote.isOk()) << remote.status().toString();
    link.source = remote.value().get();
    auto config = remote.value()->remoteConfig();
    EXPECT_TRUE(config.isOk()) << config.status().toString();
    auto mirror = Backend::createWithSource(std::move(remote.value()), config.value(), 1);
    EXPECT_TRUE(mirror.isOk()) << mirror.status().toString();
    link.mirror = std::move(mirror.value());
    link.mirror->start(1.0);
    return link;
  }
  ~Link() {
    if (mirror) mirror->stop();
    if (robot.backend) robot.backend->stop();
  }
  Link() = default;
  Link(Link&&) = default;
};

TEST(RemoteSource, MirrorsTheRobotsTelemetryOnTheLocalBus) {
  Link link = Link::open("RemoteSourceTelemetry");
  ASSERT_NE(link.source, nullptr);
  EXPECT_EQ(link.source->description().source_kind(), "test");
  EXPECT_EQ(link.mirror->sourceInfo().kind, "remote");
  EXPECT_NE(link.mirror->sourceInfo().description.find(link.robot.endpoint.telemetryUri()),
            std::string::npos);

  std::mutex mutex;
  std::vector<Stamp> mirrored;
  auto sub = link.mirror->subscribe(topics::kImu, [&](const std::shared_ptr<const msg::Imu>& m) {
    std::lock_guard<std::mutex> lock(mutex);
    mirrored.push_back(m->header.stamp);
  });
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return mirrored.size() >= 20;
  }));
  std::lock_guard<std::mutex> lock(mutex);
  // In order, 10 ms apart as the robot's source publishes them (none dropped
  // on an idle loopback), and the mirror's clock follows the robot's.
  for (std::size_t i = 1; i < mirrored.size(); ++i) {
    EXPECT_EQ((mirrored[i] - mirrored[i - 1]).ns(), 10000000) << i;
  }
  EXPECT_GE(link.mirror->now(), mirrored.back());
  EXPECT_GE(link.source->stats().received, 20u);
  EXPECT_TRUE(link.source->stats().link_up);
}

TEST(RemoteSource, ForwardsCommandsAndAnswersWithTheLocalId) {
  Link link = Link::open("RemoteSourceCommands");
  std::mutex mutex;
  std::vector<msg::Command> robot_commands;
  std::vector<msg::CommandReply> local_replies;
  auto on_robot = link.robot.backend->subscribe(topics::kCommand,
                                                [&](const std::shared_ptr<const msg::Command>& c) {
                                                  std::lock_guard<std::mutex> lock(mutex);
                                                  robot_commands.push_back(*c);
                                                });
  auto on_mirror = link.mirror->subscribe(topics::kCommandReply,
                                          [&](const std::shared_ptr<const msg::CommandReply>& r) {
                                            std::lock_guard<std::mutex> lock(mutex);
                                            local_replies.push_back(*r);
                                          });
  // The motion lease is taken by the link's heartbeats.
  ASSERT_TRUE(eventually([&] { return link.source->stats().lease_held; }));
  const std::uint64_t id =
      link.mirror->sendCommand(Command_Kind_GO_FORWARD, Command_Source_OPERATOR, "operator");
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !local_replies.empty();
  }));
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(local_replies.size(), 1u);
  EXPECT_EQ(local_replies[0].command_id, id);
  // The test source drives no robot; the robot's pipeline says so, and that
  // answer (not a local one) comes back.
  EXPECT_FALSE(local_replies[0].accepted);
  EXPECT_NE(local_replies[0].reason.find("the source 'test' drives no robot"), std::string::npos)
      << local_replies[0].reason;
  ASSERT_EQ(robot_commands.size(), 1u);
  EXPECT_EQ(robot_commands[0].kind, Command_Kind_GO_FORWARD);
  EXPECT_EQ(robot_commands[0].source, Command_Source_REMOTE);
  EXPECT_EQ(robot_commands[0].issuer.rfind("desk@", 0), 0u) << robot_commands[0].issuer;
}

TEST(RemoteSource, ParameterChangesAreAppliedOnTheRobot) {
  Link link = Link::open("RemoteSourceParameters");
  EXPECT_DOUBLE_EQ(link.mirror->config().getDouble("attitude.threshold"),
                   link.robot.backend->config().getDouble("attitude.threshold"));
  ASSERT_TRUE(link.mirror->setParameter("attitude.threshold", "3.25").isOk());
  EXPECT_DOUBLE_EQ(link.robot.backend->config().getDouble("attitude.threshold"), 3.25);
  EXPECT_DOUBLE_EQ(link.mirror->config().getDouble("attitude.threshold"), 3.25);
  // Checked here against the same schema before anything is sent.
  const Status bad = link.mirror->setParameter("attitude.threshold", "-4");
  EXPECT_FALSE(bad.isOk());
  EXPECT_DOUBLE_EQ(link.robot.backend->config().getDouble("attitude.threshold"), 3.25);
}

TEST(RemoteSource, LostLinkIsAnnouncedCommandsRefusedAndRestored) {
  Link link = Link::open("RemoteSourceLinkLoss");
  std::mutex mutex;
  std::vector<std::string> link_events;
  std::vector<msg::CommandReply> replies;
  auto on_event =
      link.mirror->subscribe(topics::kEvents, [&](const std::shared_ptr<const msg::Event>& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (e->kind.rfind("connection_", 0) == 0) link_events.push_back(e->kind);
      });
  auto on_reply = link.mirror->subscribe(topics::kCommandReply,
                                         [&](const std::shared_ptr<const msg::CommandReply>& r) {
                                           std::lock_guard<std::mutex> lock(mutex);
                                           replies.push_back(*r);
                                         });
  ASSERT_TRUE(eventually([&] { return link.source->stats().received > 0; }));
  link.robot.backend->stop();  // the robot goes silent
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !link_events.empty();
  }));
  const std::uint64_t id =
      link.mirror->sendCommand(Command_Kind_GO_FORWARD, Command_Source_OPERATOR, "operator");
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !replies.empty();
  }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(replies[0].command_id, id);
    EXPECT_FALSE(replies[0].accepted);
    EXPECT_NE(replies[0].reason.find("link"), std::string::npos) << replies[0].reason;
  }
  const Status parameter = link.mirror->setParameter("attitude.threshold", "3.0");
  EXPECT_EQ(parameter.code(), StatusCode::kUnavailable) << parameter.toString();

  link.robot.backend->start(1.0);
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return link_events.size() >= 2;
  }));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(link_events, (std::vector<std::string>{"connection_lost", "connection_restored"}));
}

TEST(RemoteSource, ALateConsoleLearnsTheCurrentBehaviourState) {
  const std::string keys = makeKeys("RemoteSourceLatched");
  auto harness = testing::Harness::create(keys);
  ASSERT_TRUE(harness.isOk()) << harness.status().toString();
  Backend& robot = *harness.value().backend;
  // Published once, long before any console connects (states are sent on change).
  msg::BehaviorState state;
  state.behavior = "escort";
  state.state = "waiting_for_instruction";
  robot.bus().publish(topics::kBehaviorState, state);
  robot.start(1.0);
  auto client_keys = ClientKeys::loadDirectory(keys);
  ASSERT_TRUE(client_keys.isOk());
  auto remote = RemoteSource::open(harness.value().endpoint, client_keys.value(), fastOptions());
  ASSERT_TRUE(remote.isOk()) << remote.status().toString();
  auto mirror = Backend::createWithSource(std::move(remote.value()), Config(), 1);
  ASSERT_TRUE(mirror.isOk());
  std::mutex mutex;
  std::string seen;
  auto sub = mirror.value()->subscribe(topics::kBehaviorState,
                                       [&](const std::shared_ptr<const msg::BehaviorState>& s) {
                                         std::lock_guard<std::mutex> lock(mutex);
                                         seen = s->state;
                                       });
  mirror.value()->start(1.0);
  EXPECT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return seen == "waiting_for_instruction";
  }));
  mirror.value()->stop();
  robot.stop();
}

TEST(RemoteSource, AConsoleWithAnUnknownKeyCannotConnect) {
  const std::string keys = makeKeys("RemoteSourceStranger");
  auto harness = testing::Harness::create(keys);
  ASSERT_TRUE(harness.isOk()) << harness.status().toString();
  harness.value().backend->start(1.0);
  auto server_public = CurveCertificate::load(KeyDirectoryLayout::serverPublic(keys));
  auto stranger = CurveCertificate::generate("stranger");
  ASSERT_TRUE(server_public.isOk() && stranger.isOk());
  RemoteSourceOptions options = fastOptions();
  options.connect_timeout = Duration::seconds(0.5);
  auto remote =
      RemoteSource::open(harness.value().endpoint,
                         ClientKeys{stranger.value(), server_public.value().public_key}, options);
  harness.value().backend->stop();
  ASSERT_FALSE(remote.isOk());
  EXPECT_EQ(remote.status().code(), StatusCode::kUnavailable);
  EXPECT_NE(remote.status().message().find(harness.value().endpoint.telemetryUri()),
            std::string::npos);
  EXPECT_NE(remote.status().message().find("authorized_clients"), std::string::npos);
  EXPECT_GE(harness.value().server->stats().auth_refused, 1u);
}

}  // namespace
}  // namespace attendant::io
