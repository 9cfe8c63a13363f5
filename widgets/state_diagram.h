// A behaviour's state machine drawn as a graph: the states as boxes around
// an ellipse, the transitions as arrows. The current state is filled, the
// arrows leaving it are bright and carry their triggers (what the robot is
// waiting for, what the operator can say), and the last transition taken is
// marked, so an operator sees at a glance where the robot is and what can
// move it on.
#pragma once

#include <QColor>
#include <QFontMetricsF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>

namespace attendant::widgets {

struct StateDiagramEdge {
  QString from;
  QString to;
  QString trigger;  // a command name or the condition that changes the state
};

// An arrow's label: its triggers joined with ", ", or as many as fit in
// `max_width` (pixels of `metrics`) followed by "+N" for the rest (the
// escort's stop has five triggers; written out they cross the boxes). At
// least the first trigger is kept.
QString triggerLabel(const QStringList& triggers, const QFontMetricsF& metrics, double max_width);

// GUI thread only.
class StateDiagram : public QWidget {
  Q_OBJECT

 public:
  static const QColor kCurrentFill;
  static const QColor kStateFill;

  explicit StateDiagram(QWidget* parent = nullptr);

  // States in display order (clockwise from the top); edges naming unknown
  // states add them.
  void setMachine(const QStringList& states, const QVector<StateDiagramEdge>& edges);
  // A state not in the machine is appended.
  void setCurrent(const QString& state);
  void setLastTransition(const QString& from, const QString& to);

  QString current() const { return current_; }
  QStringList states() const { return states_; }
  // Triggers of the edges leaving the current state ("GO_FORWARD", ...).
  QStringList exits() const;
  // Where a state's box is drawn at the widget's current size (tests).
  QRectF stateRect(const QString& state) const;

  QSize minimumSizeHint() const override { return {260, 200}; }
  QSize sizeHint() const override { return {420, 320}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void addState(const QString& state);
  QRectF boxAt(int index) const;

  QStringList states_;
  QVector<StateDiagramEdge> edges_;
  QString current_;
  QString last_from_;
  QString last_to_;
};

}  // namespace attendant::widgets
