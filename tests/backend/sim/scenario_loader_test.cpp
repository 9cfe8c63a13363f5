#include "backend/sim/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/test_paths.h"

namespace attendant::sim {
namespace {

const char* kMinimal = R"(name: t
robot: {type: diff_drive, pose: [0, 0, 90]}
)";

TEST(ScenarioLoaderTest, MinimalScenarioGetsDefaults) {
  auto scenario = parseScenario(kMinimal, "t.yaml");
  ASSERT_TRUE(scenario.isOk()) << scenario.status().toString();
  EXPECT_EQ(scenario->name, "t");
  EXPECT_EQ(scenario->robot.type, RobotType::kDiffDrive);
  EXPECT_NEAR(scenario->robot.pose.yaw, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(scenario->duration, 60.0);
  EXPECT_DOUBLE_EQ(scenario->laser.rate_hz, 37.5);
}

TEST(ScenarioLoaderTest, PeopleGetSkinAndHairColours) {
  auto scenario = parseScenario(
      "name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\npeople:\n"
      "  - {name: a, pose: [1, 0, 0], skin_color: [140, 95, 70], hair_color: [90, 60, 30]}\n"
      "  - {name: b, pose: [2, 0, 0]}\n",
      "t.yaml");
  ASSERT_TRUE(scenario.isOk()) << scenario.status().toString();
  EXPECT_EQ(scenario->people[0].skin_color, (RgbColor{140, 95, 70}));
  EXPECT_EQ(scenario->people[0].hair_color, (RgbColor{90, 60, 30}));
  EXPECT_EQ(scenario->people[1].skin_color, kDefaultSkinColor);
  EXPECT_EQ(scenario->people[1].hair_color, kDefaultHairColor);
}

struct BadCase {
  const char* text;
  const char* expected;  // a fragment of the message
};

TEST(ScenarioLoaderTest, BadInputIsRejectedWithLineAndAllowedValues) {
  const BadCase cases[] = {
      {"name: t\nrobot: {type: tank, pose: [0, 0, 0]}\n",
       "allowed: diff_drive, humanoid_wheelchair"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0]}\n", "list of 3 numbers"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\ncolour: red\n", "t.yaml:3"},
      {"robot: {type: diff_drive, pose: [0, 0, 0]}\n", "'name' is required"},
      {"name: t\n", "'robot' is required"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\nduration: -3\n",
       "allowed: a number in"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\npeople:\n  - name: a\n    pose: [0, "
       "0, "
       "0]\n    script:\n      - {do: dance}\n",
       "t.yaml:7"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\ncommands:\n  - {at: 1, command: "
       "JUMP}\n",
       "unknown command 'JUMP'"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\npeople:\n  - {name: w, role: "
       "wheelchair_user}\n",
       "only with robot type humanoid_wheelchair"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\nmap:\n  floor:\n    - {type: rough, "
       "min: [2, 2], max: [1, 3]}\n",
       "needs max > min"},
      {"name: t\nrobot: {type: diff_drive, pose: [0, 0, 0]}\npeople:\n  - {name: a, pose: [0, 0, "
       "0], skin_color: [300, 0, 0]}\n",
       "'people[0].skin_color' must be [r, g, b]"},
      {"name: [t\n", "YAML syntax error"},
  };
  for (const auto& c : cases) {
    auto scenario = parseScenario(c.text, "t.yaml");
    ASSERT_FALSE(scenario.isOk()) << c.text;
    EXPECT_EQ(scenario.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(scenario.status().message().find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << scenario.status().message();
  }
}

TEST(ScenarioLoaderTest, MissingFileIsNotFound) {
  auto scenario = loadScenarioFile("/nonexistent.yaml");
  EXPECT_EQ(scenario.status().code(), StatusCode::kNotFound);
}

TEST(ScenarioLoaderTest, EveryShippedScenarioLoads) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::sourceDir()) / "sessions/scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    auto scenario = loadScenarioFile(entry.path().string());
    EXPECT_TRUE(scenario.isOk()) << scenario.status().toString();
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace
}  // namespace attendant::sim
