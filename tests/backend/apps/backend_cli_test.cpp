// Runs the real attendant-backend executable and checks exit codes,
// messages and the summary document.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

using Outcome = testing::CommandOutcome;

Outcome runBackend(const std::string& arguments) {
  return testing::runCommand(ATTENDANT_BACKEND_BIN, arguments);
}

std::string scenario(const std::string& name) {
  return testing::sourceDir() + "/sessions/scenarios/" + name + ".yaml";
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

TEST(BackendCliTest, HelpAndVersionExitZero) {
  const Outcome help = runBackend("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--scenario"), std::string::npos);
  EXPECT_NE(help.output.find("--summary-json"), std::string::npos);
  const Outcome version = runBackend("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("message schema"), std::string::npos);
}

TEST(BackendCliTest, UsageAndInputErrorsExitTwoWithAMessage) {
  struct Case {
    std::string arguments;
    std::string expected;
  };
  const std::string lobby = scenario("follow_lobby");
  const std::string dir = testing::scratchDir("BackendCliTest_Errors");
  std::ofstream(dir + "/bad_config.yaml") << "runtime:\n  tick: 5\n";
  std::ofstream(dir + "/bad_scenario.yaml") << "name: x\nrobot: {type: boat, pose: [0, 0, 0]}\n";
  const std::vector<Case> cases = {
      {"--scenario " + lobby + " --frobnicate", "frobnicate"},
      {"", "--scenario or --session is required"},
      {"--session /nonexistent.mcap", "nonexistent.mcap"},
      {"--session " + lobby, "session '" + lobby + "'"},
      {"--scenario " + lobby + " --replay rerun", "--replay requires --session"},
      {"--scenario " + lobby + " --session " + lobby, "excludes"},
      {"--scenario " + lobby + " --record /nonexistent/dir/x.mcap", "--record"},
      {"--scenario /nonexistent.yaml", "nonexistent.yaml"},
      {"--scenario " + lobby + " --rate fast", "allowed: max"},
      {"--scenario " + lobby + " --rate 0", "allowed: max"},
      {"--scenario " + lobby + " --set runtime.tick=9", "[0.001, 0.1]"},
      {"--scenario " + lobby + " --set no.such.key=1", "unknown key 'no.such.key'"},
      {"--scenario " + lobby + " --set runtime.tick", "expected key=value"},
      {"--scenario " + lobby + " --config " + dir + "/bad_config.yaml", "bad_config.yaml:2"},
      {"--scenario " + dir + "/bad_scenario.yaml", "bad_scenario.yaml:2"},
      {"--scenario " + lobby + " --duration -1", "--duration"},
      {"--scenario " + lobby + " --seed minus", "--seed"},
  };
  for (const auto& c : cases) {
    const Outcome outcome = runBackend(c.arguments);
    EXPECT_EQ(outcome.exit_code, 2) << c.arguments << "\n" << outcome.output;
    EXPECT_NE(outcome.output.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' for: " << c.arguments << "\n"
        << outcome.output;
  }
}

TEST(BackendCliTest, ShortHeadlessRunWritesTheSummary) {
  const std::string dir = testing::scratchDir("BackendCliTest_Summary");
  const std::string path = dir + "/summary.json";
  const Outcome outcome = runBackend("--scenario " + scenario("follow_lobby") +
                                     " --duration 3 --seed 9 --summary-json " + path);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const nlohmann::json summary = readJson(path);
  for (const char* key :
       {"scenario", "seed", "sim_time_s", "wall_time_s", "events", "metrics", "final_state"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["seed"], 9);
  EXPECT_NEAR(summary["sim_time_s"].get<double>(), 3.0, 1e-6);
  // The scenario issues FOLLOW_ME at 2 s; the command and its answer are events.
  bool follow_me_commanded = false;
  for (const auto& event : summary["events"]) {
    follow_me_commanded = follow_me_commanded ||
                          (event["kind"] == "command" && event["detail"].get<std::string>().find(
                                                             "FOLLOW_ME") != std::string::npos);
  }
  EXPECT_TRUE(follow_me_commanded) << summary["events"].dump(1);
  static const std::vector<std::string> kUnits = {"_m",    "_s",     "_ms", "_deg",
                                                  "_frac", "_count", "_hz"};
  for (const auto& [key, value] : summary["metrics"].items()) {
    const bool has_unit = std::any_of(kUnits.begin(), kUnits.end(), [&](const std::string& unit) {
      return key.size() > unit.size() &&
             key.compare(key.size() - unit.size(), unit.size(), unit) == 0;
    });
    EXPECT_TRUE(has_unit) << "metric without a unit suffix: " << key;
  }
}

TEST(BackendCliTest, SameSeedSameEvents) {
  const std::string dir = testing::scratchDir("BackendCliTest_Determinism");
  const std::string args =
      "--scenario " + scenario("follow_lobby") + " --duration 4 --summary-json ";
  ASSERT_EQ(runBackend(args + dir + "/a.json").exit_code, 0);
  ASSERT_EQ(runBackend(args + dir + "/b.json").exit_code, 0);
  EXPECT_EQ(readJson(dir + "/a.json")["events"], readJson(dir + "/b.json")["events"]);
}

// --record, then the recording replayed in both modes: a re-run with the
// recorded config makes the same events as the recorded run.
TEST(BackendCliTest, RecordThenReplayViewAndRerun) {
  const std::string dir = testing::scratchDir("BackendCliTest_Record");
  const std::string session = dir + "/run.mcap";
  const Outcome recorded =
      runBackend("--scenario " + scenario("follow_lobby") + " --duration 3 --record " + session +
                 " --summary-json " + dir + "/live.json");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  const Outcome viewed =
      runBackend("--session " + session + " --summary-json " + dir + "/view.json");
  ASSERT_EQ(viewed.exit_code, 0) << viewed.output;
  const Outcome rerun =
      runBackend("--session " + session + " --replay rerun --summary-json " + dir + "/rerun.json");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const nlohmann::json live = readJson(dir + "/live.json");
  ASSERT_GE(live["events"].size(), 2u);
  EXPECT_EQ(readJson(dir + "/rerun.json")["events"], live["events"]);
  EXPECT_NEAR(readJson(dir + "/view.json")["sim_time_s"].get<double>(), 3.0, 0.05);
}

TEST(BackendCliTest, RealTimeRateRunsToo) {
  const std::string dir = testing::scratchDir("BackendCliTest_Realtime");
  const Outcome outcome = runBackend("--scenario " + scenario("follow_lobby") +
                                     " --rate 10 --duration 2.5 --summary-json " + dir + "/s.json");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const nlohmann::json summary = readJson(dir + "/s.json");
  EXPECT_GE(summary["sim_time_s"].get<double>(), 2.5);
  ASSERT_GE(summary["events"].size(), 2u);
}

// The following metrics of the summary (backend/control/following/
// follow_metrics.h) on the first seconds of the CI following scenario: the
// user is recognised and followed from 1 s on.
TEST(BackendCliTest, FollowingScenarioSummaryHasFollowingMetrics) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  const std::string dir = testing::scratchDir("BackendCliTest_Following");
  const std::string json = dir + "/summary.json";
  const Outcome run =
      runBackend("--scenario " + scenario("follow_short") + " --duration 5 --summary-json " + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = readJson(json);
  const nlohmann::json& m = summary["metrics"];
  for (const char* key :
       {"user_distance_mean_m", "user_distance_min_m", "time_in_band_frac", "following_frac",
        "wrong_person_events_count", "target_lost_count", "user_reacquired_count",
        "reacquire_time_max_s", "user_id_switches_count"}) {
    ASSERT_TRUE(m.contains(key)) << key << " missing in " << m.dump();
  }
  EXPECT_GT(m["following_frac"].get<double>(), 0.5);
  EXPECT_GE(m["time_in_band_frac"].get<double>(), 0.0);
  EXPECT_LE(m["time_in_band_frac"].get<double>(), 1.0);
  // The user stands 1.8 m ahead of the robot at the start.
  EXPECT_GT(m["user_distance_mean_m"].get<double>(), 1.2);
  EXPECT_LT(m["user_distance_mean_m"].get<double>(), 3.0);
  EXPECT_GT(m["user_distance_min_m"].get<double>(), 0.8);
  EXPECT_LE(m["user_distance_min_m"].get<double>(), m["user_distance_mean_m"].get<double>());
  EXPECT_EQ(m["wrong_person_events_count"].get<double>(), 0.0);
  EXPECT_EQ(m["user_id_switches_count"].get<double>(), 0.0);
  EXPECT_GE(m["target_lost_count"].get<double>(), m["user_reacquired_count"].get<double>());
  ASSERT_TRUE(summary.contains("following"));
  EXPECT_TRUE(summary["following"]["target_lost_t_s"].is_array());
  EXPECT_EQ(summary["following"]["target_lost_t_s"].size(),
            static_cast<std::size_t>(m["target_lost_count"].get<double>()));
}

TEST(BackendCliTest, EscortSummaryScoresTheScriptedGestures) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  // The first 7 s: the user points forward at 1 s and raises a hand at 6 s.
  const std::string json = testing::scratchDir("BackendCliTest_Escort") + "/summary.json";
  const Outcome run = runBackend("--scenario " + scenario("wheelchair_gestures") +
                                 " --duration 7 --summary-json " + json);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = readJson(json);
  const nlohmann::json& m = summary["metrics"];
  for (const char* key :
       {"gestures_scripted_count", "gestures_recognised_count", "gesture_accuracy_frac",
        "gesture_latency_max_s", "spurious_gesture_commands_count", "obstacle_stops_count",
        "collision_stops_count", "obstacle_contacts_count", "objects_handed_over_count"}) {
    ASSERT_TRUE(m.contains(key)) << key << " missing in " << m.dump();
  }
  EXPECT_EQ(m["gestures_scripted_count"].get<double>(), 2.0);
  EXPECT_EQ(m["gestures_recognised_count"].get<double>(), 2.0);
  EXPECT_EQ(m["spurious_gesture_commands_count"].get<double>(), 0.0);
  EXPECT_GT(m["gesture_latency_max_s"].get<double>(), 0.0);
  EXPECT_LT(m["gesture_latency_max_s"].get<double>(), 1.0);
  EXPECT_EQ(m["obstacle_stops_count"].get<double>(), 0.0);  // an empty corridor
  ASSERT_TRUE(summary.contains("escort"));
  const nlohmann::json& gestures = summary["escort"]["gestures"];
  ASSERT_EQ(gestures.size(), 2u);
  EXPECT_EQ(gestures[0]["command"], "GO_FORWARD");
  EXPECT_EQ(gestures[1]["command"], "EMERGENCY_STOP");
  EXPECT_FALSE(summary.contains("following"));
}

}  // namespace
}  // namespace attendant
