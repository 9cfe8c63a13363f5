#include "widgets/state_diagram.h"

#include <QFontMetricsF>
#include <QLineF>
#include <QMap>
#include <QPainter>
#include <QPainterPath>
#include <QtMath>
#include <algorithm>
#include <utility>

namespace attendant::widgets {
namespace {

const QColor kBackground(24, 26, 30);
const QColor kIdleEdge(95, 100, 112);
const QColor kExitEdge(127, 212, 255);
const QColor kLastEdge(255, 170, 60);
const QColor kText(215, 220, 228);
const QColor kBorder(120, 126, 138);

constexpr double kBoxPadding = 6.0;   // px around the state name
constexpr double kArrowLength = 8.0;  // px
// px: a pair of opposite edges (a->b, b->a) is drawn side by side.
constexpr double kOppositeOffset = 5.0;

// Where the segment from the box centre towards `towards` leaves the box.
QPointF boxExit(const QRectF& box, const QPointF& towards) {
  const QPointF c = box.center();
  const QPointF d = towards - c;
  const double sx = d.x() != 0.0 ? (box.width() / 2.0) / std::abs(d.x()) : 1e9;
  const double sy = d.y() != 0.0 ? (box.height() / 2.0) / std::abs(d.y()) : 1e9;
  return c + d * std::min({sx, sy, 1.0});
}

// An edge as drawn: straight between the two columns, bowed towards the
// middle within a column (a straight line there would run through the
// boxes between the two states).
struct EdgeShape {
  QPointF from;
  QPointF control;  // quadratic Bezier control point (the midpoint when straight)
  QPointF to;

  QPointF at(double t) const {
    const double u = 1.0 - t;
    return u * u * from + 2.0 * u * t * control + t * t * to;
  }
};

EdgeShape edgeShape(const QRectF& a, const QRectF& b, double middle_x, double offset) {
  QPointF ca = a.center();
  QPointF cb = b.center();
  const bool same_column = (ca.x() < middle_x) == (cb.x() < middle_x);
  if (!same_column) {
    // Opposite edges side by side.
    const QLineF centres(ca, cb);
    const QPointF normal = centres.normalVector().unitVector().p2() - centres.p1();
    ca += normal * offset;
    cb += normal * offset;
    const QPointF p = boxExit(a, cb);
    const QPointF q = boxExit(b, ca);
    return {p, (p + q) / 2.0, q};
  }
  const double inward = ca.x() < middle_x ? 1.0 : -1.0;
  const double bow = 0.35 * std::abs(cb.y() - ca.y()) + 18.0 + 2.0 * std::abs(offset);
  const QPointF control((ca.x() + cb.x()) / 2.0 + inward * bow, (ca.y() + cb.y()) / 2.0);
  return {boxExit(a, control), control, boxExit(b, control)};
}

void drawEdge(QPainter& painter, const EdgeShape& edge) {
  QPainterPath path(edge.from);
  path.quadTo(edge.control, edge.to);
  painter.setBrush(Qt::NoBrush);
  painter.drawPath(path);
  const QPointF direction = edge.to - edge.at(0.9);
  const double angle = std::atan2(direction.y(), direction.x());
  const QPointF tip = edge.to;
  const QPointF left =
      tip - QPointF(std::cos(angle - M_PI / 7), std::sin(angle - M_PI / 7)) * kArrowLength;
  const QPointF right =
      tip - QPointF(std::cos(angle + M_PI / 7), std::sin(angle + M_PI / 7)) * kArrowLength;
  QPainterPath head(tip);
  head.lineTo(left);
  head.lineTo(right);
  head.closeSubpath();
  painter.fillPath(head, painter.pen().color());
}

// Moves `plate` up or down in steps until it overlaps none of `taken`.
QRectF freeSpot(QRectF plate, const QVector<QRectF>& taken, double limit) {
  const QRectF start = plate;
  for (int step = 1; step < 40; ++step) {
    const bool clear = std::none_of(taken.begin(), taken.end(),
                                    [&](const QRectF& r) { return r.intersects(plate); });
    if (clear && plate.top() >= 0.0 && plate.bottom() <= limit) return plate;
    const double shift = (step + 1) / 2 * (plate.height() / 2.0 + 1.0) * (step % 2 ? 1 : -1);
    plate = start.translated(0.0, shift);
  }
  return start;
}

}  // namespace

QString triggerLabel(const QStringList& triggers, const QFontMetricsF& metrics, double max_width) {
  QString text = triggers.join(", ");
  for (int shown = triggers.size() - 1; shown >= 1 && metrics.horizontalAdvance(text) > max_width;
       --shown) {
    text = QStringList(triggers.mid(0, shown)).join(", ") +
           QString(" +%1").arg(triggers.size() - shown);
  }
  return text;
}

const QColor StateDiagram::kCurrentFill(30, 110, 170);
const QColor StateDiagram::kStateFill(44, 47, 54);

StateDiagram::StateDiagram(QWidget* parent) : QWidget(parent) {
  setObjectName("stateDiagram");
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void StateDiagram::addState(const QString& state) {
  if (!state.isEmpty() && !states_.contains(state)) states_.append(state);
}

void StateDiagram::setMachine(const QStringList& states, const QVector<StateDiagramEdge>& edges) {
  states_.clear();
  for (const QString& s : states) addState(s);
  edges_ = edges;
  for (const StateDiagramEdge& e : edges_) {
    addState(e.from);
    addState(e.to);
  }
  addState(current_);
  update();
}

void StateDiagram::setCurrent(const QString& state) {
  current_ = state;
  addState(state);
  update();
}

void StateDiagram::setLastTransition(const QString& from, const QString& to) {
  last_from_ = from;
  last_to_ = to;
  update();
}

QStringList StateDiagram::exits() const {
  QStringList out;
  for (const StateDiagramEdge& e : edges_) {
    if (e.from == current_ && !out.contains(e.trigger)) out.append(e.trigger);
  }
  return out;
}

QRectF StateDiagram::boxAt(int index) const {
  // Clockwise from the top: the first half of the states down the right
  // column, the rest up the left one, the columns bulging outwards in the
  // middle like an ellipse. Columns (not a circle) because the docks are
  // narrow and the names long: boxes on a circle's top and bottom collide.
  const QFontMetricsF metrics(font());
  const QString& name = states_[index];
  const QSizeF size(metrics.horizontalAdvance(name) + 2 * kBoxPadding,
                    metrics.height() + 2 * kBoxPadding);
  double widest = 0.0;
  for (const QString& s : states_) widest = std::max(widest, metrics.horizontalAdvance(s));
  const double half_box = widest / 2.0 + kBoxPadding;
  const int n = static_cast<int>(states_.size());
  const int right = (n + 1) / 2;
  const bool on_right = index < right;
  const int count = on_right ? right : n - right;
  const int k = on_right ? index : (n - 1 - index);  // top to bottom within the column
  const double row = (height() - 8.0) / std::max(1, count);
  const double y = 4.0 + row * (k + 0.5);
  const double reach = std::max(half_box + 4.0, width() / 2.0 - half_box - 4.0);
  const double bulge = std::sin(M_PI * (k + 0.5) / std::max(1, count));
  const double offset = std::max(half_box + 4.0, reach * (0.8 + 0.2 * bulge));
  const double x = width() / 2.0 + (on_right ? offset : -offset);
  return QRectF(QPointF(x, y) - QPointF(size.width() / 2.0, size.height() / 2.0), size);
}

QRectF StateDiagram::stateRect(const QString& state) const {
  const int index = states_.indexOf(state);
  return index < 0 ? QRectF() : boxAt(index);
}

void StateDiagram::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), kBackground);
  QVector<QRectF> boxes;
  for (int i = 0; i < states_.size(); ++i) boxes.append(boxAt(i));

  // One arrow per (from, to); its triggers are listed together.
  QMap<QPair<QString, QString>, QStringList> arrows;
  for (const StateDiagramEdge& e : edges_) {
    QStringList& triggers = arrows[qMakePair(e.from, e.to)];
    if (!triggers.contains(e.trigger)) triggers.append(e.trigger);
  }
  // Dim arrows first so the bright ones are drawn over them.
  QVector<std::pair<EdgeShape, QStringList>> exits;
  QVector<EdgeShape> last;
  for (auto it = arrows.cbegin(); it != arrows.cend(); ++it) {
    const int a = states_.indexOf(it.key().first);
    const int b = states_.indexOf(it.key().second);
    if (a < 0 || b < 0) continue;
    const bool opposite = arrows.contains(qMakePair(it.key().second, it.key().first));
    const EdgeShape shape =
        edgeShape(boxes[a], boxes[b], width() / 2.0, opposite ? kOppositeOffset : 0.0);
    if (it.key().first == last_from_ && it.key().second == last_to_) last.append(shape);
    if (it.key().first == current_) {
      exits.append({shape, it.value()});
      continue;
    }
    painter.setPen(QPen(kIdleEdge, 1.0));
    drawEdge(painter, shape);
  }
  for (const EdgeShape& shape : last) {
    painter.setPen(QPen(kLastEdge, 2.5));
    drawEdge(painter, shape);
  }
  for (const auto& [shape, triggers] : exits) {
    painter.setPen(QPen(kExitEdge, 2.0));
    drawEdge(painter, shape);
  }

  for (int i = 0; i < states_.size(); ++i) {
    const bool active = states_[i] == current_;
    painter.setPen(QPen(active ? kExitEdge : kBorder, active ? 2.0 : 1.0));
    painter.setBrush(active ? kCurrentFill : kStateFill);
    painter.drawRoundedRect(boxes[i], 5, 5);
    painter.setPen(active ? Qt::white : kText);
    painter.drawText(boxes[i], Qt::AlignCenter, states_[i]);
  }

  // Trigger labels last, on a dark plate, placed where no box or earlier
  // label is, so each stays readable.
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() - 1.5));
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  QVector<QRectF> taken = boxes;
  for (const auto& [shape, triggers] : exits) {
    const QString text = triggerLabel(triggers, metrics, 0.4 * width());
    QRectF plate(0, 0, metrics.horizontalAdvance(text) + 6, metrics.height() + 2);
    plate.moveCenter(shape.at(0.5));
    plate.moveLeft(std::clamp(plate.left(), 0.0, std::max(0.0, width() - plate.width())));
    plate = freeSpot(plate, taken, height());
    taken.append(plate);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(10, 12, 16, 220));
    painter.drawRect(plate);
    painter.setPen(kExitEdge);
    painter.drawText(plate, Qt::AlignCenter, text);
  }
}

}  // namespace attendant::widgets
