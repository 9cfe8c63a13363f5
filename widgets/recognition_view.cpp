#include "widgets/recognition_view.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QPainter>
#include <QRegularExpression>
#include <QToolTip>
#include <algorithm>

namespace attendant::widgets {
namespace {

constexpr double kMargin = 8;
constexpr double kLabelWidth = 52;
constexpr double kBarHeight = 12;
constexpr double kBarGap = 3;
constexpr double kHeaderHeight = 18;
constexpr double kRuleIndent = 8;
constexpr double kRuleGap = 2;  // px between two wrapped rules
const char* const kBarNames[] = {"face", "body", "dress", "fused"};
constexpr int kWrap = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;

// "body_similarity is HIGH" -> "body HIGH"; "x is not HIGH" -> "x not HIGH".
QString compactProposition(const QString& proposition) {
  static const QRegularExpression kIs(QStringLiteral("^\\s*(\\S+)\\s+is\\s+(.+?)\\s*$"),
                                      QRegularExpression::CaseInsensitiveOption);
  const QRegularExpressionMatch m = kIs.match(proposition);
  if (!m.hasMatch()) return proposition.trimmed();
  return m.captured(1).section('_', 0, 0) + ' ' + m.captured(2);
}

}  // namespace

QString compactRule(const QString& rule) {
  static const QRegularExpression kRule(
      QStringLiteral("^\\s*if\\s+(.+?)\\s+then\\s+(.+?)\\s*(\\(\\s*([-+0-9.eE]+)\\s*\\))?\\s*$"),
      QRegularExpression::CaseInsensitiveOption);
  static const QRegularExpression kJunction(QStringLiteral("\\s+(and|or)\\s+"),
                                            QRegularExpression::CaseInsensitiveOption);
  const QRegularExpressionMatch m = kRule.match(rule);
  if (!m.hasMatch()) return rule;
  const QString antecedent = m.captured(1);
  QString out;
  int from = 0;
  QRegularExpressionMatchIterator it = kJunction.globalMatch(antecedent);
  while (it.hasNext()) {
    const QRegularExpressionMatch j = it.next();
    out += compactProposition(antecedent.mid(from, j.capturedStart() - from));
    out += j.captured(1).compare(QLatin1String("and"), Qt::CaseInsensitive) == 0
               ? QStringLiteral(" \u2227 ")
               : QStringLiteral(" \u2228 ");
    from = j.capturedEnd();
  }
  out += compactProposition(antecedent.mid(from));
  out += QStringLiteral(" \u2192 ") + compactProposition(m.captured(2));
  if (!m.captured(4).isEmpty()) out += QStringLiteral("  ") + m.captured(4);
  return out;
}

RecognitionView::RecognitionView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 120); }

void RecognitionView::setPeople(const QVector<PersonScores>& people, double accept_threshold) {
  people_ = people;
  threshold_ = accept_threshold;
  updateMinimumHeight();
  update();
}

// The wrapped rules' height depends on the width, so the height the rows
// need is recomputed whenever the dock is resized.
void RecognitionView::updateMinimumHeight() {
  setMinimumHeight(static_cast<int>(rowTop(people_.size()) + kMargin));
}

void RecognitionView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  updateMinimumHeight();
}

int RecognitionView::rulesShown(int person) const {
  return std::min(kRulesShown, static_cast<int>(people_[person].fired_rules.size()));
}

double RecognitionView::ruleTextWidth() const {
  return std::max(40.0, width() - 2 * kMargin - kRuleIndent);
}

double RecognitionView::ruleHeight(const QString& text) const {
  const QFontMetricsF metrics(font());
  const QRectF bounds(0, 0, ruleTextWidth(), 1e6);
  return metrics.boundingRect(bounds, kWrap, text).height();
}

double RecognitionView::rowHeight(int person) const {
  double rules = 0;
  for (int r = 0; r < rulesShown(person); ++r) rules += ruleHeight(ruleText(person, r)) + kRuleGap;
  return kHeaderHeight + kBarCount * (kBarHeight + kBarGap) + rules + kMargin;
}

double RecognitionView::rowTop(int person) const {
  double top = kMargin;
  for (int i = 0; i < person && i < people_.size(); ++i) top += rowHeight(i);
  return top;
}

std::optional<double> RecognitionView::value(int person, Bar bar) const {
  const PersonScores& p = people_[person];
  switch (bar) {
    case kFace:
      return p.face;
    case kBody:
      return p.body;
    case kDress:
      return p.dress;
    case kFused:
      return p.fused;
    default:
      return std::nullopt;
  }
}

QRectF RecognitionView::barFrame(int person, Bar bar) const {
  if (person < 0 || person >= people_.size() || bar < 0 || bar >= kBarCount) return QRectF();
  const double top = rowTop(person) + kHeaderHeight + bar * (kBarHeight + kBarGap);
  const double left = kMargin + kLabelWidth;
  const double width = std::max(20.0, this->width() - left - kMargin - 40);
  return QRectF(left, top, width, kBarHeight);
}

QRectF RecognitionView::barFill(int person, Bar bar) const {
  const QRectF frame = barFrame(person, bar);
  if (frame.isNull()) return QRectF();
  const auto v = value(person, bar);
  if (!v) return QRectF();
  QRectF fill = frame;
  fill.setWidth(frame.width() * std::clamp(*v, 0.0, 1.0));
  return fill;
}

double RecognitionView::thresholdX() const {
  const double left = kMargin + kLabelWidth;
  const double width = std::max(20.0, this->width() - left - kMargin - 40);
  return left + width * threshold_;
}

QString RecognitionView::ruleText(int person, int rule) const {
  if (person < 0 || person >= people_.size() || rule < 0 || rule >= rulesShown(person)) return {};
  return compactRule(people_[person].fired_rules[rule]);
}

QString RecognitionView::ruleToolTip(int person, int rule) const {
  if (person < 0 || person >= people_.size() || rule < 0 || rule >= rulesShown(person)) return {};
  return people_[person].fired_rules[rule];
}

QRectF RecognitionView::ruleRect(int person, int rule) const {
  if (person < 0 || person >= people_.size() || rule < 0 || rule >= rulesShown(person)) return {};
  double y = barFrame(person, kFused).bottom() + kBarGap;
  for (int r = 0; r < rule; ++r) y += ruleHeight(ruleText(person, r)) + kRuleGap;
  return QRectF(kMargin + kRuleIndent, y, ruleTextWidth(), ruleHeight(ruleText(person, rule)));
}

bool RecognitionView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    for (int p = 0; p < people_.size(); ++p) {
      for (int r = 0; r < rulesShown(p); ++r) {
        if (ruleRect(p, r).contains(help->pos())) {
          QToolTip::showText(help->globalPos(), ruleToolTip(p, r), this);
          return true;
        }
      }
    }
    QToolTip::hideText();
    event->ignore();
    return true;
  }
  return QWidget::event(event);
}

void RecognitionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(22, 24, 29));
  if (people_.isEmpty()) {
    painter.setPen(QColor(150, 155, 165));
    painter.drawText(rect(), Qt::AlignCenter, tr("no recognition results yet"));
    return;
  }
  for (int p = 0; p < people_.size(); ++p) {
    const PersonScores& person = people_[p];
    const double top = rowTop(p);
    const QColor decision = person.accepted ? QColor(240, 110, 60) : QColor(150, 155, 165);
    painter.setPen(decision);
    QFont bold = font();
    bold.setBold(true);
    painter.setFont(bold);
    painter.drawText(
        QRectF(kMargin, top, width() - 2 * kMargin, kHeaderHeight),
        Qt::AlignLeft | Qt::AlignVCenter,
        person.label + (person.accepted ? tr("  \u2014 USER") : tr("  \u2014 not the user")));
    painter.setFont(font());
    for (int b = 0; b < kBarCount; ++b) {
      const Bar bar = static_cast<Bar>(b);
      const QRectF frame = barFrame(p, bar);
      painter.setPen(QColor(170, 175, 185));
      painter.drawText(QRectF(kMargin, frame.top() - 2, kLabelWidth - 4, kBarHeight + 4),
                       Qt::AlignLeft | Qt::AlignVCenter, tr(kBarNames[b]));
      painter.fillRect(frame, QColor(40, 44, 52));
      const auto v = value(p, bar);
      if (v) {
        const QColor color = bar == kFused ? decision : QColor(80, 150, 230);
        painter.fillRect(barFill(p, bar), color);
        painter.drawText(QRectF(frame.right() + 4, frame.top() - 2, 40, kBarHeight + 4),
                         Qt::AlignLeft | Qt::AlignVCenter, QString::number(*v, 'f', 2));
      } else {
        painter.setPen(QColor(110, 115, 125));
        painter.drawText(frame, Qt::AlignCenter, tr("missing"));
      }
    }
    const QRectF fused = barFrame(p, kFused);
    painter.setPen(QPen(QColor(255, 230, 90), 2));
    painter.drawLine(QPointF(thresholdX(), fused.top() - 2),
                     QPointF(thresholdX(), fused.bottom() + 2));
    painter.setPen(QColor(190, 195, 205));
    for (int r = 0; r < rulesShown(p); ++r) painter.drawText(ruleRect(p, r), kWrap, ruleText(p, r));
  }
}

}  // namespace attendant::widgets
