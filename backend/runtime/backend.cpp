#include "backend/runtime/backend.h"

#include "backend/control/escort/escort_stage.h"
#include "backend/control/following/following_stage.h"
#include "backend/control/gait/gait_stage.h"
#include "backend/io/session/session_source.h"
#include "backend/perception/attitude/attitude_stage.h"
#include "backend/perception/escort/escort_perception_stage.h"
#include "backend/perception/people/stage/people_tracking_stage.h"
#include "backend/perception/slammot/stage/slam_stage.h"
#include "backend/recognition/stage/recognition_stage.h"
#include "backend/runtime/command_audit_stage.h"
#include "backend/runtime/enrolled_users.h"
#include "backend/sim/enrollment_capture.h"
#include "backend/sim/scenario_loader.h"
#include "backend/sim/simulator.h"

namespace attendant {

namespace {

// The recorded config with the caller's changes to the defaults on top.
Result<Config> replayConfig(const session::RecordedRun& run, const Config& changes) {
  auto recorded = session::recordedConfig(run);
  if (!recorded.isOk()) return recorded.status();
  for (const auto& [key, value] : changes.overrides()) {
    Status status = recorded->setValue(key, value, "the replay's changes");
    if (!status.isOk()) return status;
  }
  return recorded;
}

// The recognition stage of the following behaviour: a simulated scenario's
// user is enrolled from a simulated enrollment session unless a store is
// configured (enrollment.store_path).
// The scenario whose enrolled person is captured: the simulator's own, or
// the one a re-run session recorded (the same capture as live, so a re-run
// recognises with the same model).
std::optional<sim::Scenario> enrollmentScenario(const Source& source) {
  if (const auto* simulator = dynamic_cast<const sim::Simulator*>(&source)) {
    return simulator->scenario();
  }
  if (const auto* session = dynamic_cast<const session::SessionSource*>(&source)) {
    const auto& run = session->run();
    if (run.scenario_yaml.empty()) return std::nullopt;
    auto scenario = sim::parseScenario(run.scenario_yaml, run.scenario_path);
    if (scenario.isOk()) return scenario.value();
  }
  return std::nullopt;
}

std::unique_ptr<Stage> recognitionStage(const Source& source, const Config& config,
                                        std::uint64_t seed) {
  const std::optional<sim::Scenario> scenario = enrollmentScenario(source);
  if (!scenario || !config.getString("enrollment.store_path").empty()) {
    return std::make_unique<recognition::RecognitionStage>();
  }
  auto capture = sim::captureEnrollment(
      *scenario, static_cast<int>(config.getInt("enrollment.capture_frames")), seed);
  if (!capture.isOk()) return std::make_unique<recognition::RecognitionStage>();
  std::vector<recognition::EnrollmentFrame> frames;
  for (auto& frame : capture.value().frames) {
    frames.push_back({std::move(frame.color), std::move(frame.skeletons)});
  }
  return std::make_unique<recognition::RecognitionStage>(std::move(frames),
                                                         capture.value().person_name);
}

}  // namespace

Result<std::unique_ptr<Backend>> Backend::create(BackendOptions options) {
  if (!options.session_path.empty()) {
    auto mode = session::parseReplayMode(options.replay_mode);
    if (!mode.isOk()) return mode.status();
    auto source = session::SessionSource::open(options.session_path, mode.value());
    if (!source.isOk()) return source.status();
    const session::RecordedRun run = source.value()->run();
    Config config = options.config;
    if (options.use_recorded_config) {
      auto merged = replayConfig(run, options.config);
      if (!merged.isOk()) return merged.status();
      config = std::move(merged.value());
    }
    return createWithSource(std::move(source.value()), std::move(config),
                            options.seed.value_or(run.seed), std::move(options.extra_stages));
  }
  auto simulator =
      sim::Simulator::fromScenarioFile(options.scenario_path, options.seed, options.config);
  if (!simulator.isOk()) return simulator.status();
  const std::uint64_t seed = simulator.value()->seed();
  auto backend = createWithSource(std::move(simulator.value()), std::move(options.config), seed,
                                  std::move(options.extra_stages));
  if (backend.isOk()) backend.value()->scenario_path_ = options.scenario_path;
  return backend;
}

Result<std::unique_ptr<Backend>> Backend::createWithSource(
    std::unique_ptr<Source> source, Config config, std::uint64_t seed,
    std::vector<std::unique_ptr<Stage>> extra_stages) {
  std::unique_ptr<Backend> backend(new Backend());
  Status status =
      backend->wire(std::move(source), std::move(config), seed, std::move(extra_stages));
  if (!status.isOk()) return status;
  return backend;
}

Status Backend::wire(std::unique_ptr<Source> source, Config config, std::uint64_t seed,
                     std::vector<std::unique_ptr<Stage>> extra_stages) {
  bus_ = std::make_unique<Bus>();
  config_ = std::move(config);
  seed_ = seed;
  has_extra_stages_ = !extra_stages.empty();
  auto run = buildRun(std::move(source), config_, seed_, std::move(extra_stages));
  if (!run.isOk()) return run.status();
  commands_ = std::move(run.value().commands);
  source_ = std::move(run.value().source);
  pipeline_ = std::move(run.value().pipeline);
  return Status::ok();
}

Result<Backend::Run> Backend::buildRun(std::unique_ptr<Source> source, const Config& config,
                                       std::uint64_t seed,
                                       std::vector<std::unique_ptr<Stage>> extra_stages) {
  Run run;
  run.commands = std::make_unique<CommandQueue>();
  run.source = std::move(source);
  run.pipeline = std::make_unique<Pipeline>(*bus_, *run.source, *run.commands);
  Pipeline& pipeline = *run.pipeline;
  const std::string behavior = run.source->info().behavior;
  // Stage order is the deterministic execution order: perception, then
  // behaviour, then bookkeeping. Later modules insert their stages here.
  if (behavior == "escort") {
    pipeline.addStage(std::make_unique<perception::AttitudeStage>());
    pipeline.addStage(std::make_unique<perception::EscortPerceptionStage>());
    pipeline.addStage(std::make_unique<control::EscortStage>());
    pipeline.addStage(std::make_unique<control::GaitStage>());
  }
  if (behavior == "following") {
    pipeline.addStage(std::make_unique<perception::PeopleTrackingStage>());
    // After the people stage: the people of this scan stay out of the map.
    if (config.getBool("slammot.pipeline.enabled")) {
      pipeline.addStage(std::make_unique<perception::SlamStage>());
    }
    pipeline.addStage(recognitionStage(*run.source, config, seed));
    pipeline.addStage(std::make_unique<control::FollowingStage>());
  }
  for (auto& stage : extra_stages) pipeline.addStage(std::move(stage));
  // A mirrored backend audits its own commands; its events arrive here.
  if (!run.source->mirrorsBackend()) pipeline.addStage(std::make_unique<CommandAuditStage>());
  Status status = pipeline.connect(config, Rng(seed));
  if (!status.isOk()) return status;
  return run;
}

Status Backend::restartRefusal() const {
  if (dynamic_cast<const sim::Simulator*>(source_.get()) == nullptr) {
    return failedPrecondition("only a simulated run can be restarted; the source '" +
                              source_->info().kind + "' is not the simulator");
  }
  if (has_extra_stages_) {
    return failedPrecondition(
        "this backend runs extra stages (remote operation, recording) that a restart would lose; "
        "start it again instead");
  }
  if (running()) return failedPrecondition("stop the simulation before restarting it");
  return Status::ok();
}

struct Backend::RestartPlan::Impl {
  Run run;
  std::uint64_t seed = 0;
  std::string scenario_path;
};

Backend::RestartPlan::RestartPlan() = default;
Backend::RestartPlan::RestartPlan(RestartPlan&&) noexcept = default;
Backend::RestartPlan& Backend::RestartPlan::operator=(RestartPlan&&) noexcept = default;
Backend::RestartPlan::~RestartPlan() = default;

Result<Backend::RestartPlan> Backend::prepareRestart(const std::string& scenario_path,
                                                     std::optional<std::uint64_t> seed) {
  if (Status refused = restartRefusal(); !refused.isOk()) return refused;
  const std::string path = scenario_path.empty() ? scenario_path_ : scenario_path;
  const Config config = this->config();
  auto simulator = sim::Simulator::fromScenarioFile(path, seed, config);
  if (!simulator.isOk()) return simulator.status();
  const std::uint64_t used_seed = simulator.value()->seed();
  // The old run's stages stay subscribed while the new ones connect: what
  // the new run publishes meanwhile reaches them too, and goes with them.
  auto run = buildRun(std::move(simulator.value()), config, used_seed, {});
  if (!run.isOk()) return run.status();
  RestartPlan plan;
  plan.impl_ = std::make_unique<RestartPlan::Impl>();
  plan.impl_->run = std::move(run.value());
  plan.impl_->seed = used_seed;
  plan.impl_->scenario_path = path;
  return plan;
}

Status Backend::commitRestart(RestartPlan plan) {
  if (plan.impl_ == nullptr) return invalidArgument("an empty restart plan");
  if (running()) return failedPrecondition("stop the simulation before restarting it");
  Run& run = plan.impl_->run;
  // The pipeline refers to its source and queue: it goes first.
  pipeline_.reset();
  source_.reset();
  commands_ = std::move(run.commands);
  source_ = std::move(run.source);
  pipeline_ = std::move(run.pipeline);
  seed_ = plan.impl_->seed;
  scenario_path_ = plan.impl_->scenario_path;
  // /diagnostics reports the new run's drops, not the sum over runs.
  bus_->resetDrops();
  return Status::ok();
}

Status Backend::restart(const std::string& scenario_path, std::optional<std::uint64_t> seed) {
  auto plan = prepareRestart(scenario_path, seed);
  if (!plan.isOk()) return plan.status();
  return commitRestart(std::move(plan).value());
}

Backend::~Backend() {
  if (pipeline_) pipeline_->stopRealtime();
}

bool Backend::step() { return pipeline_->step(); }

std::uint64_t Backend::runUntil(Stamp until) {
  std::uint64_t steps = 0;
  while (now() < until && pipeline_->step()) ++steps;
  return steps;
}

Status Backend::seek(Stamp t) {
  if (running()) return failedPrecondition("pause the replay before seeking");
  return pipeline_->seekSource(t);
}

void Backend::start(double rate_factor) { pipeline_->startRealtime(rate_factor); }

void Backend::stop() { pipeline_->stopRealtime(); }

std::uint64_t Backend::sendCommand(msg::CommandKind kind, msg::CommandSource source,
                                   const std::string& issuer, const std::string& argument) {
  msg::Command command;
  command.kind = kind;
  command.source = source;
  command.issuer = issuer;
  command.argument = argument;
  if (auto forwarded = source_->forwardCommand(command)) return *forwarded;
  return commands_->submit(std::move(command));
}

bool Backend::everyParameterEditable() const {
  const auto* session = dynamic_cast<const session::SessionSource*>(source_.get());
  return session != nullptr && session->mode() == session::ReplayMode::kView;
}

Status Backend::setParameter(const std::string& key, const std::string& value_text) {
  {
    std::lock_guard<std::mutex> lock(config_mutex_);
    const ParamSpec* spec = config_.schema().find(key);
    if (spec != nullptr && !spec->live && !everyParameterEditable()) {
      return failedPrecondition("parameter '" + key +
                                "' cannot change while running; set it in a config file or with "
                                "--set before start");
    }
    Config candidate = config_;
    Status status = candidate.set(key, value_text, "parameter");
    if (!status.isOk()) return status;
  }
  // A mirrored backend decides (a network round trip, so not under the
  // lock); the local copy follows only what it took.
  if (auto forwarded = source_->forwardParameter(key, value_text)) {
    if (!forwarded->isOk()) return *forwarded;
  }
  Config updated;
  {
    std::lock_guard<std::mutex> lock(config_mutex_);
    Config next = config_;
    Status status = next.set(key, value_text, "parameter");
    if (!status.isOk()) return status;
    config_ = next;
    updated = config_;
  }
  pipeline_->applyConfig(updated);
  return Status::ok();
}

Status Backend::storeRefusal() const {
  if (!source_->mirrorsBackend()) return Status::ok();
  return failedPrecondition(
      "the enrolled users of a remote robot are in its own store: manage them there with "
      "attendant-users (deleting works from here)");
}

Result<std::vector<recognition::EnrolledUserInfo>> Backend::listEnrolledUsers() const {
  if (Status refused = storeRefusal(); !refused.isOk()) return refused;
  return attendant::listEnrolledUsers(config().getString("enrollment.store_path"));
}

Status Backend::exportEnrolledUser(const std::string& name, const std::string& file) const {
  if (Status refused = storeRefusal(); !refused.isOk()) return refused;
  return attendant::exportEnrolledUser(config().getString("enrollment.store_path"), name, file);
}

Result<std::vector<std::string>> Backend::importEnrolledUsers(const std::string& file) {
  if (Status refused = storeRefusal(); !refused.isOk()) return refused;
  return attendant::importEnrolledUsers(config().getString("enrollment.store_path"), file);
}

Config Backend::config() const {
  std::lock_guard<std::mutex> lock(config_mutex_);
  return config_;
}

}  // namespace attendant
