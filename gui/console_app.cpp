#include "gui/console_app.h"

#include <QApplication>
#include <QFile>
#include <QSettings>
#include <QSurfaceFormat>
#include <iostream>
#include <memory>

#include "backend/core/config/config_sources.h"
#include "backend/core/logging.h"
#include "backend/runtime/backend.h"
#include "gui/console_controller.h"
#include "gui/console_options.h"
#include "gui/console_recorder.h"
#include "gui/dock_names.h"
#include "gui/enrolled_users_controller.h"
#include "gui/main_window.h"
#include "gui/remote_connection.h"
#include "gui/screenshot_runner.h"
#include "gui/session_review.h"
#include "gui/simulation_controller.h"
#include "widgets/scene3d_view.h"
#include "widgets/timeline_widget.h"

// Q_INIT_RESOURCE must be used outside any namespace.
static void initConsoleResources() { Q_INIT_RESOURCE(console); }

namespace attendant::gui {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitUnreachable = 1;  // a remote backend that does not answer

Result<std::unique_ptr<Backend>> createEmbeddedBackend(const ConsoleOptions& options,
                                                       const Config& config) {
  BackendOptions backend_options;
  backend_options.scenario_path = options.scenario;
  backend_options.session_path = options.session;
  backend_options.replay_mode = options.replay;
  backend_options.seed = options.seed;
  backend_options.config = config;
  return Backend::create(std::move(backend_options));
}

}  // namespace

void applyConsoleTheme() {
  initConsoleResources();
  QFile style(":/console/dark.qss");
  if (style.open(QIODevice::ReadOnly)) {
    qApp->setStyleSheet(QString::fromUtf8(style.readAll()));
  }
}

int runConsole(int argc, char** argv) {
  ConsoleOptions options;
  if (auto exit_code = parseConsoleOptions(argc, argv, &options)) return *exit_code;
  auto config = configFromSources(options.config_files, options.assignments);
  if (!config.isOk()) {
    std::cerr << "attendant: " << config.status().message() << "\n";
    return kExitUsage;
  }
  setLogLevel(config->getString("logging.level"));
  const bool remote = !options.connect.empty();
  auto created =
      remote ? connectRemoteBackend({options.connect, options.keys_dir, options.console_name},
                                    config.value())
             : createEmbeddedBackend(options, config.value());
  if (!created.isOk()) {
    std::cerr << "attendant: " << created.status().message() << "\n";
    return created.status().code() == StatusCode::kUnavailable ? kExitUnreachable : kExitUsage;
  }
  std::unique_ptr<Backend> backend = std::move(created.value());

  // Qt keeps pointers to argc/argv; CLI11 has checked them already, so Qt's
  // own options (-platform, -style) are not accepted: use QT_QPA_PLATFORM.
  int qt_argc = 1;
  char* qt_argv[] = {argv[0], nullptr};
  widgets::Scene3dView::useVtkSurfaceFormat();  // before the QApplication, for VTK
  QApplication app(qt_argc, qt_argv);
  QApplication::setOrganizationName("Attendant");
  QApplication::setApplicationName("attendant");
  applyConsoleTheme();

  MainWindow window;
  const auto info = backend->sourceInfo();
  const bool review = !options.session.empty();
  const std::string what = remote   ? info.description
                           : review ? options.session + " (" + options.replay + ")"
                                    : options.scenario;
  const QString title = QString::fromStdString(info.kind + ": " + what);
  ConsoleController controller(*backend, window, title);
  // A review is played from the timeline, not with Simulation > Pause; a
  // remote robot is not paused from here.
  controller.setRealtimeRate(review || remote ? 0.0 : options.rate);
  controller.setRemote(remote);
  ConsoleRecorder recorder(*backend, window, options.scenario);
  SimulationController simulation(*backend, controller, window);
  simulation.setScenarioDirectory(QString::fromStdString(defaultScenarioDirectory()));
  simulation.setMode(remote   ? SimulationController::Mode::kRemote
                     : review ? SimulationController::Mode::kReview
                              : SimulationController::Mode::kSimulator);
  simulation.setRecorder(&recorder);
  EnrolledUsersController users(*backend, controller, window);
  std::unique_ptr<QSettings> settings;
  const bool screenshot = !options.screenshot_path.empty();
  if (!screenshot) {
    // A screenshot always shows the default layout, so it is reproducible.
    settings = options.layout_file.empty()
                   ? std::make_unique<QSettings>()
                   : std::make_unique<QSettings>(QString::fromStdString(options.layout_file),
                                                 QSettings::IniFormat);
    window.useLayoutSettings(settings.get());
  }
  std::unique_ptr<SessionReview> session_review;
  if (review) {
    session_review = std::make_unique<SessionReview>(*backend, controller, window);
    const Status opened = session_review->open(options.session);
    if (!opened.isOk()) {
      std::cerr << "attendant: --session '" << options.session << "': " << opened.message() << "\n";
      return kExitUsage;
    }
    window.timeline()->setSpeed(options.rate);
    // A review screenshot shows the recorded state at the requested time.
    if (screenshot) session_review->seek(options.screenshot_after_s);
  }
  if (!options.record.empty()) {
    const Status started = recorder.start(QString::fromStdString(options.record));
    if (!started.isOk()) {
      std::cerr << "attendant: --record: " << started.message() << "\n";
      return kExitUsage;
    }
  }
  for (const std::string& name : options.hidden_layers) {
    window.sceneView()->setLayerVisible(*widgets::Scene3dView::layerNamed(name), false);
  }
  // Checked by parseConsoleOptions; the behaviour's own front views come
  // later (showViewsFor) and are overridden again there.
  for (const std::string& name : options.raised_docks) {
    window.raiseDock(QString::fromStdString(*dockObjectName(name)));
  }
  window.show();
  controller.setSceneRate(options.scene_rate_hz);
  controller.startRefresh();
  std::unique_ptr<ScreenshotRunner> runner;
  if (screenshot) {
    runner = std::make_unique<ScreenshotRunner>(*backend, controller, window,
                                                QString::fromStdString(options.screenshot_path),
                                                options.screenshot_after_s);
    runner->start();
  }
  // A review starts paused at the beginning; a live run starts at once.
  // (A remote mirror is paced by the robot's telemetry, not by the rate.)
  if (!review) backend->start(remote ? 1.0 : options.rate);
  const int code = app.exec();
  session_review.reset();
  backend->stop();
  const Status recorded = recorder.stop();
  if (!recorded.isOk()) {
    std::cerr << "attendant: recording '" << options.record << "': " << recorded.message() << "\n";
    return 1;
  }
  return code == 0 ? kExitOk : code;
}

}  // namespace attendant::gui
