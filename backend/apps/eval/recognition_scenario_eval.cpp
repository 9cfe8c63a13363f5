#include "backend/apps/eval/recognition_scenario_eval.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>

#include "backend/apps/eval/eval_status.h"
#include "backend/apps/eval/recognition_report_output.h"
#include "backend/core/config/config_sources.h"
#include "backend/core/logging.h"
#include "backend/recognition/eval/online_recognition_scorer.h"
#include "backend/runtime/backend.h"

namespace attendant {
namespace {

constexpr int kExitOk = kEvalExitOk;
constexpr int kExitInternal = kEvalExitInternal;
constexpr int kExitUsage = kEvalExitUsage;

int fail(const std::string& message, int code) {
  std::cerr << "attendant-eval recognition: " << message << "\n";
  return code;
}

bool isInputError(const Status& status) {
  const StatusCode c = status.code();
  return c == StatusCode::kInvalidArgument || c == StatusCode::kNotFound ||
         c == StatusCode::kDataLoss;
}

}  // namespace

RecognitionScenarioCommand::RecognitionScenarioCommand(CLI::App& app) {
  command_ = app.add_subcommand(
      "recognition",
      "Online test of user recognition on a simulated scenario (thesis 4.3.1): confusion "
      "matrix, accuracy, FAR and FRR per modality and fused, against the ground truth");
  command_
      ->add_option("--scenario", options_.scenario,
                   "Scenario YAML (sessions/scenarios/*.yaml) with the diff-drive robot and an "
                   "enrolled user")
      ->required()
      ->check(CLI::ExistingFile);
  command_->add_option("--seed", options_.seed, "Random seed; overrides the scenario's seed");
  command_
      ->add_option("--duration", options_.duration,
                   "Simulated seconds to run (0 < S <= 36000); default: the scenario's duration")
      ->check(CLI::Range(1e-3, 36000.0));
  command_->add_flag("--json", options_.json, "Print the result as JSON on stdout");
  command_
      ->add_option("--config", options_.config_files,
                   "Config YAML overriding the defaults; may repeat")
      ->check(CLI::ExistingFile);
  command_->add_option("--set", options_.assignments,
                       "Override one parameter: key=value; may repeat");
  command_->add_option("--trace", options_.trace,
                       "Write every person-frame's scores and decisions to this CSV file");
}

bool RecognitionScenarioCommand::chosen() const { return command_->parsed(); }

int RecognitionScenarioCommand::run() const {
  auto config = configFromSources(options_.config_files, options_.assignments);
  if (!config.isOk()) return fail(config.status().message(), kExitUsage);
  setLogLevel(config->getString("logging.level"));
  const recognition::ModalityThresholds thresholds =
      recognition::ModalityThresholds::fromConfig(config.value());

  // Wall time includes building the backend: the enrollment at start.
  const auto wall_start = std::chrono::steady_clock::now();
  BackendOptions backend_options;
  backend_options.scenario_path = options_.scenario;
  backend_options.seed = options_.seed;
  backend_options.config = config.value();
  auto created = Backend::create(std::move(backend_options));
  if (!created.isOk()) {
    return fail(created.status().message(),
                isInputError(created.status()) ? kExitUsage : kExitInternal);
  }
  Backend& backend = *created.value();
  const SourceInfo info = backend.sourceInfo();
  if (info.behavior != "following") {
    return fail("'" + options_.scenario +
                    "': recognition runs with the user-following robot (robot type diff_drive); "
                    "this scenario's robot is for '" +
                    info.behavior + "'",
                kExitUsage);
  }

  // Deterministic mode: the callbacks run on this thread, inside runUntil.
  recognition::OnlineRecognitionScorer scorer(thresholds);
  std::vector<std::string> events;
  std::vector<Subscription> subscriptions;
  subscriptions.push_back(backend.subscribe(
      topics::kGroundTruth,
      [&](const std::shared_ptr<const msg::GroundTruth>& t) { scorer.onGroundTruth(*t); }));
  subscriptions.push_back(backend.subscribe(
      topics::kRecognitionScores,
      [&](const std::shared_ptr<const msg::ModalityScores>& s) { scorer.onScores(*s); }));
  subscriptions.push_back(backend.subscribe(
      topics::kRecognitionFusion,
      [&](const std::shared_ptr<const msg::FusionResult>& f) { scorer.onFusion(*f); }));
  subscriptions.push_back(
      backend.subscribe(topics::kEvents, [&](const std::shared_ptr<const msg::Event>& e) {
        if (e->source == "recognition") events.push_back(e->detail);
      }));

  const Stamp until =
      backend.now() + (options_.duration ? Duration::seconds(*options_.duration) : info.duration);
  backend.runUntil(until);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  RecognitionRunInfo run;
  run.scenario = options_.scenario;
  run.description = info.description;
  run.seed = backend.seed();
  run.sim_time_s = backend.now().toSeconds();
  run.wall_time_s = wall_s;
  run.thresholds = thresholds;
  run.recognition_events = events;
  const recognition::OnlineRecognitionReport report = scorer.report();
  if (!options_.trace.empty()) {
    const Status written = writeRecognitionTrace(options_.trace, scorer.personFrames());
    if (!written.isOk()) return fail(written.message(), kExitUsage);
  }
  if (options_.json) {
    std::cout << recognitionReportToJson(run, report).dump(2) << "\n";
  } else {
    std::cout << recognitionReportToText(run, report);
  }
  return kExitOk;
}

}  // namespace attendant
