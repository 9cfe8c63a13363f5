// Reviewing a recorded session in the console: the timeline's play/pause,
// frame steps, speed and scrubbing drive the replaying backend, and the
// event log holds every event of the session (read from the file up
// front), so activating one seeks there. File > Re-run with current
// parameters runs the session's sensors through the stages again with the
// parameter panel's values (SessionRerun, off the GUI thread, into a
// scratch MCAP) and shows its events beside the recorded ones.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <QTimer>
#include <QVector>
#include <memory>
#include <string>

#include "backend/core/config/config.h"
#include "backend/core/status.h"
#include "widgets/event_entry.h"

namespace attendant {
class Backend;
}

namespace attendant::gui {

class ConsoleController;
class MainWindow;
class SessionRerun;

// The events, speech and behaviour-state transitions recorded in a session,
// in time order, as event-log rows. State transitions are derived from
// /behavior/state only when the session logged no "state" events itself.
Result<QVector<widgets::EventEntry>> readSessionEvents(const std::string& session_path);

// GUI thread only. `backend` must replay a session (Backend::create with a
// session_path); it is stepped here, not by the controller.
class SessionReview : public QObject {
  Q_OBJECT

 public:
  SessionReview(Backend& backend, ConsoleController& controller, MainWindow& window,
                QObject* parent = nullptr);
  ~SessionReview() override;

  // Fills the event log and the timeline's markers from the file, shows the
  // timeline and the state at the start.
  Status open(const std::string& session_path);

  // What the timeline's signals do; public for tests and the app.
  void seek(double time_s);
  void setPlaying(bool playing);
  void stepForward();
  void stepBack();
  void setSpeed(double factor);
  bool playing() const { return playing_; }
  // Seeking is possible (view mode); a re-run only plays forward.
  bool canSeek() const { return can_seek_; }

  // Starts re-running the opened session with the config in force (the
  // recorded one with the parameter panel's edits); the comparison dock
  // shows the outcome when it is done. Refused while one is going.
  Status rerunWithCurrentParameters();
  // Stops the re-run going (File > Cancel re-run): it ends within a
  // simulation step, keeps no file, and the console is back to where it was
  // before the re-run (Re-run enabled, the last comparison, if any, shown).
  void cancelRerun();
  bool rerunning() const;
  // The parameters the re-run changes from those the session was opened
  // with: "attitude.threshold 2.5 → 0.5"; empty when none.
  QString changedParameters() const;

 signals:
  // The comparison of the last re-run is shown (or it failed: !ok).
  void rerunCompared(bool ok);
  // The re-run was cancelled and has stopped.
  void rerunCancelled();

 private:
  void onRerunFinished(bool ok, const QString& message);
  void poll();
  void report(const QString& message);
  // Stops real-time playback (if any) and drains what it published.
  void halt();

  Backend& backend_;
  ConsoleController& controller_;
  MainWindow& window_;
  QTimer timer_;
  double speed_ = 1.0;
  bool playing_ = false;
  bool can_seek_ = true;
  std::string session_path_;
  QVector<widgets::EventEntry> events_;  // the session's, as read by open()
  Config opened_config_;                 // the config in force when the session was opened
  std::unique_ptr<SessionRerun> rerun_;
  std::unique_ptr<QTemporaryDir> scratch_;  // the re-runs' files, removed with the review
  int reruns_ = 0;
  QString rerun_changes_;  // changedParameters() when the running re-run started
};

}  // namespace attendant::gui
