// The Backend facade: the one API the console, the apps and the tests use.
//
// It owns the bus, the source (simulator by default), the stages and the
// configuration, and runs them deterministically (step, runUntil) or in real
// time (start, stop).
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "backend/core/config/config.h"
#include "backend/runtime/bus.h"
#include "backend/runtime/command_queue.h"
#include "backend/runtime/pipeline.h"
#include "backend/runtime/source.h"

namespace attendant {

namespace recognition {
struct EnrolledUserInfo;
}

struct BackendOptions {
  std::string scenario_path;  // a scenario YAML file for the simulator
  // A recorded session (MCAP) to replay instead of the simulator; "view"
  // shows the recorded outputs, "rerun" runs the stages again on its sensors.
  std::string session_path;
  std::string replay_mode = "view";
  // Replay only: start from the config recorded in the session and apply the
  // changes `config` makes to its defaults on top (a re-run with another
  // threshold); false uses `config` as it is.
  bool use_recorded_config = true;
  std::optional<std::uint64_t> seed;  // overrides the scenario's seed
  Config config;                      // the config in force (defaults + files + --set)
  // Stages of optional services (remote-operation safety, recording
  // bookkeeping), run after perception and behaviour, before the audit.
  std::vector<std::unique_ptr<Stage>> extra_stages;
};

// Thread-safety: all methods may be called from any thread; subscription
// callbacks run on backend threads (the caller's thread in deterministic mode).
class Backend {
 public:
  // Builds the source from the options' scenario and wires the stages.
  static Result<std::unique_ptr<Backend>> create(BackendOptions options);
  // For tests and importers: a backend over any source.
  static Result<std::unique_ptr<Backend>> createWithSource(
      std::unique_ptr<Source> source, Config config, std::uint64_t seed,
      std::vector<std::unique_ptr<Stage>> extra_stages = {});
  ~Backend();

  // Deterministic mode: one step. False when the source is exhausted.
  bool step();
  // Deterministic mode: steps until the source's time reaches `until` or the
  // source ends. Returns the number of steps taken.
  std::uint64_t runUntil(Stamp until);
  // Real-time mode at `rate_factor` x wall time; stop() joins the threads.
  void start(double rate_factor);
  void stop();
  bool running() const { return pipeline_->runningRealtime(); }
  bool finished() const { return pipeline_->finished(); }

  Stamp now() const { return source_->clock().now(); }
  // The source's clock: the time base of everything the backend publishes.
  const Clock& clock() const { return source_->clock(); }
  // Recorded sources only (view mode): publishes the state at `t` and
  // continues from there. Refused while running in real time.
  Status seek(Stamp t);
  std::uint64_t steps() const { return pipeline_->steps(); }
  SourceInfo sourceInfo() const { return source_->info(); }
  Duration tick() const { return source_->tick(); }
  std::uint64_t seed() const { return seed_; }
  // The scenario file the simulator runs; empty for other sources.
  const std::string& scenarioPath() const { return scenario_path_; }

  // Starts the simulation again: the scenario at `scenario_path` (empty:
  // the current one) with `seed` (nullopt: the scenario's own), under the
  // config in force (live edits kept). The bus and so every subscription
  // stay; the source, the stages and the command queue are new. The new run
  // is built and connected before the old one is dropped, so a scenario
  // that fails to load leaves the current run as it was. Refused while
  // running in real time (stop() first), for sources other than the
  // simulator (a replayed or mirrored backend), and for a backend created
  // with extra stages. Must not run concurrently with other calls, and
  // invalidates clock() (take the new one afterwards).
  Status restart(const std::string& scenario_path, std::optional<std::uint64_t> seed);

  // restart() in two halves, so that a console can build the new run (a
  // following scenario trains its user model for a second or more) on
  // another thread: prepareRestart loads the scenario and builds and
  // connects the new run, without touching the run in force; the plan's
  // stages are subscribed to the bus already, so the old run must not step
  // meanwhile. commitRestart puts a plan in force (quick). prepareRestart
  // may run on another thread while this one keeps calling the read-only
  // functions, stop() and running(), but never concurrently with start(),
  // step(), restart(), commitRestart() or another prepareRestart(). A plan
  // dropped without commit unsubscribes its stages.
  class RestartPlan {
   public:
    RestartPlan();
    RestartPlan(RestartPlan&&) noexcept;
    RestartPlan& operator=(RestartPlan&&) noexcept;
    ~RestartPlan();

   private:
    friend class Backend;
    struct Impl;
    std::unique_ptr<Impl> impl_;
  };
  Result<RestartPlan> prepareRestart(const std::string& scenario_path,
                                     std::optional<std::uint64_t> seed);
  // Refused (the plan dropped) if the backend runs in real time.
  Status commitRestart(RestartPlan plan);

  template <typename T>
  Subscription subscribe(Topic<T> topic, typename CallbackFor<T>::type callback) {
    return bus_->subscribe(topic, std::move(callback));
  }
  Subscription subscribeAll(ErasedCallback callback) {
    return bus_->subscribeAll(std::move(callback));
  }

  // Queues a command; it reaches the behaviour on the next step. Returns its
  // id; the answer comes on /command_reply with that id. `argument`: what
  // the kind needs (ENROLL_START: a person name; ENROLL_DELETE: a user id).
  std::uint64_t sendCommand(msg::CommandKind kind, msg::CommandSource source,
                            const std::string& issuer, const std::string& argument = {});

  // Validates and applies one parameter live. Parameters marked not live are
  // refused while the backend runs, except when it views a recorded session:
  // viewing runs no stage, so every change there is only for a re-run of it
  // (everyParameterEditable()).
  Status setParameter(const std::string& key, const std::string& value_text);
  // Viewing a recorded session (replay view mode): no stage reads the config.
  bool everyParameterEditable() const;
  Config config() const;

  // The users of the enrollment store in force (enrollment.store_path),
  // through enrolled_users.h; deleting one is the command ENROLL_DELETE. A
  // remote robot's store is on the robot: refused there.
  Result<std::vector<recognition::EnrolledUserInfo>> listEnrolledUsers() const;
  Status exportEnrolledUser(const std::string& name, const std::string& file) const;
  Result<std::vector<std::string>> importEnrolledUsers(const std::string& file);

  std::vector<msg::StageLatency> stageLatencies() const { return pipeline_->stageLatencies(); }
  LatencyStats::Summary endToEnd() const { return pipeline_->endToEnd(); }
  std::vector<msg::TopicDrops> drops() const { return bus_->drops(); }
  Bus& bus() { return *bus_; }

 private:
  // A source with its command queue and connected pipeline.
  struct Run {
    std::unique_ptr<CommandQueue> commands;
    std::unique_ptr<Source> source;
    std::unique_ptr<Pipeline> pipeline;
  };

  Backend() = default;
  Status wire(std::unique_ptr<Source> source, Config config, std::uint64_t seed,
              std::vector<std::unique_ptr<Stage>> extra_stages);
  // Wires the stages of the source's behaviour onto bus_ and connects them.
  Result<Run> buildRun(std::unique_ptr<Source> source, const Config& config, std::uint64_t seed,
                       std::vector<std::unique_ptr<Stage>> extra_stages);
  Status restartRefusal() const;
  Status storeRefusal() const;

  std::unique_ptr<Bus> bus_;
  std::unique_ptr<CommandQueue> commands_;
  std::unique_ptr<Source> source_;
  std::unique_ptr<Pipeline> pipeline_;
  mutable std::mutex config_mutex_;
  Config config_;
  std::uint64_t seed_ = 0;
  std::string scenario_path_;
  bool has_extra_stages_ = false;
};

}  // namespace attendant
