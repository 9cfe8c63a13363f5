// Re-running a recorded session off the GUI thread: a backend of its own
// replays the session's sensors and commands through the stages
// (ReplayMode::kRerun) with a given config, as fast as it can
// (deterministic steps), and records everything it publishes to an MCAP
// file, as `attendant-backend --session F --replay rerun --record OUT` does,
// then reads the events back from that file (readSessionEvents). The GUI
// polls the progress on a timer; no signal crosses threads.
// The recording goes to OUT + kPartialSuffix and is renamed to OUT only when
// the re-run is complete, so OUT never names a half-written file: a
// cancelled or failed re-run removes what it wrote.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <QVector>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "backend/core/config/config.h"
#include "backend/core/status.h"
#include "widgets/event_entry.h"

namespace attendant::gui {

inline constexpr const char* kPartialSuffix = ".partial";

// GUI thread only (the worker it starts touches nothing of Qt).
class SessionRerun : public QObject {
  Q_OBJECT

 public:
  explicit SessionRerun(QObject* parent = nullptr);
  // Cancels a re-run still going and waits for its worker.
  ~SessionRerun() override;

  // Re-runs `session_path` with `config` as it is (not merged over the
  // recorded one) and `seed`, recording into `output_path` (its directory
  // must exist). Refused while a re-run is going. Errors (a bad file, a
  // config the session's stages refuse) come with finished().
  Status start(const std::string& session_path, const Config& config, std::uint64_t seed,
               const std::string& output_path);
  // Asks the worker to stop; returns at once. It stops after the simulation
  // step it is in (one tick, milliseconds), removes its partial output, and
  // finished(false, ...) follows with cancelled() true. A no-op when no
  // re-run is going.
  void cancel();
  bool running() const { return worker_.joinable(); }
  // cancel() was called on the re-run going now (it is winding down).
  bool cancelling() const { return running() && cancel_.load(); }
  // The last re-run ended because it was cancelled (valid after finished()).
  bool cancelled() const { return cancelled_.load(); }
  // 0..1 of the recorded duration re-run so far.
  double progress() const { return progress_.load(); }
  QString outputPath() const { return QString::fromStdString(output_path_); }
  // The re-run's events as the event log shows them; valid after finished(true).
  const QVector<widgets::EventEntry>& events() const { return events_; }

 signals:
  void progressed(double fraction);
  // ok: `output_path` is complete; otherwise `message` says why not, and
  // nothing is left at `output_path` (nor at its partial name).
  void finished(bool ok, const QString& message);

 private:
  void work(std::string session_path, Config config, std::uint64_t seed);
  void poll();

  std::thread worker_;
  std::atomic<double> progress_{0.0};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> done_{false};
  std::atomic<bool> cancelled_{false};  // set by the worker before done_
  std::mutex result_mutex_;
  Status result_;                        // the worker's outcome, read after done_
  QVector<widgets::EventEntry> events_;  // written by the worker before done_
  std::string output_path_;
  QTimer timer_;
};

}  // namespace attendant::gui
