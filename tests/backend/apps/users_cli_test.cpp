// Runs the real attendant-users executable on temporary store files and
// checks exit codes, messages and what the store holds afterwards.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "backend/recognition/enrollment/enrollment_store.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

using recognition::EnrollmentSamples;
using recognition::EnrollmentStore;

using Outcome = testing::CommandOutcome;

Outcome runUsers(const std::string& arguments) {
  return testing::runCommand(ATTENDANT_USERS_BIN, arguments);
}

bool contains(const Outcome& o, const std::string& text) {
  return o.output.find(text) != std::string::npos;
}

EnrollmentSamples person(const std::string& name, int faces) {
  EnrollmentSamples s;
  s.name = name;
  s.consent = true;
  s.created_ns = 1700000000LL * 1000000000LL;
  for (int i = 0; i < faces; ++i) s.faces.push_back(cv::Mat(40, 32, CV_8UC1, cv::Scalar(i)));
  msg::Skeleton k;
  for (int j = 0; j < msg::kJointCount; ++j) k.joints[j] = {0.0, 0.1 * j, 2.0};
  s.skeletons = {k, k};
  s.dress.valid.set(3);
  return s;
}

// A store with alice (id 1) and bob (id 2), samples only.
std::string makeStore(const std::string& dir) {
  const std::string path = dir + "/users.db";
  auto store = EnrollmentStore::open(path);
  EXPECT_TRUE(store.isOk());
  EXPECT_TRUE(store.value()->addUser(person("alice", 3)).isOk());
  EXPECT_TRUE(store.value()->addUser(person("bob", 5)).isOk());
  return path;
}

TEST(UsersCliTest, UsageErrorsExitTwoAndCreateNothing) {
  const std::string dir = testing::scratchDir("UsersCliUsage");
  EXPECT_EQ(runUsers("").exit_code, 2);
  EXPECT_EQ(runUsers("list --bogus").exit_code, 2);
  EXPECT_EQ(runUsers("--help").exit_code, 0);
  const Outcome no_store = runUsers("list");
  EXPECT_EQ(no_store.exit_code, 2);
  EXPECT_TRUE(contains(no_store, "no enrollment store")) << no_store.output;
  const Outcome missing = runUsers("--store " + dir + "/typo.db list");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing, "does not exist")) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/typo.db"));
  // The default store is the configured one.
  const std::string path = makeStore(dir);
  const Outcome configured = runUsers("--set enrollment.store_path=" + path + " list");
  EXPECT_EQ(configured.exit_code, 0) << configured.output;
  EXPECT_TRUE(contains(configured, "alice")) << configured.output;
}

TEST(UsersCliTest, ListShowAndRemove) {
  const std::string path = makeStore(testing::scratchDir("UsersCliList"));
  const std::string store = "--store " + path + " ";
  const Outcome list = runUsers(store + "list");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_TRUE(contains(list, "alice")) << list.output;
  EXPECT_TRUE(contains(list, "2023-11-14T22:13:20Z")) << list.output;
  EXPECT_TRUE(contains(list, "none")) << list.output;  // no model yet

  const Outcome by_id = runUsers(store + "show 2");
  ASSERT_EQ(by_id.exit_code, 0) << by_id.output;
  EXPECT_TRUE(contains(by_id, "name:       bob")) << by_id.output;
  EXPECT_TRUE(contains(by_id, "5 faces, 2 skeletons")) << by_id.output;
  EXPECT_TRUE(contains(by_id, "model:      none")) << by_id.output;
  EXPECT_TRUE(contains(runUsers(store + "show alice"), "id:         1"));
  const Outcome unknown = runUsers(store + "show 99");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown, "no user '99'")) << unknown.output;
  EXPECT_TRUE(contains(unknown, "1 alice, 2 bob")) << unknown.output;

  const Outcome removed = runUsers(store + "remove 1");
  ASSERT_EQ(removed.exit_code, 0) << removed.output;
  EXPECT_FALSE(contains(runUsers(store + "list"), "alice"));
  EXPECT_EQ(runUsers(store + "remove 1").exit_code, 2);
  EXPECT_EQ(runUsers(store + "delete bob").exit_code, 0);  // the name for it
  auto reopened = EnrollmentStore::open(path);
  ASSERT_TRUE(reopened.isOk());
  EXPECT_TRUE(reopened.value()->listUsers().value().empty());
}

TEST(UsersCliTest, ExportImportAndRefusedFiles) {
  const std::string dir = testing::scratchDir("UsersCliExport");
  const std::string path = makeStore(dir);
  const std::string out = dir + "/bob.db";
  const Outcome exported = runUsers("--store " + path + " export 2 " + out);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  const Outcome again = runUsers("--store " + path + " export 2 " + out);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(contains(again, "exists")) << again.output;

  const std::string other = dir + "/other.db";
  const Outcome imported = runUsers("--store " + other + " import " + out);
  ASSERT_EQ(imported.exit_code, 0) << imported.output;
  EXPECT_TRUE(contains(imported, "imported 1 user(s)")) << imported.output;
  const Outcome twice = runUsers("--store " + other + " import " + out);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_TRUE(contains(twice, "already exists")) << twice.output;
  {
    auto store = EnrollmentStore::open(other);
    ASSERT_TRUE(store.isOk());
    EXPECT_EQ(store.value()->loadUser("bob").value().faces.size(), 5u);
  }

  const std::string text = dir + "/notes.txt";
  std::ofstream(text) << "shopping list\n";
  const Outcome foreign = runUsers("--store " + other + " import " + text);
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_TRUE(contains(foreign, "not an SQLite file")) << foreign.output;
  std::ofstream(dir + "/empty.db").flush();
  EXPECT_EQ(runUsers("--store " + other + " import " + dir + "/empty.db").exit_code, 2);
  EXPECT_EQ(runUsers("--store " + other + " import " + dir + "/absent.db").exit_code, 2);

  // A store written by a newer build: schema version 99 in the header's
  // user_version field (offset 60, big-endian).
  const std::string newer = dir + "/newer.db";
  std::filesystem::copy_file(out, newer);
  {
    std::fstream f(newer, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    const char version[4] = {0, 0, 0, 99};
    f.write(version, 4);
  }
  const Outcome refused = runUsers("--store " + newer + " list");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(contains(refused, "schema version 99")) << refused.output;
  EXPECT_EQ(runUsers("--store " + other + " import " + newer).exit_code, 2);
}

// The whole path on the simulator: capture, quality checks, training,
// stored model; then the stored model is current, decodes, and goes stale
// when a training parameter changes.
TEST(UsersCliTest, EnrollFromSimulationThenRetrain) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  const std::string dir = testing::scratchDir("UsersCliEnroll");
  // A small background keeps training (and the ASan run) short.
  const std::string store = "--store " + dir +
                            "/users.db --set enrollment.face_background=2-3,5 "
                            "--set enrollment.body_background=2-3 ";
  const std::string scenario = testing::sourceDir() + "/sessions/scenarios/follow_short.yaml";
  const Outcome nobody =
      runUsers(store + "enroll --scenario " + scenario + " --person nobody --frames 30");
  EXPECT_EQ(nobody.exit_code, 2);
  EXPECT_TRUE(contains(nobody, "people: alice, bob")) << nobody.output;
  EXPECT_EQ(runUsers(store + "enroll --scenario " + dir + "/absent.yaml --person alice").exit_code,
            2);

  const Outcome enrolled =
      runUsers(store + "enroll --scenario " + scenario + " --person alice --frames 30");
  ASSERT_EQ(enrolled.exit_code, 0) << enrolled.output;
  EXPECT_TRUE(contains(enrolled, "enrolled 1 alice from 30 frames")) << enrolled.output;
  EXPECT_TRUE(contains(enrolled, "validation: face FAR")) << enrolled.output;
  EXPECT_TRUE(contains(runUsers(store + "list"), "current"));
  const Outcome show = runUsers(store + "show 1");
  ASSERT_EQ(show.exit_code, 0) << show.output;
  EXPECT_TRUE(contains(show, "decodes in")) << show.output;
  const Outcome stale = runUsers(store + "--set recognition.face.accept_distance=0.4 show 1");
  EXPECT_TRUE(contains(stale, "stale (samples or training parameters changed)")) << stale.output;
  const Outcome duplicate =
      runUsers(store + "enroll --scenario " + scenario + " --person alice --frames 30");
  EXPECT_EQ(duplicate.exit_code, 2);
  EXPECT_TRUE(contains(duplicate, "already")) << duplicate.output;

  const Outcome retrained = runUsers(store + "retrain alice");
  ASSERT_EQ(retrained.exit_code, 0) << retrained.output;
  EXPECT_TRUE(contains(retrained, "retrained 1 alice")) << retrained.output;
  EXPECT_EQ(runUsers(store + "retrain 7").exit_code, 2);
}

}  // namespace
}  // namespace attendant
