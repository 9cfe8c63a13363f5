#include "gui/console_recorder.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QStatusBar>
#include <fstream>
#include <sstream>

// The session writer has a method named `emit`, Qt's keyword macro.
#pragma push_macro("emit")
#undef emit
#include "backend/io/session/recorder_options.h"
#include "backend/io/session/session_recorder.h"
#pragma pop_macro("emit")
#include "backend/runtime/backend.h"
#include "gui/main_window.h"

namespace attendant::gui {
namespace {

constexpr int kIndicatorPeriodMs = 500;
constexpr int kMessageMs = 6000;

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

QString byteSizeText(std::uint64_t bytes) {
  if (bytes >= 1000ull * 1000ull) return QString("%1 MB").arg(bytes / 1e6, 0, 'f', 1);
  if (bytes >= 1000ull) return QString("%1 kB").arg(bytes / 1e3, 0, 'f', 0);
  return QString("%1 B").arg(bytes);
}

ConsoleRecorder::ConsoleRecorder(Backend& backend, MainWindow& window, std::string scenario_path,
                                 QObject* parent)
    : QObject(parent),
      backend_(backend),
      window_(window),
      scenario_path_(std::move(scenario_path)),
      indicator_(new QLabel(&window)) {
  indicator_->setObjectName("recordingIndicator");
  indicator_->setStyleSheet("QLabel { color: #ff5a50; font-weight: bold; padding: 0 6px; }");
  indicator_->hide();
  window_.statusBar()->addPermanentWidget(indicator_);
  connect(window_.recordAction(), &QAction::triggered, this, &ConsoleRecorder::onRecordToggled);
  connect(&timer_, &QTimer::timeout, this, &ConsoleRecorder::updateIndicator);
}

ConsoleRecorder::~ConsoleRecorder() {
  // The owner stops explicitly to learn of a failed write; here only the file is closed.
  static_cast<void>(stop());
}

Status ConsoleRecorder::start(const QString& path, bool lossless) {
  if (recorder_) return failedPrecondition("already recording to " + path_.toStdString());
  const Config config = backend_.config();
  auto options = session::RecorderOptions::fromConfig(config);
  if (!options.isOk()) return options.status();
  options->lossless = lossless;
  session::SessionDescription description;
  description.config_yaml = config.toYaml();
  // Simulation > Restart may have changed the scenario since start-up.
  const std::string scenario =
      backend_.scenarioPath().empty() ? scenario_path_ : backend_.scenarioPath();
  description.scenario_path = scenario;
  if (!scenario.empty()) description.scenario_yaml = readWholeFile(scenario);
  description.seed = backend_.seed();
  const SourceInfo info = backend_.sourceInfo();
  description.source = info.kind + ": " + info.description;
  description.behavior = info.behavior;
  description.tick_ns = backend_.tick().ns();
  auto recorder = session::SessionRecorder::start(backend_.bus(), backend_.clock(),
                                                  path.toStdString(), options.value(), description);
  if (!recorder.isOk()) {
    return invalidArgument("recording '" + path.toStdString() +
                           "': " + recorder.status().message());
  }
  recorder_ = std::move(recorder.value());
  path_ = path;
  {
    const QSignalBlocker block(window_.recordAction());
    window_.recordAction()->setChecked(true);
  }
  indicator_->show();
  updateIndicator();
  timer_.start(kIndicatorPeriodMs);
  return Status::ok();
}

Status ConsoleRecorder::stop() {
  if (!recorder_) return Status::ok();
  timer_.stop();
  const Status status = recorder_->stop();
  const auto stats = recorder_->stats();
  recorder_.reset();
  {
    const QSignalBlocker block(window_.recordAction());
    window_.recordAction()->setChecked(false);
  }
  indicator_->hide();
  window_.statusBar()->showMessage(
      status.isOk()
          ? tr("recorded %1 (%2, %3 messages dropped)")
                .arg(path_, byteSizeText(stats.bytes_written))
                .arg(stats.dropped_total)
          : tr("recording %1 failed: %2").arg(path_, QString::fromStdString(status.message())),
      kMessageMs);
  return status;
}

std::uint64_t ConsoleRecorder::bytesWritten() const {
  return recorder_ ? recorder_->stats().bytes_written : 0;
}

void ConsoleRecorder::onRecordToggled(bool checked) {
  if (!checked) {
    const Status status = stop();
    if (!status.isOk()) {
      QMessageBox::warning(&window_, tr("Recording"), QString::fromStdString(status.message()));
    }
    return;
  }
  const QString path = QFileDialog::getSaveFileName(
      &window_, tr("Record session"), QStringLiteral("session.mcap"), tr("MCAP sessions (*.mcap)"));
  if (path.isEmpty()) {
    const QSignalBlocker block(window_.recordAction());
    window_.recordAction()->setChecked(false);
    return;
  }
  const Status status = start(path);
  if (!status.isOk()) {
    const QSignalBlocker block(window_.recordAction());
    window_.recordAction()->setChecked(false);
    QMessageBox::warning(&window_, tr("Recording"), QString::fromStdString(status.message()));
  }
}

void ConsoleRecorder::updateIndicator() {
  if (!recorder_) return;
  const auto stats = recorder_->stats();
  if (stats.state != session::RecorderState::kRecording) {
    // Stopped on its own (disk low, a write failed): close and say why.
    const QString reason = QString::fromStdString(stats.stop_reason);
    static_cast<void>(stop());  // the reason is what the operator needs
    window_.statusBar()->showMessage(tr("recording stopped: %1").arg(reason), kMessageMs);
    return;
  }
  indicator_->setText(QString("\u25CF REC %1  %2")
                          .arg(QFileInfo(path_).fileName(), byteSizeText(stats.bytes_written)));
  indicator_->setToolTip(tr("Recording to %1").arg(path_));
}

}  // namespace attendant::gui
