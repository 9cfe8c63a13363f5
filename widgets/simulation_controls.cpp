#include "widgets/simulation_controls.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QTimer>
#include <QVBoxLayout>

namespace attendant::widgets {
namespace {

constexpr int kSuccessMessageMs = 6000;
constexpr int kMaxSeedDigits = 20;  // 2^64 - 1 has 20 digits

}  // namespace

SeedParse parseSeedText(const QString& text) {
  const QString trimmed = text.trimmed();
  if (trimmed.isEmpty()) return {};
  bool ok = false;
  const quint64 seed = trimmed.toULongLong(&ok, 10);
  if (!ok || trimmed.startsWith('+') || trimmed.startsWith('-')) {
    return {std::nullopt, QObject::tr("seed '%1' is not allowed: give a whole number from 0 to "
                                      "18446744073709551615, or leave it empty for the "
                                      "scenario's seed")
                              .arg(trimmed)};
  }
  return {seed, QString()};
}

SimulationControls::SimulationControls(QWidget* parent)
    : QWidget(parent),
      scenario_(new QComboBox(this)),
      browse_(new QPushButton(tr("Browse\u2026"), this)),
      seed_(new QLineEdit(this)),
      seed_in_force_(new QLabel(this)),
      restart_(new QPushButton(tr("Restart"), this)),
      pause_(new QPushButton(tr("Pause"), this)),
      step_(new QPushButton(tr("Step"), this)),
      message_line_(new QWidget(this)),
      message_(new QLabel(message_line_)),
      dismiss_(new QPushButton(QStringLiteral("\u00d7"), message_line_)),
      message_timer_(new QTimer(this)) {
  qRegisterMetaType<RestartRequest>();
  setObjectName("simulationControls");
  scenario_->setObjectName("scenarioBox");
  scenario_->setMinimumContentsLength(18);
  scenario_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  scenario_->setProperty("help", tr("The scenario Restart starts (sessions/scenarios/)"));
  browse_->setProperty("help", tr("Choose another scenario file"));
  seed_->setObjectName("seedEdit");
  seed_->setPlaceholderText(tr("scenario's"));
  seed_->setMaxLength(kMaxSeedDigits);
  seed_->setFixedWidth(110);
  seed_->setValidator(new QRegularExpressionValidator(QRegularExpression("[0-9]{0,20}"), seed_));
  seed_->setProperty("help", tr("Random seed for Restart; empty: the scenario's own seed"));
  restart_->setObjectName("restartButton");
  restart_->setProperty("help", tr("Start the chosen scenario again from its beginning (F5)"));
  pause_->setObjectName("pauseButton");
  step_->setObjectName("stepButton");
  message_->setObjectName("simulationMessage");
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  dismiss_->setObjectName("dismissMessageButton");
  dismiss_->setFlat(true);
  dismiss_->setFixedWidth(28);
  dismiss_->setToolTip(tr("Dismiss"));
  message_timer_->setSingleShot(true);

  auto* controls = new QHBoxLayout;
  controls->setContentsMargins(0, 0, 0, 0);
  controls->addWidget(new QLabel(tr("Scenario"), this));
  controls->addWidget(scenario_);
  controls->addWidget(browse_);
  controls->addSpacing(8);
  controls->addWidget(new QLabel(tr("Seed"), this));
  controls->addWidget(seed_);
  controls->addWidget(seed_in_force_);
  controls->addWidget(restart_);
  controls->addSpacing(12);
  controls->addWidget(pause_);
  controls->addWidget(step_);
  controls->addStretch(1);
  auto* message_layout = new QHBoxLayout(message_line_);
  message_layout->setContentsMargins(0, 0, 0, 0);
  message_layout->addWidget(message_, 1);
  message_layout->addWidget(dismiss_, 0, Qt::AlignTop);
  message_line_->hide();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 2);
  layout->setSpacing(2);
  layout->addLayout(controls);
  layout->addWidget(message_line_);

  connect(browse_, &QPushButton::clicked, this, &SimulationControls::onBrowse);
  connect(restart_, &QPushButton::clicked, this, &SimulationControls::onRestart);
  connect(seed_, &QLineEdit::returnPressed, this, &SimulationControls::onRestart);
  connect(pause_, &QPushButton::clicked, this, &SimulationControls::onPauseClicked);
  connect(step_, &QPushButton::clicked, this, &SimulationControls::stepRequested);
  connect(dismiss_, &QPushButton::clicked, this, &SimulationControls::dismissMessage);
  connect(message_timer_, &QTimer::timeout, this, &SimulationControls::dismissMessage);
  refreshButtons();
}

int SimulationControls::indexOfPath(const QString& path) const {
  const QString wanted = QFileInfo(path).absoluteFilePath();
  for (int i = 0; i < scenario_->count(); ++i) {
    if (QFileInfo(scenario_->itemData(i).toString()).absoluteFilePath() == wanted) return i;
  }
  return -1;
}

void SimulationControls::setScenarios(const QVector<ScenarioChoice>& scenarios) {
  const QString current = selectedScenario();
  scenario_->clear();
  for (const ScenarioChoice& choice : scenarios) {
    scenario_->addItem(choice.name, choice.path);
    scenario_->setItemData(scenario_->count() - 1, choice.path, Qt::ToolTipRole);
  }
  if (!current.isEmpty()) setCurrentScenario(current);
}

void SimulationControls::setCurrentScenario(const QString& path) {
  if (path.isEmpty()) return;
  int index = indexOfPath(path);
  if (index < 0) {
    scenario_->addItem(QFileInfo(path).completeBaseName(), path);
    index = scenario_->count() - 1;
    scenario_->setItemData(index, path, Qt::ToolTipRole);
  }
  scenario_->setCurrentIndex(index);
}

QString SimulationControls::selectedScenario() const { return scenario_->currentData().toString(); }

void SimulationControls::setSeedInForce(quint64 seed) {
  seed_in_force_->setText(tr("(running: %1)").arg(seed));
}

void SimulationControls::setAvailable(bool available, const QString& reason) {
  available_ = available;
  unavailable_reason_ = reason;
  refreshButtons();
}

void SimulationControls::setPaused(bool paused) {
  paused_ = paused;
  refreshButtons();
}

void SimulationControls::showMessage(const QString& text, bool error) {
  full_message_ = text;
  message_error_ = error;
  message_->setText(text);
  message_->setStyleSheet(error ? "color: #ff6e6e; font-weight: bold;" : "color: #9ccc65;");
  message_line_->setVisible(!text.isEmpty());
  if (error) {
    message_timer_->stop();
  } else {
    message_timer_->start(kSuccessMessageMs);
  }
}

void SimulationControls::dismissMessage() {
  message_timer_->stop();
  message_line_->hide();
}

QString SimulationControls::messageText() const { return full_message_; }

void SimulationControls::onBrowse() {
  const QString path =
      pick_file_ ? pick_file_(directory_)
                 : QFileDialog::getOpenFileName(this, tr("Choose a scenario"), directory_,
                                                tr("Scenarios (*.yaml *.yml);;All files (*)"));
  if (!path.isEmpty()) setCurrentScenario(path);
}

void SimulationControls::onRestart() {
  if (!available_ || !restart_->isEnabled()) return;
  const QString path = selectedScenario();
  if (path.isEmpty()) {
    showMessage(tr("choose a scenario first"), true);
    return;
  }
  const SeedParse seed = parseSeedText(seed_->text());
  if (!seed.error.isEmpty()) {
    showMessage(seed.error, true);
    return;
  }
  emit restartRequested({path, seed.seed});
}

void SimulationControls::onPauseClicked() {
  setPaused(!paused_);
  emit pauseToggled(paused_);
}

void SimulationControls::refreshButtons() {
  const QString why = available_ ? QString() : unavailable_reason_;
  for (QWidget* control : std::initializer_list<QWidget*>{scenario_, browse_, seed_, restart_}) {
    control->setEnabled(available_);
    control->setToolTip(available_ ? control->property("help").toString() : why);
  }
  pause_->setEnabled(available_);
  pause_->setText(paused_ ? tr("Resume") : tr("Pause"));
  pause_->setToolTip(available_ ? tr("Pause or resume the simulation (Ctrl+P)") : why);
  step_->setEnabled(available_ && paused_);
  step_->setToolTip(!available_ ? why
                    : paused_   ? tr("Advance the paused simulation by one tick (F6)")
                                : tr("Pause the simulation to step it"));
}

}  // namespace attendant::widgets
