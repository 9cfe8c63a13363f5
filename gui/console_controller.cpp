#include "gui/console_controller.h"

#include <QAction>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include "backend/core/logging.h"
#include "backend/io/transport/lease_book.h"
#include "backend/runtime/backend.h"
#include "gui/camera_overlay_feeder.h"
#include "gui/command_catalog.h"
#include "gui/enrollment_adapter.h"
#include "gui/image_adapter.h"
#include "gui/main_window.h"
#include "gui/membership_adapter.h"
#include "gui/parameter_adapter.h"
#include "gui/qt_text.h"
#include "gui/recognition_adapter.h"
#include "gui/scene_feeder.h"
#include "gui/skeleton_adapter.h"
#include "gui/status_adapters.h"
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

namespace attendant::gui {
namespace {

// Parameters changed elsewhere (a remote console, a replayed session) are
// picked up at this period.
constexpr qint64 kParameterSyncMs = 1000;
const char kIssuer[] = "console";

}  // namespace

ConsoleController::ConsoleController(Backend& backend, MainWindow& window,
                                     const QString& source_title, QObject* parent)
    : QObject(parent),
      backend_(backend),
      window_(window),
      source_title_(source_title),
      bridge_(backend),
      scene_(std::make_unique<SceneFeeder>(backend.config(), backend.sourceInfo().behavior)),
      overlays_(
          std::make_unique<CameraOverlayFeeder>(backend.config(), backend.sourceInfo().behavior)),
      sole_(soleSize(backend.config())) {
  window_.setSourceTitle(source_title_);
  auto fuzzy =
      recognition::FuzzyFusion::load(recognition::FuzzyFusionOptions::fromConfig(backend.config()));
  if (fuzzy.isOk()) {
    fuzzy_sets_ = std::move(fuzzy).value();
    window_.membershipPanel()->setVariables(membershipVariables(*fuzzy_sets_));
    window_.membershipPanel()->setThreshold(recognition::kUserScoreOutput,
                                            fuzzy_sets_->acceptThreshold());
  } else {
    moduleLogger("console")->warn("no fuzzy sets to draw: {}", fuzzy.status().message());
  }
  window_.parameterPanel()->setParameters(parameterInfos(backend_.config()));
  const QString behavior = qs(backend_.sourceInfo().behavior);
  window_.behaviorView()->setMachine(behavior, behaviorStates(behavior), behaviorEdges(behavior));

  connect(window_.commandPad(), &widgets::CommandPad::commandRequested, this,
          [this](const QString& kind) { sendCommand(kind); });
  connect(window_.commandPad(), &widgets::CommandPad::emergencyStopRequested, this,
          [this] { emergencyStop(); });
  widgets::EnrollmentPanel* enrollment = window_.enrollmentPanel();
  connect(enrollment, &widgets::EnrollmentPanel::startRequested, this, [this](const QString& name) {
    // The person clicked in the camera view, else the backend takes the one
    // nearest the camera's axis (live_enrollment.h).
    const quint32 body = window_.enrollmentPanel()->pickedBody();
    const QString argument = body != 0 ? name + QStringLiteral("|body=%1").arg(body) : name;
    sendCommand(qs(msg::commandKindName(::attendant::Command_Kind_ENROLL_START)), argument);
  });
  connect(window_.cameraView(), &widgets::CameraView::imageClicked, this,
          [this](const QPointF& pixel) {
            if (!skeletons_) return;
            const auto camera = CameraProjection::kinectFor(image_width_, image_height_);
            if (const auto body = bodyAt(*skeletons_, camera, pixel)) {
              window_.enrollmentPanel()->setPickedBody(*body);
            }
          });
  // The same pick from the person's cylinder in the 3D scene: the camera's
  // skeleton of that track, which ENROLL_START's body= takes.
  connect(window_.sceneView(), &widgets::Scene3dView::personClicked, this,
          [this](quint32 track_id, quint32 body_id) {
            if (body_id != 0) {
              window_.enrollmentPanel()->setPickedBody(body_id);
              return;
            }
            window_.statusBar()->showMessage(
                tr("person %1 is not in the camera view: enrollment needs the camera to see them")
                    .arg(track_id),
                5000);
          });
  connect(enrollment, &widgets::EnrollmentPanel::cancelRequested, this, [this] {
    sendCommand(qs(msg::commandKindName(::attendant::Command_Kind_ENROLL_CANCEL)));
  });
  connect(enrollment, &widgets::EnrollmentPanel::deleteRequested, this, [this](const QString& id) {
    sendCommand(qs(msg::commandKindName(::attendant::Command_Kind_ENROLL_DELETE)), id);
  });
  connect(window_.parameterPanel(), &widgets::ParameterPanel::parameterEdited, this,
          &ConsoleController::onParameterEdited);
  connect(window_.parameterPanel(), &widgets::ParameterPanel::saveProfileRequested, this,
          &ConsoleController::onSaveProfile);
  connect(window_.parameterPanel(), &widgets::ParameterPanel::loadProfileRequested, this,
          &ConsoleController::onLoadProfile);
  connect(&window_, &MainWindow::pauseToggled, this, &ConsoleController::onPauseToggled);
  connect(&timer_, &QTimer::timeout, this, &ConsoleController::refresh);
  window_.pauseAction()->setEnabled(false);
  since_sync_.start();
}

ConsoleController::~ConsoleController() = default;

void ConsoleController::setRemote(bool remote) {
  remote_ = remote;
  window_.enrollmentPanel()->setDeleteByIdVisible(remote);
}

void ConsoleController::startRefresh(int period_ms) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.start(period_ms);
}

std::uint64_t ConsoleController::sendCommand(const QString& kind_name, const QString& argument) {
  msg::CommandKind kind;
  if (!commandKindFromName(kind_name, &kind)) {
    showResult(kind_name, false, tr("unknown command"));
    return 0;
  }
  if (remote_ && io::isMotionCommand(kind) && !confirmFirstMotion(kind_name)) {
    showResult(kind_name, false, tr("not sent: not confirmed"));
    return 0;
  }
  const std::uint64_t id = backend_.sendCommand(kind, ::attendant::Command_Source_OPERATOR, kIssuer,
                                                argument.toStdString());
  pending_commands_.insert(id, kind_name);
  window_.statusBar()->showMessage(tr("sent %1 (id %2)").arg(kind_name).arg(id), 3000);
  return id;
}

bool ConsoleController::confirmFirstMotion(const QString& kind_name) {
  if (motion_confirmed_) return true;
  const bool confirmed =
      confirm_motion_
          ? confirm_motion_(kind_name)
          : QMessageBox::question(
                &window_, tr("Move the robot?"),
                tr("This console operates the robot at %1.\nSend %2? (asked once per connection)")
                    .arg(source_title_, kind_name)) == QMessageBox::Yes;
  motion_confirmed_ = confirmed;
  return confirmed;
}

void ConsoleController::onLinkEvent(const msg::Event& event) {
  const bool lost = event.kind == "connection_lost";
  window_.setConnectionBanner(lost ? tr("DISCONNECTED: %1").arg(qs(event.detail)) : QString());
  window_.commandPad()->setConnected(!lost);
  window_.enrollmentPanel()->setConnected(!lost);
  window_.enrolledUsersPanel()->setConnected(!lost);
}

std::uint64_t ConsoleController::emergencyStop() {
  return sendCommand(qs(msg::commandKindName(::attendant::Command_Kind_EMERGENCY_STOP)));
}

void ConsoleController::setSceneRate(double hz) {
  scene_rate_hz_ = hz;
  scene_->setMaxRate(hz);
}

void ConsoleController::refresh() {
  QElapsedTimer work;
  work.start();
  frame_work_.beginFrame();
  const BridgeFrame frame = bridge_.take();

  if (frame.color) {
    const QImage image = colorImage(*frame.color);
    if (!image.isNull()) {
      image_width_ = image.width();
      image_height_ = image.height();
      window_.cameraView()->setImage(image);
    }
  }
  if (frame.depth) {
    const QImage image = depthImage(*frame.depth);
    if (!image.isNull()) window_.depthView()->setImage(image);
  }
  if (frame.fusion) fusion_ = frame.fusion;
  if (frame.scores) {
    window_.recognitionView()->setPeople(personScores(*frame.scores, fusion_.get()),
                                         fusion_ ? fusion_->accept_threshold : 0.75);
    window_.cameraView()->setLayer(faceLayer(*frame.scores));
    for (const auto& [variable, markers] : membershipMarkers(*frame.scores, fusion_.get())) {
      window_.membershipPanel()->setMarkers(variable, markers);
    }
  }
  if (frame.skeletons) {
    skeletons_ = frame.skeletons;
    const auto camera = CameraProjection::kinectFor(image_width_, image_height_);
    const auto decisions = fusion_ ? decisionsByBody(*fusion_) : std::map<std::uint32_t, bool>();
    for (const auto& layer : skeletonLayers(*frame.skeletons, camera, decisions)) {
      window_.cameraView()->setLayer(layer);
    }
  }
  overlays_->feed(frame, image_width_, image_height_, *window_.cameraView());
  scene_->feed(frame, *window_.sceneView());
  for (const auto& sample : frame.attitude) {
    window_.attitudeView()->addSample(attitudeSample(*sample));
  }
  for (const auto& gait : frame.gait) {
    window_.gaitView()->addSample(gaitSample(*gait));
    window_.gaitView()->setTopState(gaitTopState(*gait, sole_));
  }
  for (const auto& status : frame.enrollment) {
    window_.enrollmentPanel()->setProgress(enrollmentProgress(*status));
    if (status->state == msg::EnrollmentStatus::State::kDone && status->user_id != 0) {
      emit enrollmentStored();
    }
  }
  for (const auto& event : frame.events) {
    if (event->kind == "state") backend_reports_states_ = true;
    if (event->kind == "connection_lost" || event->kind == "connection_restored") {
      onLinkEvent(*event);
    }
    if (!session_event_log_) window_.eventLog()->append(eventEntry(*event));
  }
  for (const auto& speech : frame.speech) {
    if (shown_speech_.contains(speech->header.stamp.ns())) continue;
    shown_speech_.insert(speech->header.stamp.ns());
    window_.behaviorView()->addSpeech(speech->header.stamp.toSeconds(), qs(speech->text));
    if (!session_event_log_) window_.eventLog()->append(speechEntry(*speech));
  }
  handleStates(frame);
  handleReplies(frame);
  if (frame.diagnostics) diagnostics_ = frame.diagnostics;
  if (since_sync_.elapsed() >= kParameterSyncMs) {
    syncParameters();
    since_sync_.restart();
  }
  QString source = source_title_;
  if (paused_) source += tr(" (paused)");
  window_.diagnosticsBar()->setSummary(diagnosticsSummary(
      diagnostics_.get(), source, backend_.now().toSeconds(), frame_work_.summary()));
  last_refresh_ms_ = static_cast<double>(work.nsecsElapsed()) * 1e-6;
  frame_work_.endFrame();
}

void ConsoleController::handleStates(const BridgeFrame& frame) {
  for (const auto& state : frame.states) {
    const QString behavior = qs(state->behavior);
    const QString name = qs(state->state);
    const double t = state->header.stamp.toSeconds();
    if (behavior != behavior_) {
      window_.behaviorView()->setMachine(behavior, behaviorStates(behavior),
                                         behaviorEdges(behavior));
      window_.showViewsFor(behavior);
    }
    if (!state_.isEmpty() && name != state_) {
      window_.behaviorView()->addTransition(t, state_, name, qs(state->reason));
      // Behaviours that log their own transitions ("state" events) get no
      // second row from here.
      if (!session_event_log_ && !backend_reports_states_)
        window_.eventLog()->append(
            {t, "state", behavior,
             QString("%1 \u2192 %2: %3").arg(state_, name, qs(state->reason))});
    }
    behavior_ = behavior;
    state_ = name;
    window_.behaviorView()->setCurrentState(behavior, name, qs(state->reason),
                                            state->since.toSeconds());
    QStringList allowed;
    for (const auto& kind : state->allowed_commands) allowed.append(qs(kind));
    window_.commandPad()->setAllowed(allowed, name);
  }
}

void ConsoleController::forgetBehaviorState() {
  state_.clear();
  // The plots run forward in time; after a jump they start again.
  window_.attitudeView()->clear();
  overlays_->clear(*window_.cameraView());
}

void ConsoleController::discardPending() { static_cast<void>(bridge_.take()); }

void ConsoleController::backendRestarted(const QString& source_title) {
  source_title_ = source_title;
  window_.setSourceTitle(source_title_);
  const std::string behavior = backend_.sourceInfo().behavior;
  const Config config = backend_.config();
  overlays_->clear(*window_.cameraView());
  overlays_ = std::make_unique<CameraOverlayFeeder>(config, behavior);
  SceneFeeder::clear(*window_.sceneView());
  scene_ = std::make_unique<SceneFeeder>(config, behavior);
  scene_->setMaxRate(scene_rate_hz_);
  sole_ = soleSize(config);
  pending_commands_.clear();
  shown_speech_.clear();
  diagnostics_.reset();
  fusion_.reset();
  behavior_.clear();
  state_.clear();
  backend_reports_states_ = false;
  const QString machine = qs(behavior);
  window_.behaviorView()->clear();
  window_.behaviorView()->setMachine(machine, behaviorStates(machine), behaviorEdges(machine));
  window_.showViewsFor(machine);
  window_.attitudeView()->clear();
  window_.gaitView()->clear();
  window_.recognitionView()->setPeople({}, fuzzy_sets_ ? fuzzy_sets_->acceptThreshold() : 0.75);
  window_.commandPad()->setAllowed({}, tr("restarting"));
  window_.eventLog()->append(
      {backend_.now().toSeconds(), "simulation", kIssuer,
       tr("restarted %1 with seed %2").arg(source_title_).arg(backend_.seed())});
}

void ConsoleController::handleReplies(const BridgeFrame& frame) {
  for (const auto& reply : frame.replies) {
    const auto it = pending_commands_.find(reply->command_id);
    if (it == pending_commands_.end()) continue;  // a gesture's or a scenario's command
    const QString kind = it.value();
    pending_commands_.erase(it);
    showResult(kind, reply->accepted, qs(reply->reason));
    emit commandAnswered(kind, reply->accepted, qs(reply->reason));
  }
}

void ConsoleController::showResult(const QString& kind_name, bool accepted, const QString& reason) {
  msg::CommandKind kind;
  if (commandKindFromName(kind_name, &kind) && msg::isEnrollmentCommand(kind)) {
    window_.enrollmentPanel()->showReply(kind_name, accepted, reason);
  } else {
    window_.commandPad()->showResult(kind_name, accepted, reason);
  }
}

void ConsoleController::onParameterEdited(const QString& key, const QString& value_text) {
  widgets::ParameterPanel* panel = window_.parameterPanel();
  const Status status = backend_.setParameter(key.toStdString(), value_text.toStdString());
  if (!status.isOk()) panel->showError(qs(status.message()));
  panel->setValue(key, valueText(backend_.config(), key.toStdString()));
}

void ConsoleController::syncParameters() {
  const Config config = backend_.config();
  for (const ParamSpec& spec : config.schema().specs()) {
    window_.parameterPanel()->setValue(qs(spec.key), valueText(config, spec.key));
  }
}

void ConsoleController::onSaveProfile(const QString& path) {
  const Status status = saveProfile(backend_.config(), path.toStdString());
  if (!status.isOk()) {
    window_.parameterPanel()->showError(qs(status.message()));
    return;
  }
  window_.statusBar()->showMessage(tr("profile saved to %1").arg(path), 5000);
}

void ConsoleController::onLoadProfile(const QString& path) {
  auto profile = loadProfile(path.toStdString());
  if (!profile.isOk()) {
    window_.parameterPanel()->showError(qs(profile.status().message()));
    return;
  }
  QStringList refused;
  int applied = 0;
  for (const auto& [key, value] : differences(backend_.config(), profile.value())) {
    const Status status = backend_.setParameter(key, value);
    if (status.isOk()) {
      ++applied;
    } else {
      refused.append(qs(key) + ": " + qs(status.message()));
    }
  }
  syncParameters();
  if (!refused.isEmpty()) {
    window_.parameterPanel()->showError(tr("not applied:\n%1").arg(refused.join("\n")));
  }
  window_.statusBar()->showMessage(
      tr("profile %1: %2 parameters changed").arg(QFileInfo(path).fileName()).arg(applied), 5000);
}

void ConsoleController::setRealtimeRate(double factor) {
  realtime_rate_ = factor;
  window_.pauseAction()->setEnabled(factor > 0.0);
}

void ConsoleController::onPauseToggled(bool paused) {
  if (realtime_rate_ <= 0.0) return;
  paused_ = paused;
  if (paused) {
    backend_.stop();
  } else {
    backend_.start(realtime_rate_);
  }
}

}  // namespace attendant::gui
