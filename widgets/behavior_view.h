// The active behaviour's state machine: its states with the current one
// highlighted, the last transitions with reasons, and what the robot said.
#pragma once

#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>

#include "widgets/state_diagram.h"

class QLabel;
class QListWidget;

namespace attendant::widgets {

// GUI thread only.
class BehaviorView : public QWidget {
  Q_OBJECT

 public:
  explicit BehaviorView(QWidget* parent = nullptr);

  // The states of the machine, in display order, and its transitions. A
  // state reported later that is not in the list is appended.
  void setMachine(const QString& behavior, const QStringList& states,
                  const QVector<StateDiagramEdge>& edges);
  void setCurrentState(const QString& behavior, const QString& state, const QString& reason,
                       double since_s);
  void addTransition(double time_s, const QString& from, const QString& to, const QString& reason);
  void addSpeech(double time_s, const QString& text);
  // Forgets the state, the transitions and the speech (a restarted run); the
  // machine stays.
  void clear();

  QString behavior() const { return behavior_; }
  QString currentState() const { return current_; }
  int transitionCount() const;
  QString lastSpeech() const { return last_speech_; }
  const StateDiagram* diagram() const { return diagram_; }

 private:
  QLabel* headline_;
  StateDiagram* diagram_;
  QListWidget* transitions_;
  QListWidget* speech_;
  QString behavior_;
  QString current_;
  QString last_speech_;
};

}  // namespace attendant::widgets
