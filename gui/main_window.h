// The console's main window: every view in its own dock, the layout saved
// and restored, a reset-layout action, and the diagnostics in the status bar.
// It only arranges views; ConsoleController feeds them.
#pragma once

#include <QByteArray>
#include <QMainWindow>
#include <QStringList>

class QAction;
class QDockWidget;
class QLabel;
class QProgressBar;
class QSettings;
class QToolButton;

namespace attendant::widgets {
class AttitudeMonitorView;
class BehaviorView;
class CameraView;
class CommandPad;
class DiagnosticsBar;
class EnrolledUsersPanel;
class EnrollmentPanel;
class EventLogView;
class GaitView;
class MembershipPanel;
class ParameterPanel;
class RecognitionView;
class Scene3dView;
class SessionComparisonView;
class SimulationControls;
class TimelineWidget;
}  // namespace attendant::widgets

namespace attendant::gui {

// GUI thread only.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Restores the layout saved in `settings` (if any) and saves it there on
  // close. Without settings the default layout stays and nothing is saved.
  void useLayoutSettings(QSettings* settings);
  void resetLayout();
  void setSourceTitle(const QString& title);
  // A red banner above the camera view (the link to a remote robot is
  // down); an empty text hides it.
  void setConnectionBanner(const QString& text);
  QString connectionBanner() const;
  // Shows the views of a behaviour and hides those of the other (attitude
  // and gait for escort, recognition and enrollment for following), and brings the main
  // one to the front of its tab group.
  void showViewsFor(const QString& behavior);
  // Shows the dock of that object name and brings it to the front of its tab
  // group, now and again after every showViewsFor(), whose choice it
  // overrides (--raise-dock). False when there is no such dock.
  bool raiseDock(const QString& object_name);

  widgets::CameraView* cameraView() const { return camera_; }
  widgets::CameraView* depthView() const { return depth_; }
  widgets::BehaviorView* behaviorView() const { return behavior_; }
  widgets::EventLogView* eventLog() const { return events_; }
  widgets::CommandPad* commandPad() const { return pad_; }
  widgets::ParameterPanel* parameterPanel() const { return parameters_; }
  widgets::AttitudeMonitorView* attitudeView() const { return attitude_; }
  widgets::DiagnosticsBar* diagnosticsBar() const { return diagnostics_; }
  widgets::RecognitionView* recognitionView() const { return recognition_; }
  widgets::MembershipPanel* membershipPanel() const { return membership_; }
  widgets::GaitView* gaitView() const { return gait_; }
  widgets::EnrollmentPanel* enrollmentPanel() const { return enrollment_; }
  // Under the enrollment panel, in the same dock.
  widgets::EnrolledUsersPanel* enrolledUsersPanel() const { return users_; }
  widgets::Scene3dView* sceneView() const { return scene_; }
  QAction* pauseAction() const { return pause_; }
  // Simulation > Step and Restart, and the same in the simulation tool bar
  // (scenario, seed, pause state), which follows pauseAction().
  QAction* stepAction() const { return step_; }
  QAction* restartAction() const { return restart_; }
  widgets::SimulationControls* simulationControls() const { return simulation_; }
  // File > Record session (checkable; ConsoleRecorder acts on it).
  QAction* recordAction() const { return record_; }
  // The review timeline: a dock shown only while a session is reviewed.
  widgets::TimelineWidget* timeline() const { return timeline_; }
  // Reviewing a recorded session: shows the timeline dock (also after Reset
  // layout) and disables recording.
  void setReviewMode(bool review);
  // File > Re-run with current parameters (review only; SessionReview acts on it).
  QAction* rerunAction() const { return rerun_; }
  // File > Cancel re-run, also a button in the status bar while a re-run
  // goes (SessionReview acts on it).
  QAction* cancelRerunAction() const { return cancel_rerun_; }
  QToolButton* cancelRerunButton() const { return cancel_rerun_button_; }
  // A re-run is going: Re-run disabled, Cancel re-run enabled and shown
  // with the re-run's progress bar.
  void setRerunning(bool running);
  void setRerunProgress(double fraction);  // 0..1
  QProgressBar* rerunProgressBar() const { return rerun_progress_; }
  // A re-run's events beside the original's: a dock hidden until a
  // comparison is shown (review only).
  widgets::SessionComparisonView* comparisonView() const { return comparison_; }
  void showComparison();

 signals:
  void pauseToggled(bool paused);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  QDockWidget* addDock(const QString& object_name, const QString& title, QWidget* content,
                       Qt::DockWidgetArea area);
  void buildMenus();

  widgets::CameraView* camera_;
  QLabel* banner_;
  widgets::CameraView* depth_;
  widgets::BehaviorView* behavior_;
  widgets::EventLogView* events_;
  widgets::CommandPad* pad_;
  widgets::ParameterPanel* parameters_;
  widgets::AttitudeMonitorView* attitude_;
  widgets::DiagnosticsBar* diagnostics_;
  widgets::RecognitionView* recognition_;
  widgets::MembershipPanel* membership_;
  widgets::GaitView* gait_;
  widgets::EnrollmentPanel* enrollment_;
  widgets::EnrolledUsersPanel* users_;
  widgets::Scene3dView* scene_ = nullptr;
  widgets::TimelineWidget* timeline_;
  widgets::SimulationControls* simulation_;
  QDockWidget* timeline_dock_ = nullptr;  // not in docks_: hidden for live runs
  widgets::SessionComparisonView* comparison_;
  QDockWidget* comparison_dock_ = nullptr;  // not in docks_: hidden until a re-run is compared
  bool comparison_shown_ = false;
  QAction* pause_ = nullptr;
  QAction* step_ = nullptr;
  QAction* restart_ = nullptr;
  QAction* record_ = nullptr;
  QAction* rerun_ = nullptr;
  QAction* cancel_rerun_ = nullptr;
  QToolButton* cancel_rerun_button_ = nullptr;
  QProgressBar* rerun_progress_ = nullptr;
  bool review_ = false;
  bool rerunning_ = false;
  QString shown_behavior_;    // the last one shown, for Reset layout
  QStringList raised_docks_;  // raiseDock()'s, in order: the last of a tab group is in front
  QList<QDockWidget*> docks_;
  QByteArray default_state_;
  QSettings* settings_ = nullptr;
  bool sized_ = false;     // the default dock sizes were applied (first show)
  bool restored_ = false;  // a saved layout was restored instead
};

}  // namespace attendant::gui
