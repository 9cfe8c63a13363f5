// `attendant-eval recognition` on the crowd scenario, as a user runs it:
// the issue-5 target for the fusion in simulation (fused FAR <= 0.1 % with
// FRR <= 5 %, the thesis reaching 84.0 % accuracy, FAR 0, FRR 25.6 %), and
// the refusal of a scenario without the following robot.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace attendant::testing {
namespace {

std::string scenarioPath(const std::string& name) {
  return sourceDir() + "/sessions/scenarios/" + name;
}

using CliRun = testing::SeparateOutcome;

CliRun runEval(const std::string& args) {
  return testing::runCommandSeparately(ATTENDANT_EVAL_BINARY, args);
}

void printModality(const nlohmann::json& doc, const char* name) {
  const nlohmann::json& m = doc["modalities"][name];
  std::printf(
      "  %-6s TP %5lld FP %5lld FN %5lld TN %5lld  accuracy %.4f FAR %.4f FRR %.4f"
      "  missing %lld / %lld\n",
      name, m["tp"].get<long long>(), m["fp"].get<long long>(), m["fn"].get<long long>(),
      m["tn"].get<long long>(), m["accuracy"].get<double>(), m["far"].get<double>(),
      m["frr"].get<double>(), m["missing_genuine"].get<long long>(),
      m["missing_impostor"].get<long long>());
}

TEST(RecognitionScenario, CrowdMeetsTheFusionTarget) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(skeletons, "skeletons/utkinect");
  const CliRun run =
      runEval("recognition --scenario " + scenarioPath("recognition_crowd.yaml") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(run.out, nullptr, false);
  ASSERT_TRUE(doc.is_object()) << run.out;
  std::printf(
      "recognition_crowd: %lld person-frames (user %lld, others %lld), %.1f s simulated "
      "in %.1f s wall\n",
      doc["person_frames"].get<long long>(), doc["genuine"].get<long long>(),
      doc["impostor"].get<long long>(), doc["sim_time_s"].get<double>(),
      doc["wall_time_s"].get<double>());
  for (const char* name : {"face", "body", "dress", "fused"}) printModality(doc, name);
  for (const auto& event : doc["recognition_events"]) std::cout << "  " << event << "\n";

  // The scenario: the user and at least four others each in view for a while.
  int others_seen = 0;
  for (const auto& person : doc["people"]) {
    if (!person["is_user"].get<bool>() && person["frames"].get<int>() >= 30) ++others_seen;
  }
  EXPECT_GE(others_seen, 4);
  EXPECT_GT(doc["genuine"].get<int>(), 600);
  EXPECT_GT(doc["impostor"].get<int>(), 1000);
  // Every scored skeleton is somebody in the ground truth.
  EXPECT_EQ(doc["unmatched"].get<int>(), 0);

  // The user is seen near (< 2 m), at the follow distance and beyond 3 m.
  for (const auto& band : doc["by_distance"]) EXPECT_GT(band["genuine"].get<int>(), 50);

  const nlohmann::json& fused = doc["modalities"]["fused"];
  // Issue 5: FAR <= 0.1 % with FRR <= 5 %; the thesis: accuracy 84.0 %, FAR
  // 0, FRR 25.6 %. Measured with seed 7: FAR 0 (0 of 1728), FRR 1.5 %
  // (13 of 874), accuracy 99.5 % (seeds 1-5: FAR 0, FRR 0.9-1.3 %).
  EXPECT_LE(fused["far"].get<double>(), 0.001);
  EXPECT_LE(fused["frr"].get<double>(), 0.035);
  EXPECT_GT(fused["accuracy"].get<double>(), 0.97);
  // The fusion decides on nearly every person-frame.
  EXPECT_LE(fused["missing_genuine"].get<double>() + fused["missing_impostor"].get<double>(),
            0.01 * doc["person_frames"].get<double>());
}

TEST(RecognitionScenario, RefusesAScenarioWithoutTheFollowingRobot) {
  const CliRun run = runEval("recognition --scenario " + scenarioPath("wheelchair_gestures.yaml") +
                             " --duration 0.1");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("diff_drive"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace attendant::testing
