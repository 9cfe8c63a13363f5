// Running the simulator from the console: choose a scenario (the files of
// the scenario folder, or any file through Browse), set the seed, Restart,
// and Pause/Resume/Step the simulation. Plain data in, requests out
// (signals); the controls run nothing themselves. A bad seed is refused
// here with a message; a scenario that fails to load is reported back
// through showMessage().
#pragma once

#include <QString>
#include <QVector>
#include <QWidget>
#include <functional>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace attendant::widgets {

struct ScenarioChoice {
  QString name;  // shown, e.g. "follow_lobby"
  QString path;  // the YAML file
};

// What Restart asks for: the scenario file and the seed (nullopt: the
// scenario's own).
struct RestartRequest {
  QString scenario_path;
  std::optional<quint64> seed;
};

// GUI thread only.
class SimulationControls : public QWidget {
  Q_OBJECT

 public:
  explicit SimulationControls(QWidget* parent = nullptr);

  // The choices of the scenario box; the current scenario stays selected
  // (and is added when it is not among them).
  void setScenarios(const QVector<ScenarioChoice>& scenarios);
  void setCurrentScenario(const QString& path);
  QString selectedScenario() const;
  // Where Browse opens.
  void setScenarioDirectory(const QString& directory) { directory_ = directory; }
  // Replaces Browse's file dialog (tests); returns the chosen file or "".
  void setFilePicker(std::function<QString(const QString& directory)> picker) {
    pick_file_ = std::move(picker);
  }
  // The seed the running simulation uses, shown next to the seed box.
  void setSeedInForce(quint64 seed);
  // Unavailable (remote robot, recorded session): every control disabled,
  // with `reason` as their tooltip.
  void setAvailable(bool available, const QString& reason = QString());
  void setPaused(bool paused);
  bool paused() const { return paused_; }
  // The outcome of the last request, on a line of its own under the
  // controls: an error stays until dismissed (its x) or replaced; a success
  // message goes after a few seconds.
  void showMessage(const QString& text, bool error);
  void dismissMessage();
  QString messageText() const;
  bool messageIsError() const { return message_error_; }

  QComboBox* scenarioBox() const { return scenario_; }
  QLineEdit* seedEdit() const { return seed_; }
  QPushButton* browseButton() const { return browse_; }
  QPushButton* restartButton() const { return restart_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* stepButton() const { return step_; }
  // The message line (hidden while there is no message).
  QWidget* messageLine() const { return message_line_; }

 signals:
  void restartRequested(const attendant::widgets::RestartRequest& request);
  void pauseToggled(bool paused);
  void stepRequested();

 private:
  void onBrowse();
  void onRestart();
  void onPauseClicked();
  void refreshButtons();
  int indexOfPath(const QString& path) const;

  QComboBox* scenario_;
  QPushButton* browse_;
  QLineEdit* seed_;
  QLabel* seed_in_force_;
  QPushButton* restart_;
  QPushButton* pause_;
  QPushButton* step_;
  QWidget* message_line_;
  QLabel* message_;
  QPushButton* dismiss_;
  QTimer* message_timer_;
  QString directory_;
  QString full_message_;
  std::function<QString(const QString&)> pick_file_;
  QString unavailable_reason_;
  bool available_ = true;
  bool paused_ = false;
  bool message_error_ = false;
};

// A seed as typed: nullopt for an empty text (the scenario's seed); an
// error names what is allowed.
struct SeedParse {
  std::optional<quint64> seed;
  QString error;  // empty when the text is valid
};
SeedParse parseSeedText(const QString& text);

}  // namespace attendant::widgets

Q_DECLARE_METATYPE(attendant::widgets::RestartRequest)
