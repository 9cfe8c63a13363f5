#include "widgets/membership_panel.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>

namespace attendant::widgets {
namespace {

const QColor kBackground(24, 26, 30);
const QColor kAxis(110, 115, 126);
const QColor kText(200, 205, 214);
const QColor kThreshold(255, 200, 60);
// Term colours, low to high.
const QColor kTermColors[] = {QColor(120, 170, 255), QColor(150, 220, 150), QColor(240, 170, 90),
                              QColor(230, 120, 200), QColor(230, 230, 120)};

constexpr int kColumns = 2;
constexpr double kMargin = 4.0;    // px between plots
constexpr double kLabelH = 14.0;   // px, the variable name above each plot
constexpr double kLabelPad = 3.0;  // px kept free between two term names

// x of a term's peak; the middle of its plateau when it has one (a
// trapezoid's name then sits over the flat top, not at its corner).
double peakX(const MembershipTerm& term) {
  double peak = -1.0;
  for (const QPointF& p : term.curve) peak = std::max(peak, p.y());
  double first = 0.0;
  double last = 0.0;
  bool found = false;
  for (const QPointF& p : term.curve) {
    if (p.y() < peak - 1e-9) {
      if (found) break;  // only the first plateau
      continue;
    }
    if (!found) first = p.x();
    last = p.x();
    found = true;
  }
  return (first + last) / 2.0;
}

}  // namespace

MembershipPanel::MembershipPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("membershipPanel");
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void MembershipPanel::setVariables(const QVector<MembershipVariable>& variables) {
  variables_ = variables;
  markers_ = QVector<QVector<MembershipMarker>>(variables_.size());
  thresholds_ = QVector<std::optional<double>>(variables_.size());
  update();
}

int MembershipPanel::indexOf(const QString& variable) const {
  for (int i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == variable) return i;
  }
  return -1;
}

void MembershipPanel::setMarkers(const QString& variable,
                                 const QVector<MembershipMarker>& markers) {
  const int i = indexOf(variable);
  if (i < 0) return;
  markers_[i] = markers;
  update();
}

void MembershipPanel::setThreshold(const QString& variable, std::optional<double> x) {
  const int i = indexOf(variable);
  if (i < 0) return;
  thresholds_[i] = x;
  update();
}

QVector<MembershipMarker> MembershipPanel::markers(const QString& variable) const {
  const int i = indexOf(variable);
  return i < 0 ? QVector<MembershipMarker>() : markers_[i];
}

QRectF MembershipPanel::plotRect(int variable) const {
  if (variable < 0 || variable >= variables_.size()) return {};
  const int rows = (static_cast<int>(variables_.size()) + kColumns - 1) / kColumns;
  const double cell_w = width() / static_cast<double>(kColumns);
  const double cell_h = height() / static_cast<double>(std::max(1, rows));
  const int col = variable % kColumns;
  const int row = variable / kColumns;
  // Room for the name above and the axis labels below.
  return QRectF(col * cell_w + kMargin + 2.0, row * cell_h + kLabelH + kMargin,
                cell_w - 2 * kMargin - 4.0, cell_h - 2 * kLabelH - 2 * kMargin);
}

double MembershipPanel::pixelX(int variable, double x) const {
  const QRectF r = plotRect(variable);
  const MembershipVariable& v = variables_[variable];
  const double span = v.max > v.min ? v.max - v.min : 1.0;
  return r.left() + (std::clamp(x, v.min, v.max) - v.min) / span * r.width();
}

QFont MembershipPanel::labelFont() const {
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() - 1.5));
  return small;
}

QVector<QRectF> MembershipPanel::termLabelRects(int variable) const {
  if (variable < 0 || variable >= variables_.size()) return {};
  const QRectF r = plotRect(variable);
  const QFontMetricsF metrics(labelFont());
  QVector<QRectF> placed;
  for (const MembershipTerm& term : variables_[variable].terms) {
    if (term.curve.isEmpty()) {
      placed.append(QRectF());
      continue;
    }
    const double w = metrics.horizontalAdvance(term.name);
    const double left =
        std::max(r.left(), std::min(pixelX(variable, peakX(term)) - w / 2.0, r.right() - w));
    // First free row from the top: names stay over their peak, and a name
    // that would touch an earlier one goes one line lower.
    QRectF label(left, r.top(), w, metrics.height());
    const auto collides = [&](const QRectF& candidate) {
      const QRectF padded = candidate.adjusted(-kLabelPad, 0, kLabelPad, 0);
      return std::any_of(placed.begin(), placed.end(),
                         [&](const QRectF& other) { return padded.intersects(other); });
    };
    while (collides(label)) label.translate(0, metrics.height());
    placed.append(label);
  }
  return placed;
}

void MembershipPanel::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), kBackground);
  painter.setFont(labelFont());
  const QFontMetricsF metrics(labelFont());
  for (int i = 0; i < variables_.size(); ++i) {
    const MembershipVariable& v = variables_[i];
    const QRectF r = plotRect(i);
    auto toPixel = [&](const QPointF& p) {
      return QPointF(pixelX(i, p.x()), r.bottom() - std::clamp(p.y(), 0.0, 1.0) * r.height());
    };
    painter.setPen(kText);
    painter.drawText(QRectF(r.left(), r.top() - kLabelH, r.width(), kLabelH),
                     Qt::AlignLeft | Qt::AlignVCenter, v.name);
    painter.setPen(QPen(kAxis, 1.0));
    painter.drawLine(r.bottomLeft(), r.bottomRight());
    painter.drawLine(r.bottomLeft(), r.topLeft());
    painter.drawText(QRectF(r.left(), r.bottom() + 1, 40, kLabelH), Qt::AlignLeft,
                     QString::number(v.min, 'g', 3));
    painter.drawText(QRectF(r.right() - 40, r.bottom() + 1, 40, kLabelH), Qt::AlignRight,
                     QString::number(v.max, 'g', 3));
    const QVector<QRectF> labels = termLabelRects(i);
    for (int t = 0; t < v.terms.size(); ++t) {
      const MembershipTerm& term = v.terms[t];
      if (term.curve.isEmpty()) continue;
      const QColor color = kTermColors[t % std::size(kTermColors)];
      QPainterPath path(toPixel(term.curve.front()));
      for (const QPointF& p : term.curve) path.lineTo(toPixel(p));
      painter.setPen(QPen(color, 1.5));
      painter.drawPath(path);
      painter.drawText(QPointF(labels[t].left(), labels[t].top() + metrics.ascent()), term.name);
    }
    if (thresholds_[i]) {
      painter.setPen(QPen(kThreshold, 1.0, Qt::DashLine));
      const double x = pixelX(i, *thresholds_[i]);
      painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    }
    for (const MembershipMarker& m : markers_[i]) {
      const double x = pixelX(i, m.x);
      painter.setPen(QPen(m.color, 2.0));
      painter.drawLine(QPointF(x, r.top() + metrics.height()), QPointF(x, r.bottom()));
      painter.drawText(QPointF(x + 2, r.bottom() - 2), m.label);
    }
  }
}

}  // namespace attendant::widgets
