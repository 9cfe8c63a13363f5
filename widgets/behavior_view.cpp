#include "widgets/behavior_view.h"

#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace attendant::widgets {
namespace {

constexpr int kMaxRows = 200;

QListWidget* makeList(const QString& name, QWidget* parent) {
  auto* list = new QListWidget(parent);
  list->setObjectName(name);
  list->setSelectionMode(QAbstractItemView::NoSelection);
  list->setFocusPolicy(Qt::NoFocus);
  return list;
}

QGroupBox* wrap(const QString& title, QWidget* content, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(content);
  return box;
}

void prependBounded(QListWidget* list, const QString& text) {
  list->insertItem(0, text);
  while (list->count() > kMaxRows) delete list->takeItem(list->count() - 1);
}

}  // namespace

BehaviorView::BehaviorView(QWidget* parent)
    : QWidget(parent),
      headline_(new QLabel(tr("no behaviour state yet"), this)),
      diagram_(new StateDiagram(this)),
      transitions_(makeList("behaviorTransitions", this)),
      speech_(makeList("behaviorSpeech", this)) {
  headline_->setObjectName("behaviorHeadline");
  headline_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(headline_);
  layout->addWidget(wrap(tr("State machine"), diagram_, this), 4);
  layout->addWidget(wrap(tr("Transitions (newest first)"), transitions_, this), 2);
  layout->addWidget(wrap(tr("Speech"), speech_, this), 2);
}

void BehaviorView::setMachine(const QString& behavior, const QStringList& states,
                              const QVector<StateDiagramEdge>& edges) {
  behavior_ = behavior;
  diagram_->setMachine(states, edges);
}

void BehaviorView::clear() {
  current_.clear();
  last_speech_.clear();
  diagram_->setCurrent(QString());
  diagram_->setLastTransition(QString(), QString());
  transitions_->clear();
  speech_->clear();
  headline_->setText(tr("no behaviour state yet"));
}

void BehaviorView::setCurrentState(const QString& behavior, const QString& state,
                                   const QString& reason, double since_s) {
  behavior_ = behavior;
  current_ = state;
  diagram_->setCurrent(state);
  headline_->setText(QString("<b>%1</b>: <span style='color:#7fd4ff'>%2</span> since %3 s<br>%4")
                         .arg(behavior.toHtmlEscaped(), state.toHtmlEscaped())
                         .arg(since_s, 0, 'f', 1)
                         .arg(reason.toHtmlEscaped()));
}

void BehaviorView::addTransition(double time_s, const QString& from, const QString& to,
                                 const QString& reason) {
  diagram_->setLastTransition(from, to);
  prependBounded(transitions_,
                 QString("%1 s  %2 \u2192 %3  (%4)").arg(time_s, 0, 'f', 2).arg(from, to, reason));
}

int BehaviorView::transitionCount() const { return transitions_->count(); }

void BehaviorView::addSpeech(double time_s, const QString& text) {
  last_speech_ = text;
  prependBounded(speech_, QString("%1 s  \u201c%2\u201d").arg(time_s, 0, 'f', 2).arg(text));
}

}  // namespace attendant::widgets
