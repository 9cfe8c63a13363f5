#include "backend/runtime/pipeline.h"

#include <chrono>

#include "backend/core/logging.h"

namespace attendant {

Pipeline::Pipeline(Bus& bus, Source& source, CommandQueue& commands)
    : bus_(bus), source_(source), commands_(commands) {}

Pipeline::~Pipeline() { stopRealtime(); }

void Pipeline::addStage(std::unique_ptr<Stage> stage) {
  auto slot = std::make_unique<StageSlot>();
  any_stage_handles_commands_ = any_stage_handles_commands_ || stage->handlesCommands();
  slot->stage = std::move(stage);
  stages_.push_back(std::move(slot));
}

Status Pipeline::connect(const Config& config, const Rng& rng) {
  const auto window = static_cast<std::size_t>(config.getInt("runtime.latency_window"));
  const auto capacity = static_cast<std::size_t>(config.getInt("runtime.mailbox_capacity"));
  diagnostics_period_ = Duration::seconds(config.getDouble("runtime.diagnostics_period"));
  end_to_end_ = std::make_unique<LatencyStats>(window);
  Status status = source_.connect(bus_, commands_);
  if (!status.isOk()) return status;
  for (auto& slot : stages_) {
    slot->latency = std::make_unique<LatencyStats>(window);
    const std::string name = slot->stage->name();
    StageContext context(bus_, config, rng.fork("stage/" + name), source_.clock(), slot->wake, name,
                         capacity);
    status = slot->stage->connect(context);
    if (!status.isOk()) {
      return Status(status.code(), "stage '" + name + "': " + status.message());
    }
  }
  next_diagnostics_ = source_.clock().now() + diagnostics_period_;
  last_rate_wall_ = wall_.now();
  last_rate_sim_ = source_.clock().now();
  return Status::ok();
}

void Pipeline::publishCommands() {
  for (msg::Command command : commands_.drain()) {
    command.stamp = source_.clock().now();
    const std::uint64_t id = command.id;
    bus_.publish(topics::kCommand, std::move(command));
    if (!any_stage_handles_commands_) {
      // Nothing would answer: say so rather than leave the issuer waiting.
      bus_.publish(topics::kCommandReply,
                   msg::CommandReply{id, false,
                                     "no behaviour is running: the source '" + source_.info().kind +
                                         "' drives no robot",
                                     "none"});
    }
  }
}

bool Pipeline::advanceSource() {
  std::lock_guard<std::mutex> lock(source_mutex_);
  publishCommands();
  if (!source_.step(bus_)) {
    finished_ = true;
    return false;
  }
  const std::uint64_t tick = tick_seq_.fetch_add(1) + 1;
  tick_wall_ns_[tick % kTickRing].store(wall_.now().ns());
  ++steps_;
  maybePublishDiagnostics();
  return true;
}

void Pipeline::runStage(std::size_t index, std::uint64_t tick_seen) {
  StageSlot& slot = *stages_[index];
  const Stamp start = wall_.now();
  {
    std::lock_guard<std::mutex> lock(slot.mutex);
    slot.stage->update(source_.clock().now());
  }
  const Stamp end = wall_.now();
  slot.latency->record(end - start);
  // The last stage is where commands to the robot leave: sensor-to-command latency.
  if (index + 1 == stages_.size() && tick_seen > last_measured_tick_.load()) {
    last_measured_tick_ = tick_seen;
    end_to_end_->record(end - Stamp::fromNanoseconds(tick_wall_ns_[tick_seen % kTickRing].load()));
  }
}

Status Pipeline::seekSource(Stamp t) {
  std::lock_guard<std::mutex> lock(source_mutex_);
  return source_.seek(bus_, t);
}

bool Pipeline::step() {
  if (!advanceSource()) return false;
  const std::uint64_t tick = tick_seq_.load();
  for (std::size_t i = 0; i < stages_.size(); ++i) runStage(i, tick);
  return true;
}

void Pipeline::maybePublishDiagnostics() {
  // The mirrored backend's own diagnostics arrive instead.
  if (source_.mirrorsBackend()) return;
  const Stamp now = source_.clock().now();
  if (now < next_diagnostics_) return;
  next_diagnostics_ = now + diagnostics_period_;
  msg::Diagnostics diagnostics;
  diagnostics.header.stamp = now;
  diagnostics.stages = stageLatencies();
  const auto e2e = end_to_end_->summary();
  diagnostics.end_to_end_p50_ms = e2e.p50_ms;
  diagnostics.end_to_end_p99_ms = e2e.p99_ms;
  diagnostics.drops = bus_.drops();
  const Stamp wall_now = wall_.now();
  const double wall_elapsed = (wall_now - last_rate_wall_).toSeconds();
  if (wall_elapsed > 0.0) {
    diagnostics.step_rate_hz = static_cast<double>(steps_.load() - last_rate_steps_) / wall_elapsed;
    diagnostics.real_time_factor = (now - last_rate_sim_).toSeconds() / wall_elapsed;
  }
  last_rate_wall_ = wall_now;
  last_rate_steps_ = steps_.load();
  last_rate_sim_ = now;
  bus_.publish(topics::kDiagnostics, std::move(diagnostics));
}

std::vector<msg::StageLatency> Pipeline::stageLatencies() const {
  std::vector<msg::StageLatency> out;
  for (const auto& slot : stages_) {
    if (!slot->latency) continue;
    const auto summary = slot->latency->summary();
    out.push_back({slot->stage->name(), summary.p50_ms, summary.p99_ms, summary.count});
  }
  return out;
}

void Pipeline::applyConfig(const Config& config) {
  for (auto& slot : stages_) {
    std::lock_guard<std::mutex> lock(slot->mutex);
    slot->stage->applyConfig(config);
  }
}

void Pipeline::startRealtime(double rate_factor) {
  if (realtime_running_.exchange(true)) return;
  stop_requested_ = false;
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    stages_[i]->worker = std::thread([this, i] { realtimeStageLoop(i); });
  }
  source_worker_ = std::thread([this, rate_factor] { realtimeSourceLoop(rate_factor); });
}

void Pipeline::stopRealtime() {
  if (!realtime_running_.load()) return;
  stop_requested_ = true;
  for (auto& slot : stages_) slot->wake->notify();
  if (source_worker_.joinable()) source_worker_.join();
  for (auto& slot : stages_) {
    if (slot->worker.joinable()) slot->worker.join();
  }
  realtime_running_ = false;
}

void Pipeline::realtimeSourceLoop(double rate_factor) {
  const Stamp wall_start = wall_.now();
  const Stamp sim_start = source_.clock().now();
  while (!stop_requested_.load()) {
    if (!advanceSource()) break;
    // A mirroring source waits for its backend's messages itself.
    if (source_.mirrorsBackend()) continue;
    // Sleep until the wall time that corresponds to the new simulated time.
    const double sim_elapsed = (source_.clock().now() - sim_start).toSeconds();
    const Stamp wake_at = wall_start + Duration::seconds(sim_elapsed / rate_factor);
    const Duration wait = wake_at - wall_.now();
    if (wait > Duration()) std::this_thread::sleep_for(std::chrono::nanoseconds(wait.ns()));
  }
}

void Pipeline::realtimeStageLoop(std::size_t index) {
  StageSlot& slot = *stages_[index];
  std::uint64_t seen = 0;
  // Stages also run on a timeout so time-driven logic (timers, lost-target
  // searches) advances when no input arrives.
  const auto timeout = std::chrono::nanoseconds(source_.tick().ns());
  while (!stop_requested_.load()) {
    slot.wake->waitFor(timeout, &seen);
    if (stop_requested_.load()) break;
    runStage(index, tick_seq_.load());
  }
}

}  // namespace attendant
