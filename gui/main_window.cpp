#include "gui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "gui/command_catalog.h"
#include "widgets/attitude_monitor_view.h"
#include "widgets/behavior_view.h"
#include "widgets/camera_view.h"
#include "widgets/command_pad.h"
#include "widgets/diagnostics_bar.h"
#include "widgets/enrolled_users_panel.h"
#include "widgets/enrollment_panel.h"
#include "widgets/event_log_view.h"
#include "widgets/gait_view.h"
#include "widgets/membership_panel.h"
#include "widgets/parameter_panel.h"
#include "widgets/recognition_view.h"
#include "widgets/scene3d_view.h"
#include "widgets/session_comparison_view.h"
#include "widgets/simulation_controls.h"
#include "widgets/timeline_widget.h"

namespace attendant::gui {
namespace {

constexpr char kGeometryKey[] = "layout/geometry";
constexpr char kStateKey[] = "layout/state";
constexpr int kLayoutVersion = 5;       // bump when docks are added or renamed
constexpr int kComparisonHeight = 300;  // px, the re-run comparison dock when first shown

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      camera_(new widgets::CameraView(tr("Camera"), this)),
      banner_(new QLabel(this)),
      depth_(new widgets::CameraView(tr("Depth"), this)),
      behavior_(new widgets::BehaviorView(this)),
      events_(new widgets::EventLogView(this)),
      pad_(new widgets::CommandPad(consoleCommands(), this)),
      parameters_(new widgets::ParameterPanel(this)),
      attitude_(new widgets::AttitudeMonitorView(this)),
      diagnostics_(new widgets::DiagnosticsBar(this)),
      recognition_(new widgets::RecognitionView(this)),
      membership_(new widgets::MembershipPanel(this)),
      gait_(new widgets::GaitView(this)),
      enrollment_(new widgets::EnrollmentPanel(this)),
      users_(new widgets::EnrolledUsersPanel(this)),
      timeline_(new widgets::TimelineWidget(this)),
      simulation_(new widgets::SimulationControls(this)),
      comparison_(new widgets::SessionComparisonView(this)) {
  setObjectName("attendantMainWindow");
  setWindowTitle(tr("Attendant console"));
  setDockNestingEnabled(true);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  camera_->setObjectName("cameraView");
  depth_->setObjectName("depthView");

  // The colour camera is the central view (a main window needs one); every
  // other view is a dock that can be moved, floated, closed and restored.
  auto* central = new QWidget(this);
  auto* central_layout = new QVBoxLayout(central);
  central_layout->setContentsMargins(0, 0, 0, 0);
  central_layout->setSpacing(0);
  banner_->setObjectName("connectionBanner");
  banner_->setAlignment(Qt::AlignCenter);
  banner_->setWordWrap(true);
  banner_->setStyleSheet(
      "QLabel#connectionBanner { background: #b71c1c; color: white; font-weight: bold; "
      "padding: 6px; }");
  banner_->hide();
  central_layout->addWidget(banner_);
  central_layout->addWidget(camera_, 1);
  setCentralWidget(central);
  QDockWidget* depth = addDock("depthDock", tr("Depth"), depth_, Qt::RightDockWidgetArea);
  QDockWidget* behavior =
      addDock("behaviorDock", tr("Behaviour"), behavior_, Qt::RightDockWidgetArea);
  QDockWidget* parameters =
      addDock("parameterDock", tr("Parameters"), parameters_, Qt::RightDockWidgetArea);
  // The scores per person above the fuzzy sets their inputs fall in.
  auto* recognition_pane = new QSplitter(Qt::Vertical, this);
  recognition_pane->addWidget(recognition_);
  recognition_pane->addWidget(membership_);
  recognition_pane->setStretchFactor(0, 1);
  recognition_pane->setStretchFactor(1, 1);
  QDockWidget* recognition =
      addDock("recognitionDock", tr("Recognition"), recognition_pane, Qt::RightDockWidgetArea);
  // Enrolling a person above the users already enrolled.
  auto* enrollment_pane = new QSplitter(Qt::Vertical, this);
  enrollment_pane->addWidget(enrollment_);
  enrollment_pane->addWidget(users_);
  enrollment_pane->setStretchFactor(0, 3);
  enrollment_pane->setStretchFactor(1, 2);
  QDockWidget* enrollment =
      addDock("enrollmentDock", tr("Enrollment"), enrollment_pane, Qt::RightDockWidgetArea);
  QDockWidget* commands = addDock("commandDock", tr("Commands"), pad_, Qt::RightDockWidgetArea);
  QDockWidget* attitude =
      addDock("attitudeDock", tr("Attitude monitor"), attitude_, Qt::BottomDockWidgetArea);
  QDockWidget* gait = addDock("gaitDock", tr("Gait"), gait_, Qt::BottomDockWidgetArea);
  QDockWidget* events = addDock("eventDock", tr("Events"), events_, Qt::BottomDockWidgetArea);
  scene_ = new widgets::Scene3dView(this);
  QDockWidget* scene = addDock("sceneDock", tr("3D scene"), scene_, Qt::RightDockWidgetArea);

  splitDockWidget(depth, behavior, Qt::Horizontal);
  splitDockWidget(depth, commands, Qt::Vertical);
  // The 3D scene in front of the depth image it is built from.
  tabifyDockWidget(depth, scene);
  scene->raise();
  tabifyDockWidget(behavior, parameters);
  tabifyDockWidget(behavior, recognition);
  tabifyDockWidget(recognition, enrollment);
  behavior->raise();
  splitDockWidget(attitude, events, Qt::Horizontal);
  tabifyDockWidget(attitude, gait);
  attitude->raise();
  // Under the bottom views, across the camera's width; hidden until a session is reviewed.
  timeline_dock_ = new QDockWidget(tr("Timeline"), this);
  timeline_dock_->setObjectName("timelineDock");
  timeline_dock_->setWidget(timeline_);
  timeline_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, timeline_dock_, Qt::Vertical);
  timeline_dock_->hide();
  // Above the timeline, across the width: a side-by-side table needs it.
  comparison_dock_ = new QDockWidget(tr("Re-run comparison"), this);
  comparison_dock_->setObjectName("comparisonDock");
  comparison_dock_->setWidget(comparison_);
  comparison_->setObjectName("sessionComparison");
  addDockWidget(Qt::BottomDockWidgetArea, comparison_dock_, Qt::Vertical);
  comparison_dock_->hide();

  auto* simulation_bar = addToolBar(tr("Simulation"));
  simulation_bar->setObjectName("simulationToolBar");
  simulation_bar->setMovable(false);
  simulation_bar->addWidget(simulation_);

  statusBar()->addPermanentWidget(diagnostics_, 1);
  buildMenus();
  // The re-run's progress and its Cancel, at the status bar's left (the
  // diagnostics take the rest, messages too), only while a re-run goes.
  rerun_progress_ = new QProgressBar(this);
  rerun_progress_->setObjectName("rerunProgress");
  rerun_progress_->setRange(0, 100);
  rerun_progress_->setFormat(tr("re-run %p %"));
  rerun_progress_->setMaximumWidth(160);
  rerun_progress_->hide();
  cancel_rerun_button_ = new QToolButton(this);
  cancel_rerun_button_->setObjectName("cancelRerunButton");
  cancel_rerun_button_->setDefaultAction(cancel_rerun_);
  cancel_rerun_button_->hide();
  statusBar()->insertPermanentWidget(0, rerun_progress_);
  statusBar()->insertPermanentWidget(1, cancel_rerun_button_);
  resize(1600, 1000);
  default_state_ = saveState(kLayoutVersion);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (sized_) return;
  sized_ = true;
  if (restored_) return;
  // Dock sizes only take effect once the window has its geometry; the
  // default layout (for Reset layout) is taken once they are applied.
  auto dock = [this](const char* name) { return findChild<QDockWidget*>(name); };
  resizeDocks({dock("depthDock"), dock("behaviorDock")}, {400, 400}, Qt::Horizontal);
  resizeDocks({dock("depthDock"), dock("commandDock")}, {300, 420}, Qt::Vertical);
  resizeDocks({dock("attitudeDock"), dock("eventDock")}, {560, 420}, Qt::Horizontal);
  resizeDocks({dock("attitudeDock")}, {330}, Qt::Vertical);
  QTimer::singleShot(0, this, [this] { default_state_ = saveState(kLayoutVersion); });
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addDock(const QString& object_name, const QString& title, QWidget* content,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(object_name);
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  addDockWidget(area, dock);
  docks_.append(dock);
  return dock;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  record_ = file->addAction(tr("&Record session\u2026"));
  record_->setObjectName("recordAction");
  record_->setCheckable(true);
  record_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  rerun_ = file->addAction(tr("Re-run with current &parameters\u2026"));
  rerun_->setObjectName("rerunAction");
  rerun_->setToolTip(
      tr("Run the session's sensors through the stages again with the parameter panel's values "
         "and compare the events with the recorded ones"));
  rerun_->setEnabled(false);
  cancel_rerun_ = file->addAction(tr("&Cancel re-run"));
  cancel_rerun_->setObjectName("cancelRerunAction");
  cancel_rerun_->setToolTip(tr("Stop the re-run going; nothing of it is kept"));
  cancel_rerun_->setEnabled(false);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QMainWindow::close);

  QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
  pause_ = simulation->addAction(tr("&Pause"));
  pause_->setCheckable(true);
  pause_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
  connect(pause_, &QAction::toggled, this, &MainWindow::pauseToggled);
  // The tool bar's Pause button is the same switch as the menu's.
  connect(pause_, &QAction::toggled, simulation_, &widgets::SimulationControls::setPaused);
  connect(simulation_, &widgets::SimulationControls::pauseToggled, pause_, &QAction::setChecked);
  step_ = simulation->addAction(tr("&Step"));
  step_->setObjectName("stepAction");
  step_->setShortcut(QKeySequence(Qt::Key_F6));
  connect(step_, &QAction::triggered, simulation_, &widgets::SimulationControls::stepRequested);
  restart_ = simulation->addAction(tr("&Restart"));
  restart_->setObjectName("restartAction");
  restart_->setShortcut(QKeySequence(Qt::Key_F5));
  connect(restart_, &QAction::triggered, simulation_->restartButton(), &QPushButton::click);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : docks_) view->addAction(dock->toggleViewAction());
  view->addSeparator();
  QAction* reset = view->addAction(tr("&Reset layout"));
  reset->setObjectName("resetLayoutAction");
  connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
}

void MainWindow::useLayoutSettings(QSettings* settings) {
  settings_ = settings;
  if (settings_ == nullptr) return;
  const QByteArray geometry = settings_->value(kGeometryKey).toByteArray();
  if (!geometry.isEmpty()) restoreGeometry(geometry);
  const QByteArray state = settings_->value(kStateKey).toByteArray();
  if (state.isEmpty()) return;
  restored_ = restoreState(state, kLayoutVersion);
  if (!restored_) resetLayout();
  timeline_dock_->setVisible(review_);  // a layout saved while reviewing
  comparison_dock_->setVisible(review_ && comparison_shown_);
}

void MainWindow::resetLayout() {
  for (QDockWidget* dock : docks_) {
    dock->setFloating(false);
    dock->show();
  }
  restoreState(default_state_, kLayoutVersion);
  timeline_dock_->setFloating(false);
  timeline_dock_->setVisible(review_);
  comparison_dock_->setFloating(false);
  comparison_dock_->setVisible(review_ && comparison_shown_);
  if (!shown_behavior_.isEmpty()) showViewsFor(shown_behavior_);
  statusBar()->showMessage(tr("layout reset"), 3000);
}

void MainWindow::setConnectionBanner(const QString& text) {
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
}

QString MainWindow::connectionBanner() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

void MainWindow::setSourceTitle(const QString& title) {
  setWindowTitle(tr("Attendant console \u2014 %1").arg(title));
}

void MainWindow::setReviewMode(bool review) {
  review_ = review;
  timeline_dock_->setVisible(review);
  record_->setEnabled(!review);
  rerun_->setEnabled(review && !rerunning_);
  if (!review) comparison_dock_->hide();
  // Enrollment captures the person in front of a live camera; a replayed
  // session has no one to capture (its user model is fixed by the recording).
  enrollment_->setEnabled(!review);
  enrollment_->setToolTip(review ? tr("Enrollment needs a live robot or the simulator, not a "
                                      "recorded session")
                                 : QString());
}

void MainWindow::setRerunning(bool running) {
  rerunning_ = running;
  rerun_->setEnabled(review_ && !running);
  cancel_rerun_->setEnabled(running);
  cancel_rerun_button_->setVisible(running);
  rerun_progress_->setValue(0);
  rerun_progress_->setVisible(running);
}

void MainWindow::setRerunProgress(double fraction) {
  rerun_progress_->setValue(static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0)));
}

void MainWindow::showComparison() {
  const bool first = !comparison_shown_;
  comparison_shown_ = true;
  comparison_dock_->show();
  comparison_dock_->raise();
  // Room for a dozen rows the first time; later the operator's size stays.
  if (first && !comparison_dock_->isFloating()) {
    resizeDocks({comparison_dock_}, {kComparisonHeight}, Qt::Vertical);
  }
}

void MainWindow::showViewsFor(const QString& behavior) {
  shown_behavior_ = behavior;
  // Views of what only one behaviour publishes (the base robot has no
  // attitude monitor or gait; the escort recognises no one) are hidden for
  // the other; View > Reset layout applies this again.
  const bool escort = behavior == "escort";
  const bool following = behavior == "following";
  if (escort || following) {
    for (const char* name : {"attitudeDock", "gaitDock"}) {
      if (auto* dock = findChild<QDockWidget*>(name)) dock->setVisible(escort);
    }
    for (const char* name : {"recognitionDock", "enrollmentDock"}) {
      if (auto* dock = findChild<QDockWidget*>(name)) dock->setVisible(following);
    }
  }
  const QString front = following ? "recognitionDock" : escort ? "attitudeDock" : QString();
  if (auto* widget = findChild<QDockWidget*>(front)) widget->raise();
  for (const QString& name : raised_docks_) {
    if (auto* dock = findChild<QDockWidget*>(name)) {
      dock->show();
      dock->raise();
    }
  }
}

bool MainWindow::raiseDock(const QString& object_name) {
  auto* dock = findChild<QDockWidget*>(object_name);
  if (dock == nullptr) return false;
  raised_docks_.removeAll(object_name);
  raised_docks_.append(object_name);
  dock->show();
  dock->raise();
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (settings_ != nullptr) {
    settings_->setValue(kGeometryKey, saveGeometry());
    settings_->setValue(kStateKey, saveState(kLayoutVersion));
    settings_->sync();
  }
  event->accept();
}

}  // namespace attendant::gui
