// A deterministic backend run of a scenario with an enrollment store, for
// the ENROLL_* tests: sends commands as a console does and records what
// the recognition stage publishes (enrollment status, command replies,
// fusion results, modality scores) and who each skeleton is (ground truth).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition::testing {

struct Recorded {
  std::vector<msg::EnrollmentStatus> status;
  std::map<std::uint64_t, std::vector<msg::CommandReply>> replies;
  std::vector<msg::FusionResult> fusion;
  std::vector<msg::ModalityScores> scores;
  // Body id -> name, as of the ground truth of the frame each message was
  // published in (same index as `scores`).
  std::vector<std::map<std::uint32_t, std::string>> names;
};

class EnrollmentRun {
 public:
  // `assignments`: "key=value" config changes on top of the store path.
  EnrollmentRun(const std::string& scenario_file, const std::string& store_path,
                const std::vector<std::string>& assignments) {
    start(scenario_file, store_path, assignments);
  }
  // The subscriptions hold `this`.
  EnrollmentRun(const EnrollmentRun&) = delete;
  EnrollmentRun& operator=(const EnrollmentRun&) = delete;

  std::uint64_t send(msg::CommandKind kind, const std::string& argument) {
    return backend->sendCommand(kind, ::attendant::Command_Source_OPERATOR, "test", argument);
  }
  // Steps until `done` holds or `seconds` of scenario time pass.
  template <typename Done>
  bool stepUntil(double seconds, Done done) {
    const Stamp until = backend->now() + Duration::seconds(seconds);
    while (backend->now() < until) {
      if (!backend->step()) return false;
      if (done()) return true;
    }
    return false;
  }
  void stepFor(double seconds) {
    stepUntil(seconds, [] { return false; });
  }
  msg::EnrollmentStatus::State lastState() const {
    return rec.status.empty() ? msg::EnrollmentStatus::State::kIdle : rec.status.back().state;
  }
  bool settled() const {
    return lastState() == msg::EnrollmentStatus::State::kDone ||
           lastState() == msg::EnrollmentStatus::State::kFailed;
  }

  std::unique_ptr<Backend> backend;
  std::string error;
  Recorded rec;
  std::vector<Subscription> subs;

 private:
  void start(const std::string& scenario_file, const std::string& store_path,
             const std::vector<std::string>& assignments) {
    BackendOptions options;
    options.scenario_path =
        ::attendant::testing::sourceDir() + "/sessions/scenarios/" + scenario_file;
    EXPECT_TRUE(options.config.applyAssignment("enrollment.store_path=" + store_path).isOk());
    for (const std::string& assignment : assignments) {
      EXPECT_TRUE(options.config.applyAssignment(assignment).isOk()) << assignment;
    }
    auto created = Backend::create(std::move(options));
    if (!created.isOk()) {
      error = created.status().toString();
      return;
    }
    backend = std::move(created.value());
    subs.push_back(backend->subscribe(
        topics::kEnrollmentStatus, [this](const std::shared_ptr<const msg::EnrollmentStatus>& s) {
          rec.status.push_back(*s);
        }));
    subs.push_back(backend->subscribe(topics::kCommandReply,
                                      [this](const std::shared_ptr<const msg::CommandReply>& r) {
                                        rec.replies[r->command_id].push_back(*r);
                                      }));
    subs.push_back(backend->subscribe(
        topics::kRecognitionFusion,
        [this](const std::shared_ptr<const msg::FusionResult>& f) { rec.fusion.push_back(*f); }));
    subs.push_back(backend->subscribe(topics::kRecognitionScores,
                                      [this](const std::shared_ptr<const msg::ModalityScores>& s) {
                                        rec.scores.push_back(*s);
                                        rec.names.push_back(names_);
                                      }));
    // Ground truth is published in the simulator's step, before the stages
    // run: the map is current for the scores published in the same step.
    subs.push_back(backend->subscribe(topics::kGroundTruth,
                                      [this](const std::shared_ptr<const msg::GroundTruth>& truth) {
                                        names_.clear();
                                        for (const auto& person : truth->people) {
                                          if (person.skeleton_body_id != 0)
                                            names_[person.skeleton_body_id] = person.name;
                                        }
                                      }));
  }

  std::map<std::uint32_t, std::string> names_;
};

inline void expectOneReplyEach(const Recorded& rec) {
  for (const auto& [id, replies] : rec.replies) {
    EXPECT_EQ(replies.size(), 1u) << "command " << id << " got " << replies.size() << " replies";
  }
}

inline int personsScored(const std::vector<msg::ModalityScores>& scores) {
  int n = 0;
  for (const auto& s : scores) {
    for (const auto& p : s.people) n += p.has_face || p.has_body || p.has_dress ? 1 : 0;
  }
  return n;
}

}  // namespace attendant::recognition::testing
