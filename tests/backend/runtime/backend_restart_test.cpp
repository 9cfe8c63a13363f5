// Backend::restart: a fresh simulated run on the same bus, refused where it
// cannot work, and harmless when the scenario does not load.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"
#include "tests/support/test_source.h"

namespace attendant {
namespace {

std::string scenario(const std::string& name) {
  return testing::sourceDir() + "/sessions/scenarios/" + name;
}

std::unique_ptr<Backend> simulated(const std::string& name) {
  BackendOptions options;
  options.scenario_path = scenario(name);
  auto created = Backend::create(std::move(options));
  EXPECT_TRUE(created.isOk()) << created.status().toString();
  return created.isOk() ? std::move(created.value()) : nullptr;
}

// The IMU pitch over the first simulated second: a digest of the run.
std::vector<double> firstSecondOfImu(Backend& backend) {
  std::vector<double> pitch;
  auto subscription = backend.subscribe(
      topics::kImu, [&](const std::shared_ptr<const msg::Imu>& m) { pitch.push_back(m->pitch); });
  backend.runUntil(backend.now() + Duration::seconds(1.0));
  return pitch;
}

TEST(BackendRestartTest, StartsAgainFromZeroAndKeepsSubscriptions) {
  auto backend = simulated("wheelchair_gestures.yaml");
  ASSERT_NE(backend, nullptr);
  int states = 0;
  auto subscription = backend->subscribe(
      topics::kBehaviorState, [&](const std::shared_ptr<const msg::BehaviorState>&) { ++states; });
  const std::vector<double> first = firstSecondOfImu(*backend);
  ASSERT_FALSE(first.empty());
  const std::uint64_t scenario_seed = backend->seed();

  ASSERT_TRUE(backend->restart("", std::nullopt).isOk());
  EXPECT_EQ(backend->now().ns(), 0);
  EXPECT_EQ(backend->seed(), scenario_seed);
  EXPECT_EQ(backend->scenarioPath(), scenario("wheelchair_gestures.yaml"));
  states = 0;
  // Same scenario, same seed: the same run, bit for bit.
  EXPECT_EQ(firstSecondOfImu(*backend), first);
  EXPECT_GT(states, 0) << "a subscription made before the restart hears the new run";

  // A slow subscriber's drops are counted per run, not summed over runs.
  auto slow = backend->bus().mailbox(topics::kImu, 1, "slow test reader");
  backend->runUntil(backend->now() + Duration::seconds(0.2));
  const auto imuDrops = [&] {
    for (const auto& d : backend->drops()) {
      if (d.topic == topics::kImu.name) return d.dropped;
    }
    return std::uint64_t{0};
  };
  EXPECT_GT(imuDrops(), 0u);

  ASSERT_TRUE(backend->restart("", scenario_seed + 1).isOk());
  EXPECT_EQ(imuDrops(), 0u);
  EXPECT_EQ(backend->seed(), scenario_seed + 1);
  EXPECT_NE(firstSecondOfImu(*backend), first) << "another seed, other noise";
}

TEST(BackendRestartTest, AScenarioThatFailsToLoadLeavesTheRunAsItWas) {
  auto backend = simulated("wheelchair_gestures.yaml");
  ASSERT_NE(backend, nullptr);
  backend->runUntil(Stamp::fromSeconds(0.5));
  const Stamp before = backend->now();
  const std::string broken = ::testing::TempDir() + "/broken_scenario.yaml";
  std::ofstream(broken) << "name: broken\nseed: [not, a, number]\n";

  const Status failed = backend->restart(broken, std::nullopt);
  ASSERT_FALSE(failed.isOk());
  EXPECT_NE(failed.message().find("broken_scenario.yaml"), std::string::npos) << failed.message();
  const Status missing = backend->restart("/nonexistent/scenario.yaml", std::nullopt);
  EXPECT_EQ(missing.code(), StatusCode::kNotFound);

  EXPECT_EQ(backend->now(), before);
  EXPECT_EQ(backend->scenarioPath(), scenario("wheelchair_gestures.yaml"));
  EXPECT_TRUE(backend->step()) << "the old run goes on";
  std::remove(broken.c_str());
}

TEST(BackendRestartTest, SwitchesToAScenarioOfTheOtherBehaviour) {
  auto backend = simulated("wheelchair_gestures.yaml");
  ASSERT_NE(backend, nullptr);
  ASSERT_EQ(backend->sourceInfo().behavior, "escort");
  ASSERT_TRUE(backend->restart(scenario("follow_short.yaml"), 5).isOk());
  EXPECT_EQ(backend->sourceInfo().behavior, "following");
  std::string behavior;
  auto subscription = backend->subscribe(
      topics::kBehaviorState,
      [&](const std::shared_ptr<const msg::BehaviorState>& s) { behavior = s->behavior; });
  backend->runUntil(Stamp::fromSeconds(0.5));
  EXPECT_EQ(behavior, "following");
}

TEST(BackendRestartTest, IsRefusedWhileRunningAndForOtherSources) {
  auto backend = simulated("wheelchair_gestures.yaml");
  ASSERT_NE(backend, nullptr);
  backend->start(1.0);
  EXPECT_EQ(backend->restart("", std::nullopt).code(), StatusCode::kFailedPrecondition);
  backend->stop();
  EXPECT_TRUE(backend->restart("", std::nullopt).isOk());

  auto other = Backend::createWithSource(std::make_unique<testing::TestSource>(3, 10), Config(), 3);
  ASSERT_TRUE(other.isOk());
  const Status refused = other.value()->restart(scenario("wheelchair_gestures.yaml"), 1);
  EXPECT_EQ(refused.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.message().find("simulat"), std::string::npos) << refused.message();
}

}  // namespace
}  // namespace attendant
