// attendant-eval legs and slam as a user runs them, on the shared laser data:
// JSON keys and figures, the map files, and exit code 2 with a message for
// bad input. Short runs (backend label, also under ASan); the whole-log
// figures are in laser_eval_full_test.cpp (evaluation label).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "backend/perception/slammot/map_io.h"
#include "tests/backend/apps/laser_eval_cli.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

using testing::CommandOutcome;
using testing::runEval;
using testing::runEvalJson;

constexpr const char* kAnnotatedBag = "laser/leg_tracker/positive_2_extracted.bag";
constexpr const char* kBagWithoutTruth = "laser/leg_tracker/demo_stationary_simple_environment.bag";
constexpr const char* kIntel = "laser/carmen/intel-corrected.log.gz";
// Scans of the Intel log the short SLAM run maps (a few seconds under ASan).
constexpr int kSlamPrefixScans = 100;

bool contains(const CommandOutcome& outcome, const std::string& text) {
  return outcome.output.find(text) != std::string::npos;
}

TEST(LaserEvalCliTest, LegsOnAnAnnotatedBagMeetTheTarget) {
  ATTENDANT_REQUIRE_DATA(bag, kAnnotatedBag);
  const nlohmann::json j = runEvalJson("legs --bag " + bag);
  for (const char* key : {"scans", "detections", "truth", "precision", "recall", "fp_per_scan"}) {
    EXPECT_TRUE(j.contains(key)) << key << "\n" << j.dump(2);
  }
  EXPECT_EQ(j.value("scan_topic", ""), "/training_scan");
  EXPECT_EQ(j.value("truth_topic", ""), "/leg_cluster_positions");
  EXPECT_DOUBLE_EQ(j.value("match_radius_m", 0.0), 0.15);
  EXPECT_EQ(j.value("scans", 0), 83);
  EXPECT_EQ(j.value("truth", 0), 116);
  // The target: recall >= 0.90 at precision >= 0.85 (radius 0.15 m).
  // Measured: precision 0.958, recall 0.991 (tp 115, fp 5, fn 1). This bag
  // is one the built-in classifier was trained on; the held-out one
  // (positive_3) is in laser_eval_full_test.cpp.
  EXPECT_GE(j.value("recall", 0.0), 0.90) << j.dump(2);
  EXPECT_GE(j.value("precision", 0.0), 0.85) << j.dump(2);
  EXPECT_EQ(j.value("detections", 0),
            j.value("true_positives", -1) + j.value("false_positives", -1));
  EXPECT_NEAR(j.value("fp_per_scan", -1.0), j.value("false_positives", 0) / j.value("scans", 1.0),
              1e-12);

  // The text form carries the same figures.
  const CommandOutcome text = runEval("legs --bag " + bag);
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_TRUE(contains(text, "precision")) << text.output;
  EXPECT_TRUE(contains(text, "false positives per scan")) << text.output;
}

TEST(LaserEvalCliTest, LegsWithoutATruthTopicCountEveryDetectionFalse) {
  ATTENDANT_REQUIRE_DATA(bag, kBagWithoutTruth);
  const nlohmann::json j = runEvalJson("legs --bag " + bag);
  EXPECT_EQ(j.value("scan_topic", ""), "/scan");
  EXPECT_TRUE(j["truth_topic"].is_null()) << j.dump(2);
  EXPECT_EQ(j.value("truth", -1), 0);
  EXPECT_GT(j.value("detections", 0), 0);
  EXPECT_EQ(j.value("false_positives", -1), j.value("detections", -2));
  EXPECT_EQ(j.value("precision", -1.0), 0.0);
  EXPECT_EQ(j.value("recall", -1.0), 0.0);
  EXPECT_GT(j.value("fp_per_scan", 0.0), 0.0);
}

TEST(LaserEvalCliTest, SlamOnAnIntelPrefixWritesALoadableMap) {
  ATTENDANT_REQUIRE_DATA(log, kIntel);
  const std::string dir = testing::scratchDir("LaserEvalCliTest_Slam");
  const std::string prefix = dir + "/intel";
  const nlohmann::json j = runEvalJson(
      "slam --carmen " + log + " --odom-noise-trans 0.05 --odom-noise-rot 0.03 --max-scans " +
      std::to_string(kSlamPrefixScans) + " --map-out " + prefix);
  for (const char* key :
       {"scans", "ate_rmse_m", "ate_max_m", "rpe_trans_rmse_m", "rpe_rot_rmse_deg"}) {
    EXPECT_TRUE(j.contains(key)) << key << "\n" << j.dump(2);
  }
  EXPECT_EQ(j.value("scans", 0), kSlamPrefixScans);
  EXPECT_LE(j.value("ate_rmse_m", 1.0), 0.15) << j.dump(2);
  EXPECT_LE(j.value("ate_max_m", 1.0), 0.4) << j.dump(2);
  // Scan matching beats the noisy odometry it started from.
  EXPECT_LT(j.value("ate_rmse_m", 1.0), j["odometry"].value("ate_rmse_m", 0.0)) << j.dump(2);
  ASSERT_TRUE(j["map"].is_object()) << j.dump(2);
  EXPECT_EQ(j["map"].value("yaml", ""), prefix + ".yaml");
  EXPECT_TRUE(std::filesystem::exists(prefix + ".pgm"));
  Result<perception::OccupancyGrid> map = perception::loadMap(prefix + ".yaml");
  ASSERT_TRUE(map.isOk()) << map.status().toString();
  EXPECT_EQ(map->width(), j["map"].value("width", 0));
  EXPECT_EQ(map->height(), j["map"].value("height", 0));
  EXPECT_GT(map->width(), 200);  // 0.05 m cells over a good part of the lab

  // Same seed, same figures.
  const nlohmann::json again = runEvalJson("slam --carmen " + log + " --max-scans 20 --seed 5");
  const nlohmann::json twice = runEvalJson("slam --carmen " + log + " --max-scans 20 --seed 5");
  EXPECT_EQ(again.value("ate_rmse_m", -1.0), twice.value("ate_rmse_m", -2.0));
  EXPECT_TRUE(again["map"].is_null());
}

// Seeds whose first 100 scans went wrong before the matcher weighed the
// odometry prior (ATE 0.18-0.19 m; now 0.05 m), and moving-object exclusion,
// which damaged the map when it withheld returns of walls the map had lost.
TEST(LaserEvalCliTest, SlamOnAnIntelPrefixMeetsTheTargetForHardSeedsAndMovingObjectsOn) {
  ATTENDANT_REQUIRE_DATA(log, kIntel);
  const std::string common = "slam --carmen " + log +
                             " --odom-noise-trans 0.05 --odom-noise-rot 0.03 --max-scans " +
                             std::to_string(kSlamPrefixScans);
  for (const std::string& extra : {std::string(" --seed 3"), std::string(" --seed 6"),
                                   std::string(" --seed 4 --set slammot.detect_moving=true")}) {
    const nlohmann::json j = runEvalJson(common + extra);
    EXPECT_LE(j.value("ate_rmse_m", 1.0), 0.15) << extra << "\n" << j.dump(2);
    EXPECT_LE(j.value("ate_max_m", 1.0), 0.3) << extra << "\n" << j.dump(2);
  }
}

struct BadInput {
  std::string arguments;
  std::string expected;  // in the message
};

void expectUsageErrors(const std::vector<BadInput>& cases) {
  for (const BadInput& c : cases) {
    const CommandOutcome outcome = runEval(c.arguments);
    EXPECT_EQ(outcome.exit_code, 2) << c.arguments << "\n" << outcome.output;
    EXPECT_TRUE(contains(outcome, c.expected))
        << "expected '" << c.expected << "' for: " << c.arguments << "\n"
        << outcome.output;
  }
}

// A text file that is neither a bag nor a CARMEN log, in a scratch folder.
std::string writeNotes(const std::string& test_name) {
  const std::string notes = testing::scratchDir(test_name) + "/notes.txt";
  std::ofstream(notes) << "shopping list\nmilk\n";
  return notes;
}

TEST(LaserEvalCliTest, BadLegsArgumentsAndFilesExitTwoWithAMessage) {
  const std::string notes = writeNotes("LaserEvalCliTest_BadLegs");
  const std::string dir = std::filesystem::path(notes).parent_path().string();
  expectUsageErrors({
      {"legs", "--bag is required"},
      {"legs --bag /nonexistent/a.bag", "--bag '/nonexistent/a.bag': no such file"},
      {"legs --bag " + dir, "is not a regular file"},
      {"legs --bag " + notes, "is not a ROS 1 bag"},
      {"legs --bag " + notes + " --match-radius 0", "--match-radius 0: allowed: a distance"},
      {"legs --bag " + notes + " --match-radius -0.1", "--match-radius -0.1: allowed"},
      {"legs --bag " + notes + " --match-radius wide", "--match-radius"},
      {"legs --bag " + notes + " --frobnicate", "frobnicate"},
      {"legs --bag " + notes + " --set people.detector.min_probability=7", "min_probability"},
  });
}

TEST(LaserEvalCliTest, BadSlamArgumentsAndFilesExitTwoWithAMessage) {
  const std::string notes = writeNotes("LaserEvalCliTest_BadSlam");
  const std::string dir = std::filesystem::path(notes).parent_path().string();
  expectUsageErrors({
      {"slam", "--carmen is required"},
      {"slam --carmen /nonexistent/x.log.gz", "--carmen '/nonexistent/x.log.gz': no such file"},
      {"slam --carmen " + notes, "0 FLASER lines"},
      {"slam --carmen " + notes + " --odom-noise-trans 1",
       "--odom-noise-trans 1: allowed: a fraction in [0, 1)"},
      {"slam --carmen " + notes + " --odom-noise-trans -0.05", "--odom-noise-trans -0.05"},
      {"slam --carmen " + notes + " --odom-noise-rot 1.5", "--odom-noise-rot 1.5: allowed"},
      {"slam --carmen " + notes + " --max-scans -3", "--max-scans -3: allowed"},
      {"slam --carmen " + notes + " --map-out /nonexistent/dir/map",
       "folder '/nonexistent/dir' does not exist"},
      {"slam --carmen " + notes + " --map-out " + dir + "/", "file stem"},
      {"slam --carmen " + notes + " --seed minus", "--seed"},
      {"slam --carmen " + notes + " --bag x", "--bag"},
      {"slam --carmen " + notes + " --set slammot.no_such_key=1", "no_such_key"},
  });
}

TEST(LaserEvalCliTest, UnknownAndMistypedTopicsNameTheBagsTopics) {
  ATTENDANT_REQUIRE_DATA(bag, kAnnotatedBag);
  ATTENDANT_REQUIRE_DATA(log, kIntel);
  expectUsageErrors({
      {"legs --bag " + bag + " --scan-topic /base_scan",
       "no topic '/base_scan' (topics: /leg_cluster_positions, /training_scan, "
       "/visualization_marker_array); choose one with --scan-topic"},
      {"legs --bag " + bag + " --truth-topic /people", "choose one with --truth-topic"},
      {"legs --bag " + bag + " --truth-topic /training_scan", "expected geometry_msgs/PoseArray"},
      {"legs --bag " + bag + " --scan-topic /leg_cluster_positions",
       "expected sensor_msgs/LaserScan"},
      {"legs --bag " + log, "is not a ROS 1 bag"},
      {"slam --carmen " + bag, "FLASER"},
  });
}

}  // namespace
}  // namespace attendant
