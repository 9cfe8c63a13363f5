// Feeds the main window's views from the backend and sends the operator's
// actions back: the bridge is drained on a coalescing timer (about 30 Hz),
// messages go through the adapters into the widgets, commands and parameter
// edits go to the Backend facade.
#pragma once

#include <QElapsedTimer>
#include <QMap>
#include <QObject>
#include <QSet>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>

#include "backend/recognition/fusion/fuzzy_fusion.h"
#include "gui/backend_bridge.h"
#include "gui/frame_work_meter.h"
#include "gui/gait_top_adapter.h"

namespace attendant {
class Backend;
}

namespace attendant::gui {

class CameraOverlayFeeder;
class MainWindow;
class SceneFeeder;

// GUI thread only (the backend it drives is thread-safe).
class ConsoleController : public QObject {
  Q_OBJECT

 public:
  // `backend` and `window` must outlive the controller.
  ConsoleController(Backend& backend, MainWindow& window, const QString& source_title,
                    QObject* parent = nullptr);
  ~ConsoleController() override;

  // The backend runs in real time at this factor (Pause stops it, Resume
  // restarts it); 0, the default, means the owner steps it and Pause is off.
  void setRealtimeRate(double factor);
  double realtimeRate() const { return realtime_rate_; }
  bool paused() const { return paused_; }
  // The 3D scene is updated (and rendered) at most this often, Hz; 0, the
  // default, every refresh (see SceneFeeder).
  void setSceneRate(double hz);
  // Starts the refresh timer (period in ms).
  void startRefresh(int period_ms = 33);
  // Drains the bridge and updates every view once; the timer calls it, and
  // deterministic tests call it after stepping the backend.
  void refresh();

  // Operating a remote robot: the first motion command asks the operator to
  // confirm, and a lost link (the mirror's connection_lost event) freezes the
  // views under a banner and disables the command pad until it returns.
  // The enrollment panel offers deleting users by id (the enrolled users
  // table cannot list a remote robot's store).
  void setRemote(bool remote);
  // Replaces the confirmation dialog (tests); returns whether to send.
  void setMotionConfirmation(std::function<bool(const QString& kind)> confirm) {
    confirm_motion_ = std::move(confirm);
  }

  // As if the operator pressed the button; returns the command id (0 when
  // nothing was sent). `argument`: ENROLL_START's name, ENROLL_DELETE's id.
  std::uint64_t sendCommand(const QString& kind, const QString& argument = QString());
  std::uint64_t emergencyStop();
  // Reviewing a session: the event log already holds every event of the
  // session (SessionReview), so replayed events, speech and transitions are
  // not appended again.
  void setSessionEventLog(bool preloaded) { session_event_log_ = preloaded; }
  // After a seek: the next state is the state at the new time, not a
  // transition from the state before the jump; the camera overlays are
  // emptied until the messages at the new time arrive.
  void forgetBehaviorState();
  // Around Backend::restart: before it, drops what the old run left in the
  // bridge; after it, starts every view afresh on the new run (its
  // behaviour may be the other one) and logs the restart.
  void discardPending();
  void backendRestarted(const QString& source_title);
  // GUI-thread work of the last refresh alone, ms.
  double lastRefreshMs() const { return last_refresh_ms_; }
  // GUI-thread work per frame: each refresh with the repaints it causes.
  const FrameWorkMeter& frameWork() const { return frame_work_; }

 signals:
  // The backend's reply to a command this console sent ("ENROLL_DELETE", ...).
  void commandAnswered(const QString& kind, bool accepted, const QString& reason);
  // An enrollment ended with the user stored (the store's user list changed).
  void enrollmentStored();

 private:
  void onParameterEdited(const QString& key, const QString& value_text);
  void onSaveProfile(const QString& path);
  void onLoadProfile(const QString& path);
  void onPauseToggled(bool paused);
  void syncParameters();
  void handleStates(const BridgeFrame& frame);
  void handleReplies(const BridgeFrame& frame);
  // The command's result where it was issued: the enrollment panel or the pad.
  void showResult(const QString& kind_name, bool accepted, const QString& reason);
  bool confirmFirstMotion(const QString& kind_name);
  void onLinkEvent(const msg::Event& event);

  Backend& backend_;
  MainWindow& window_;
  QString source_title_;
  BackendBridge bridge_;
  std::unique_ptr<SceneFeeder> scene_;
  double scene_rate_hz_ = 0.0;
  std::unique_ptr<CameraOverlayFeeder> overlays_;
  SoleSize sole_;  // of the config in force, for the gait's support polygon
  // The fusion's rule file, loaded here only to draw its fuzzy sets; null
  // when it cannot be loaded (the panel then stays empty).
  std::unique_ptr<recognition::FuzzyFusion> fuzzy_sets_;
  QTimer timer_;
  FrameWorkMeter frame_work_;
  QElapsedTimer since_sync_;
  QMap<std::uint64_t, QString> pending_commands_;  // id -> kind name
  // Speech already shown, by stamp (ns): a seek publishes the latest again.
  QSet<qint64> shown_speech_;
  std::shared_ptr<const msg::Diagnostics> diagnostics_;
  std::shared_ptr<const msg::FusionResult> fusion_;  // the latest decision per body
  std::shared_ptr<const msg::Skeletons> skeletons_;  // the latest, to pick a person by a click
  QString behavior_;
  QString state_;
  double last_refresh_ms_ = 0.0;
  int image_width_ = 640;
  int image_height_ = 480;
  bool paused_ = false;
  bool backend_reports_states_ = false;
  bool session_event_log_ = false;
  double realtime_rate_ = 0.0;
  bool remote_ = false;
  bool motion_confirmed_ = false;
  std::function<bool(const QString&)> confirm_motion_;
};

}  // namespace attendant::gui
