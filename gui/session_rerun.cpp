#include "gui/session_rerun.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "backend/io/session/mcap_reader.h"
// The session writer has a method named `emit`, Qt's keyword macro.
#pragma push_macro("emit")
#undef emit
#include "backend/io/session/session_recorder.h"
#pragma pop_macro("emit")
#include "backend/io/session/session_source.h"
#include "backend/runtime/backend.h"
#include "gui/session_review.h"

namespace attendant::gui {
namespace {

constexpr int kPollMs = 100;

Status cancelledStatus() { return failedPrecondition("the re-run was cancelled"); }

// What the re-run's file says about itself: the recorded run's scenario
// (so it can be re-run again), the re-run's own config, seed and source.
Result<session::SessionDescription> describe(const std::string& session_path, Backend& backend) {
  auto reader = mcap::McapReader::open(session_path);
  if (!reader.isOk()) return reader.status();
  auto run = session::readRecordedRun(*reader.value());
  if (!run.isOk()) return run.status();
  session::SessionDescription description;
  description.config_yaml = backend.config().toYaml();
  description.scenario_path = run->scenario_path;
  description.scenario_yaml = run->scenario_yaml;
  description.seed = backend.seed();
  const SourceInfo info = backend.sourceInfo();
  description.source = info.kind + ": " + info.description;
  description.behavior = info.behavior;
  description.tick_ns = backend.tick().ns();
  return description;
}

}  // namespace

SessionRerun::SessionRerun(QObject* parent) : QObject(parent) {
  connect(&timer_, &QTimer::timeout, this, &SessionRerun::poll);
}

SessionRerun::~SessionRerun() {
  timer_.stop();
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

Status SessionRerun::start(const std::string& session_path, const Config& config,
                           std::uint64_t seed, const std::string& output_path) {
  if (running()) return failedPrecondition("a re-run is already going; wait for it or cancel it");
  output_path_ = output_path;
  progress_ = 0.0;
  events_.clear();
  cancel_ = false;
  cancelled_ = false;
  done_ = false;
  worker_ = std::thread(&SessionRerun::work, this, session_path, config, seed);
  timer_.start(kPollMs);
  return Status::ok();
}

void SessionRerun::cancel() {
  if (running()) cancel_ = true;
}

void SessionRerun::work(std::string session_path, Config config, std::uint64_t seed) {
  const std::string partial = output_path_ + kPartialSuffix;
  const auto run = [&]() -> Status {
    BackendOptions options;
    options.session_path = session_path;
    options.replay_mode = "rerun";
    options.use_recorded_config = false;  // `config` is the whole config in force
    options.seed = seed;
    options.config = std::move(config);
    auto created = Backend::create(std::move(options));
    if (!created.isOk()) return created.status();
    if (cancel_) return cancelledStatus();
    Backend& backend = *created.value();
    auto recorder_options = session::RecorderOptions::fromConfig(backend.config());
    if (!recorder_options.isOk()) return recorder_options.status();
    // Stepped, not real time: wait for the writer rather than drop anything.
    recorder_options->lossless = true;
    auto description = describe(session_path, backend);
    if (!description.isOk()) return description.status();
    auto recorder = session::SessionRecorder::start(backend.bus(), backend.clock(), partial,
                                                    recorder_options.value(), description.value());
    if (!recorder.isOk()) return recorder.status();
    const Stamp start = backend.now();
    const double duration = std::max(1e-9, backend.sourceInfo().duration.toSeconds());
    while (!cancel_ && backend.step()) {
      progress_ = std::clamp((backend.now() - start).toSeconds() / duration, 0.0, 1.0);
    }
    const Status stopped = recorder.value()->stop();
    if (cancel_) return cancelledStatus();
    if (!stopped.isOk()) return stopped;
    // Read back here, not on the GUI thread: a long session takes a while.
    auto events = readSessionEvents(partial);
    if (!events.isOk()) return events.status();
    if (cancel_) return cancelledStatus();
    std::error_code renamed;
    std::filesystem::rename(partial, output_path_, renamed);
    if (renamed) {
      return internalError("the re-run's recording could not be renamed to '" + output_path_ +
                           "': " + renamed.message());
    }
    events_ = std::move(events.value());
    return Status::ok();
  };
  const Status status = run();
  if (!status.isOk()) {
    // Whatever was written is incomplete or unwanted.
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
  }
  {
    std::lock_guard<std::mutex> lock(result_mutex_);
    result_ = status;
  }
  cancelled_ = !status.isOk() && cancel_;
  done_ = true;
}

void SessionRerun::poll() {
  if (!done_) {
    emit progressed(progress_.load());
    return;
  }
  timer_.stop();
  worker_.join();
  Status status;
  {
    std::lock_guard<std::mutex> lock(result_mutex_);
    status = result_;
  }
  if (status.isOk()) {
    progress_ = 1.0;
    emit progressed(1.0);
  }
  emit finished(status.isOk(), QString::fromStdString(status.message()));
}

}  // namespace attendant::gui
