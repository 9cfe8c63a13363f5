#include "gui/session_review.h"

#include <QAction>
#include <QStatusBar>
#include <QToolButton>
#include <algorithm>
#include <set>

#include "backend/io/session/mcap_reader.h"
#include "backend/io/session/message_decoder.h"
#include "backend/msgs/topics.h"
#include "backend/runtime/backend.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/parameter_adapter.h"
#include "gui/qt_text.h"
#include "gui/session_comparison_adapter.h"
#include "gui/session_rerun.h"
#include "gui/status_adapters.h"
#include "widgets/command_pad.h"
#include "widgets/event_log_view.h"
#include "widgets/parameter_panel.h"
#include "widgets/session_comparison_view.h"
#include "widgets/timeline_widget.h"

namespace attendant::gui {
namespace {

constexpr int kPollMs = 50;
constexpr int kMessageMs = 4000;

}  // namespace

Result<QVector<widgets::EventEntry>> readSessionEvents(const std::string& session_path) {
  auto reader = mcap::McapReader::open(session_path);
  if (!reader.isOk()) return reader.status();
  const mcap::McapReader& file = *reader.value();
  mcap::ReadOptions options;
  // Channel ids, or -1 when the session has no such topic.
  auto channelOf = [&file](std::string_view topic) {
    const auto* channel = file.findChannel(std::string(topic));
    return channel == nullptr ? -1 : int{channel->id};
  };
  const int events = channelOf(topics::kEvents.name);
  const int speech = channelOf(topics::kSpeech.name);
  const int states = channelOf(topics::kBehaviorState.name);
  for (int id : {events, speech, states}) {
    if (id >= 0) options.channels.insert(static_cast<std::uint16_t>(id));
  }
  QVector<widgets::EventEntry> entries;
  QVector<widgets::EventEntry> transitions;
  if (options.channels.empty()) return entries;
  bool logs_states = false;
  QString last_state;
  Status decode_error;
  const Status read = file.readMessages(options, [&](const mcap::Message& message) {
    auto decoded = session::decodeNative(file, message);
    if (!decoded.isOk()) {
      decode_error = decoded.status();
      return false;
    }
    if (int{message.channel_id} == events) {
      const auto& event = *static_cast<const msg::Event*>(decoded.value().get());
      if (event.kind == "state") logs_states = true;
      entries.append(eventEntry(event));
    } else if (int{message.channel_id} == speech) {
      entries.append(speechEntry(*static_cast<const msg::Speech*>(decoded.value().get())));
    } else {
      // The same transition rows the live console shows for behaviours that
      // do not log their own.
      const auto& state = *static_cast<const msg::BehaviorState*>(decoded.value().get());
      const QString name = qs(state.state);
      if (!last_state.isEmpty() && name != last_state) {
        transitions.append({state.header.stamp.toSeconds(), "state", qs(state.behavior),
                            QString("%1 \u2192 %2: %3").arg(last_state, name, qs(state.reason))});
      }
      last_state = name;
    }
    return true;
  });
  if (!read.isOk()) return read;
  if (!decode_error.isOk()) return decode_error;
  if (!logs_states) entries += transitions;
  std::stable_sort(entries.begin(), entries.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return entries;
}

SessionReview::SessionReview(Backend& backend, ConsoleController& controller, MainWindow& window,
                             QObject* parent)
    : QObject(parent), backend_(backend), controller_(controller), window_(window) {
  widgets::TimelineWidget* timeline = window_.timeline();
  connect(timeline, &widgets::TimelineWidget::seekRequested, this, &SessionReview::seek);
  connect(timeline, &widgets::TimelineWidget::playToggled, this, &SessionReview::setPlaying);
  connect(timeline, &widgets::TimelineWidget::stepForward, this, &SessionReview::stepForward);
  connect(timeline, &widgets::TimelineWidget::stepBack, this, &SessionReview::stepBack);
  connect(timeline, &widgets::TimelineWidget::speedChanged, this, &SessionReview::setSpeed);
  connect(window_.eventLog(), &widgets::EventLogView::entryActivated, this, &SessionReview::seek);
  connect(&timer_, &QTimer::timeout, this, &SessionReview::poll);
  connect(window_.rerunAction(), &QAction::triggered, this, [this] {
    const Status started = rerunWithCurrentParameters();
    if (!started.isOk()) report(qs(started.message()));
  });
  connect(window_.cancelRerunAction(), &QAction::triggered, this, &SessionReview::cancelRerun);
  connect(window_.comparisonView(), &widgets::SessionComparisonView::timeRequested, this,
          &SessionReview::seek);
}

SessionReview::~SessionReview() {
  rerun_.reset();  // cancels and joins a re-run still going
  timer_.stop();
  if (backend_.running()) backend_.stop();
}

Status SessionReview::open(const std::string& session_path) {
  auto entries = readSessionEvents(session_path);
  if (!entries.isOk()) return entries.status();
  session_path_ = session_path;
  events_ = entries.value();
  opened_config_ = backend_.config();
  controller_.setSessionEventLog(true);
  widgets::EventLogView* log = window_.eventLog();
  log->clear();
  QVector<widgets::TimelineMarker> markers;
  for (const auto& entry : entries.value()) {
    log->append(entry);
    // Speech repeats what a state change or command already marks.
    if (entry.kind != "speech") markers.append({entry.time_s, entry.kind, entry.detail});
  }
  widgets::TimelineWidget* timeline = window_.timeline();
  timeline->setDuration(backend_.sourceInfo().duration.toSeconds());
  timeline->setMarkers(markers);
  timeline->setPlaying(false);
  window_.setReviewMode(true);
  // Only view mode can seek (a re-run's stages keep state).
  can_seek_ = backend_.seek(backend_.now()).isOk();
  timeline->stepBackButton()->setEnabled(can_seek_);
  timeline->track()->setEnabled(can_seek_);
  // Viewing runs no behaviour: a command would reach nothing.
  window_.commandPad()->setEnabled(!can_seek_);
  if (backend_.everyParameterEditable()) {
    // No stage runs while viewing: every parameter may change, for a re-run.
    QVector<widgets::ParameterInfo> infos = parameterInfos(backend_.config());
    for (widgets::ParameterInfo& info : infos) info.live = true;
    window_.parameterPanel()->setParameters(infos);
    window_.parameterPanel()->setToolTip(
        tr("Viewing a recording: changes take effect in File > Re-run with current parameters"));
  }
  controller_.refresh();
  timeline->setCurrentTime(backend_.now().toSeconds());
  timer_.start(kPollMs);
  return Status::ok();
}

void SessionReview::halt() {
  if (backend_.running()) backend_.stop();
  controller_.refresh();
}

void SessionReview::seek(double time_s) {
  if (!can_seek_) {
    report(tr("a re-run plays forward only: open the session with --replay view to seek"));
    return;
  }
  const bool resume = playing_;
  halt();
  controller_.forgetBehaviorState();
  const Status status = backend_.seek(Stamp::fromSeconds(time_s));
  if (!status.isOk()) report(qs(status.message()));
  controller_.refresh();
  window_.timeline()->setCurrentTime(backend_.now().toSeconds());
  if (resume) backend_.start(speed_);
}

void SessionReview::setPlaying(bool playing) {
  if (playing == playing_) return;
  if (playing) {
    // Play at the end starts over, as a media player does.
    if (backend_.now() >= Stamp() + backend_.sourceInfo().duration && can_seek_) seek(0.0);
    backend_.start(speed_);
  } else {
    halt();
  }
  playing_ = playing;
  window_.timeline()->setPlaying(playing_);
}

void SessionReview::stepForward() {
  setPlaying(false);
  if (!backend_.step()) report(tr("end of the session"));
  controller_.refresh();
  window_.timeline()->setCurrentTime(backend_.now().toSeconds());
}

void SessionReview::stepBack() {
  setPlaying(false);
  seek((backend_.now() - backend_.tick()).toSeconds());
}

void SessionReview::setSpeed(double factor) {
  speed_ =
      std::clamp(factor, widgets::TimelineWidget::kMinSpeed, widgets::TimelineWidget::kMaxSpeed);
  if (!playing_) return;
  backend_.stop();
  backend_.start(speed_);
}

void SessionReview::poll() {
  window_.timeline()->setCurrentTime(backend_.now().toSeconds());
  if (playing_ && (backend_.finished() || !backend_.running())) {
    playing_ = false;
    halt();
    window_.timeline()->setPlaying(false);
    report(tr("end of the session"));
  }
}

bool SessionReview::rerunning() const { return rerun_ && rerun_->running(); }

QString SessionReview::changedParameters() const {
  const Config now = backend_.config();
  std::set<std::string> keys;
  for (const auto& [key, value] : opened_config_.overrides()) keys.insert(key);
  for (const auto& [key, value] : now.overrides()) keys.insert(key);
  QStringList changes;
  for (const std::string& key : keys) {
    const ParamValue& before = opened_config_.get(key);
    const ParamValue& after = now.get(key);
    if (before == after) continue;
    changes.append(QString("%1 %2 \u2192 %3")
                       .arg(qs(key), qs(formatParamValue(before)), qs(formatParamValue(after))));
  }
  return changes.join(", ");
}

Status SessionReview::rerunWithCurrentParameters() {
  if (session_path_.empty()) return failedPrecondition("no session is open to re-run");
  if (rerunning()) return failedPrecondition("a re-run is already going");
  if (!scratch_) {
    scratch_ = std::make_unique<QTemporaryDir>();
    if (!scratch_->isValid()) {
      const QString why = scratch_->errorString();
      scratch_.reset();
      return failedPrecondition("no scratch folder for the re-run: " + why.toStdString());
    }
  }
  if (!rerun_) {
    rerun_ = std::make_unique<SessionRerun>();
    connect(rerun_.get(), &SessionRerun::progressed, this, [this](double fraction) {
      window_.setRerunProgress(fraction);
      if (rerun_->cancelling()) return;  // "cancelling" stays up until it has stopped
      window_.statusBar()->showMessage(
          tr("re-running the session\u2026 %1 %").arg(static_cast<int>(100 * fraction)));
    });
    connect(rerun_.get(), &SessionRerun::finished, this, &SessionReview::onRerunFinished);
  }
  ++reruns_;
  const QString path = scratch_->filePath(QString("rerun_%1.mcap").arg(reruns_));
  rerun_changes_ = changedParameters();
  const Status started =
      rerun_->start(session_path_, backend_.config(), backend_.seed(), path.toStdString());
  if (!started.isOk()) return started;
  window_.setRerunning(true);
  window_.statusBar()->showMessage(tr("re-running the session\u2026"));
  return Status::ok();
}

void SessionReview::cancelRerun() {
  if (!rerunning()) return;
  rerun_->cancel();
  window_.cancelRerunAction()->setEnabled(false);  // once is enough
  window_.statusBar()->showMessage(tr("cancelling the re-run\u2026"));
}

void SessionReview::onRerunFinished(bool ok, const QString& message) {
  window_.setRerunning(false);
  if (!ok && rerun_->cancelled()) {
    // The comparison dock keeps the last completed re-run, if any.
    report(tr("re-run cancelled"));
    emit rerunCancelled();
    return;
  }
  if (!ok) {
    report(tr("re-run failed: %1").arg(message));
    emit rerunCompared(false);
    return;
  }
  widgets::SessionComparisonView* view = window_.comparisonView();
  view->setComparison(tr("original"), tr("re-run"), comparisonRows(events_, rerun_->events()));
  view->setNote(rerun_changes_.isEmpty()
                    ? tr("Re-run with the parameters the session was opened with")
                    : tr("Re-run with %1").arg(rerun_changes_));
  view->setToolTip(tr("the re-run is recorded in %1 (removed when the console closes)")
                       .arg(rerun_->outputPath()));
  window_.showComparison();
  report(view->summaryText());
  emit rerunCompared(true);
}

void SessionReview::report(const QString& message) {
  window_.statusBar()->showMessage(message, kMessageMs);
}

}  // namespace attendant::gui
