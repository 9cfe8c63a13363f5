// attendant-eval as a user runs it: exit codes, messages and JSON output.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "tests/backend/recognition/eval_lists.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition {
namespace {

using CliRun = testing::SeparateOutcome;

CliRun runEval(const std::string& args) {
  return testing::runCommandSeparately(ATTENDANT_EVAL_BINARY, args);
}

TEST(EvalCliTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runEval("--bogus").exit_code, 2);
  EXPECT_EQ(runEval("fuse --face-distance 0.2 --body 0.9 --dress 0.9 --frobnicate").exit_code, 2);
  EXPECT_EQ(runEval("").exit_code, 2);  // a subcommand is required
  CliRun r = runEval("face --train /nonexistent/train.txt --test /nonexistent/test.txt --crops");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/train.txt"), std::string::npos) << r.err;
  const std::string dir = testing::scratchDir("EvalCliTest_malformed");
  std::ofstream(dir + "/bad.txt") << "a.pgm;s1\nb.pgm;s1\nc.pgm\n";
  r = runEval("face --train " + dir + "/bad.txt --test " + dir + "/bad.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.txt:3:"), std::string::npos) << r.err;
  r = runEval("body --train " + dir + "/bad.txt --test " + dir + "/bad.txt --method fastest");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("baseline, improved"), std::string::npos) << r.err;
  EXPECT_EQ(runEval("fuse --face-distance 1.4 --body none --dress none").exit_code, 2);
  EXPECT_EQ(runEval("fuse --face-distance none --body none --dress none").exit_code, 2);
  EXPECT_EQ(runEval("confusion --tp 1 --fp -1 --fn 0 --tn 0").exit_code, 2);
  EXPECT_EQ(runEval("fuse --face-distance 0.2 --body 0.9 --dress 0.9 --set no.such=1").exit_code,
            2);
}

TEST(EvalCliTest, RecognitionUsageErrorsExitWithTwo) {
  const std::string scenario = testing::sourceDir() + "/sessions/scenarios/recognition_crowd.yaml";
  CliRun r = runEval("recognition --scenario /nonexistent/crowd.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/crowd.yaml"), std::string::npos) << r.err;
  r = runEval("recognition --duration 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scenario"), std::string::npos) << r.err;
  for (const char* duration : {"0", "soon", "40000"}) {
    r = runEval("recognition --scenario " + scenario + " --duration " + duration);
    EXPECT_EQ(r.exit_code, 2) << duration;
    EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
  }
  EXPECT_EQ(runEval("recognition --scenario " + scenario + " --frobnicate").exit_code, 2);
  r = runEval("recognition --scenario " + scenario + " --set no.such=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no.such"), std::string::npos) << r.err;
  const std::string dir = testing::scratchDir("EvalCliTest_recognition_bad_scenario");
  std::ofstream(dir + "/bad.yaml") << "name: bad\nrobot: {type: diff_drive, pose: [0, 0, 0]}\n"
                                      "crowd: 5\n";
  r = runEval("recognition --scenario " + dir + "/bad.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
}

TEST(EvalCliTest, FuseAndConfusionPrintJson) {
  CliRun r = runEval("fuse --face-distance 0.412 --body 0.991 --dress 0.675 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["score"].get<double>(), 0.917, 2e-3);
  EXPECT_TRUE(j["accepted"].get<bool>());
  ASSERT_EQ(j["rules"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["rules"][0]["activation"].get<double>(), 1.0);
  EXPECT_NE(j["rules"][0]["rule"].get<std::string>().find("VERY_HIGH"), std::string::npos);

  r = runEval("fuse --face-distance none --body 0.8 --dress 0.8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rule_block"], "without_face");
  EXPECT_TRUE(j["inputs"]["face_distance"].is_null());
  r = runEval(
      "fuse --face-distance 0.412 --body 0.991 --dress 0.675 --json "
      "--set recognition.fusion.accept_threshold=0.95");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["accepted"].get<bool>());

  r = runEval("confusion --tp 232 --fp 0 --fn 80 --tn 241 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["accuracy"].get<double>(), 473.0 / 553.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["far"].get<double>(), 0.0);
  EXPECT_NEAR(j["frr"].get<double>(), 80.0 / 312.0, 1e-12);
}

TEST(EvalCliTest, FaceAndBodyReportsCarryEveryKey) {
  const std::string orl = testing::sharedDataPath("faces/orl");
  const std::string utk = testing::sharedDataPath("skeletons/utkinect");
  if (orl.empty() || utk.empty()) GTEST_SKIP() << "real data (ORL, UTKinect) not found";
  const std::string dir = testing::scratchDir("EvalCliTest_reports");
  const std::string face_train = test_data::writeOrlList(dir, "ftrain.txt", orl, 10, 1, 5);
  const std::string face_test = test_data::writeOrlList(dir, "ftest.txt", orl, 10, 6, 10);
  CliRun r = runEval("face --train " + face_train + " --test " + face_test + " --crops --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"modality", "target", "genuine", "impostor", "eer", "threshold_at_eer", "far", "frr",
        "accuracy", "far_at_frr_5pct", "failure_to_acquire", "eer_worst", "per_target"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["modality"], "face");
  EXPECT_TRUE(j["target"].is_null());
  EXPECT_EQ(j["per_target"].size(), 10u);
  EXPECT_EQ(j["genuine"].get<int>(), 50);

  r = runEval("face --train " + face_train + " --test " + face_test +
              " --crops --json --target s4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["target"], "s4");
  EXPECT_EQ(j["impostor"].get<int>(), 45);

  const std::string body_train = test_data::writeUtKinectList(dir, "btrain.txt", utk, 1);
  const std::string body_test = test_data::writeUtKinectList(dir, "btest.txt", utk, 2);
  r = runEval("body --train " + body_train + " --test " + body_test +
              " --target s02 --window 15 --method improved --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["modality"], "body");
  EXPECT_EQ(j["settings"]["method"], "improved");
  EXPECT_EQ(j["settings"]["window"], "15");
  EXPECT_GT(j["genuine"].get<int>(), 10);
  EXPECT_GE(j["eer"].get<double>(), 0.0);
}

}  // namespace
}  // namespace attendant::recognition
