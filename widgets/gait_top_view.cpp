#include "widgets/gait_top_view.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QStringList>
#include <algorithm>
#include <cmath>

namespace attendant::widgets {
namespace {

// The palette of TimeSeriesPlot, and its ZMP/COG series colours, so the top
// view and the plots beside it read as one.
const QColor kBackground(22, 24, 29);
const QColor kGrid(34, 37, 44);
const QColor kText(200, 204, 212);
const QColor kDimText(150, 155, 165);
const QColor kLeftFoot(70, 140, 230);   // the support strip's "left"
const QColor kRightFoot(70, 190, 100);  // and "right"
const QColor kPlanned(170, 175, 190);
const QColor kSupportFill(200, 200, 215, 60);
const QColor kSupportEdge(200, 200, 215, 150);
const QColor kZmpReference(255, 190, 80);
const QColor kZmpActual(240, 240, 240);
const QColor kCog(120, 180, 255);

constexpr double kViewSpan = 0.8;         // m shown across the widget's shorter side
constexpr double kStanceHeight = 0.58;    // the stance sits this far down: more room ahead
constexpr double kFollowTime = 0.25;      // s, time constant of the view easing to the stance
constexpr double kSnapDistance = 0.5;     // m: farther (a restart, a jump) snaps at once
constexpr double kReferenceRadius = 6.5;  // px
constexpr double kActualRadius = 3.5;     // px
constexpr double kCogRadius = 5.5;        // px

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

QColor footColor(bool left) { return left ? kLeftFoot : kRightFoot; }

QColor withAlpha(QColor color, int alpha) {
  color.setAlpha(alpha);
  return color;
}

// The classic COG symbol: a circle with two opposite quarters filled.
void drawCogSymbol(QPainter& painter, const QPointF& c, double r) {
  const QRectF box(c.x() - r, c.y() - r, 2 * r, 2 * r);
  painter.setPen(QPen(kCog, 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(box);
  painter.setPen(Qt::NoPen);
  painter.setBrush(kCog);
  painter.drawPie(box, 0, 90 * 16);
  painter.drawPie(box, 180 * 16, 90 * 16);
}

void drawReferenceSymbol(QPainter& painter, const QPointF& c, double r) {
  painter.setPen(QPen(kZmpReference, 2.0));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(c, r, r);
}

void drawActualSymbol(QPainter& painter, const QPointF& c, double r) {
  painter.setPen(QPen(kBackground, 1.0));
  painter.setBrush(kZmpActual);
  painter.drawEllipse(c, r, r);
}

// 1, 2 or 5 times a power of ten, at most `max_m`.
double niceLength(double max_m) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * magnitude <= max_m) return m * magnitude;
  }
  return magnitude;
}

}  // namespace

QPolygonF soleOutline(const GaitFootPose& foot, double length, double width) {
  const double c = std::cos(foot.yaw);
  const double s = std::sin(foot.yaw);
  QPolygonF outline;
  constexpr double kCorners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (const auto& corner : kCorners) {
    const double lx = corner[0] * length;
    const double ly = corner[1] * width;
    outline << QPointF(foot.x + c * lx - s * ly, foot.y + s * lx + c * ly);
  }
  return outline;
}

GaitTopView::GaitTopView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void GaitTopView::setState(const GaitTopState& state) {
  followStance(state);
  if (has_state_ && state.time_s < state_.time_s) trail_.clear();  // a restarted source
  state_ = state;
  has_state_ = true;
  trail_.push_back({state.time_s, state.zmp_actual});
  while (!trail_.empty() && trail_.front().time_s < state.time_s - kTrailSeconds) {
    trail_.pop_front();
  }
  update();
}

void GaitTopView::followStance(const GaitTopState& state) {
  const QPointF stance(0.5 * (state.left_foot.x + state.right_foot.x),
                       0.5 * (state.left_foot.y + state.right_foot.y));
  const double dt = state.time_s - state_.time_s;
  const QPointF jump = stance - view_centre_;
  if (!has_state_ || dt < 0.0 || std::hypot(jump.x(), jump.y()) > kSnapDistance) {
    view_centre_ = stance;
    view_heading_ = state.heading;
    return;
  }
  const double gain = 1.0 - std::exp(-dt / kFollowTime);
  view_centre_ += gain * jump;
  view_heading_ = wrapAngle(view_heading_ + gain * wrapAngle(state.heading - view_heading_));
}

void GaitTopView::clear() {
  has_state_ = false;
  state_ = GaitTopState{};
  trail_.clear();
  update();
}

double GaitTopView::pixelsPerMetre() const {
  return std::max(1, std::min(width(), height())) / kViewSpan;
}

QPointF GaitTopView::toWidget(const QPointF& p) const {
  // Heading up, the robot's left to the left of the picture.
  const QPointF d = p - view_centre_;
  const double c = std::cos(view_heading_);
  const double s = std::sin(view_heading_);
  const double forward = c * d.x() + s * d.y();
  const double left = -s * d.x() + c * d.y();
  const double ppm = pixelsPerMetre();
  return QPointF(0.5 * width() - left * ppm, kStanceHeight * height() - forward * ppm);
}

QPointF GaitTopView::toWalking(const QPointF& px) const {
  const double ppm = pixelsPerMetre();
  const double left = (0.5 * width() - px.x()) / ppm;
  const double forward = (kStanceHeight * height() - px.y()) / ppm;
  const double c = std::cos(view_heading_);
  const double s = std::sin(view_heading_);
  return view_centre_ + QPointF(c * forward - s * left, s * forward + c * left);
}

void GaitTopView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  drawGrid(painter);
  if (!has_state_) {
    painter.setPen(kDimText);
    painter.drawText(rect(), Qt::AlignCenter, tr("no gait state yet"));
    drawScaleBar(painter);
    return;
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  QPolygonF polygon;
  for (const QPointF& p : state_.support_polygon) polygon << toWidget(p);
  painter.setPen(QPen(kSupportEdge, 1.0));
  painter.setBrush(kSupportFill);
  painter.drawPolygon(polygon);
  drawPlanned(painter);
  drawFoot(painter, state_.left_foot, state_.left_on_ground);
  drawFoot(painter, state_.right_foot, state_.right_on_ground);
  drawMarkers(painter);
  painter.setRenderHint(QPainter::Antialiasing, false);
  drawScaleBar(painter);
  drawLegend(painter);
}

void GaitTopView::drawGrid(QPainter& painter) const {
  // 10 cm squares fixed to the floor, so the picture shows the robot walking.
  const double step = 0.1 * pixelsPerMetre() >= 12.0 ? 0.1 : 0.5;
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  for (const QPointF& corner :
       {QPointF(0, 0), QPointF(width(), 0), QPointF(0, height()), QPointF(width(), height())}) {
    const QPointF w = toWalking(corner);
    lo_x = std::min(lo_x, w.x());
    hi_x = std::max(hi_x, w.x());
    lo_y = std::min(lo_y, w.y());
    hi_y = std::max(hi_y, w.y());
  }
  painter.setPen(kGrid);
  for (double x = std::ceil(lo_x / step) * step; x <= hi_x; x += step) {
    painter.drawLine(toWidget({x, lo_y}), toWidget({x, hi_y}));
  }
  for (double y = std::ceil(lo_y / step) * step; y <= hi_y; y += step) {
    painter.drawLine(toWidget({lo_x, y}), toWidget({hi_x, y}));
  }
}

void GaitTopView::drawPlanned(QPainter& painter) const {
  for (std::size_t i = 0; i < state_.planned.size(); ++i) {
    const GaitFootPose& step = state_.planned[i];
    QPolygonF sole;
    for (const QPointF& p : soleOutline(step, state_.foot_length, state_.foot_width)) {
      sole << toWidget(p);
    }
    // The swing target in its foot's colour, the later ones grey.
    const QColor color = i == 0 ? footColor(step.left) : withAlpha(kPlanned, 170);
    painter.setPen(QPen(color, i == 0 ? 1.5 : 1.0, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolygon(sole);
  }
}

void GaitTopView::drawFoot(QPainter& painter, const GaitFootPose& foot, bool on_ground) const {
  QPolygonF sole;
  for (const QPointF& p : soleOutline(foot, state_.foot_length, state_.foot_width)) {
    sole << toWidget(p);
  }
  const QColor color = footColor(foot.left);
  // A swinging foot is drawn where it lifted off, dotted and unfilled.
  painter.setPen(QPen(color, on_ground ? 2.0 : 1.5, on_ground ? Qt::SolidLine : Qt::DotLine));
  painter.setBrush(on_ground ? QBrush(withAlpha(color, 45)) : QBrush(Qt::NoBrush));
  painter.drawPolygon(sole);
  painter.setPen(withAlpha(color, on_ground ? 255 : 140));
  const QPointF c = toWidget({foot.x, foot.y});
  painter.drawText(QRectF(c.x() - 10, c.y() - 10, 20, 20), Qt::AlignCenter,
                   foot.left ? tr("L") : tr("R"));
}

void GaitTopView::drawMarkers(QPainter& painter) const {
  // The actual ZMP's recent path, fading with age.
  for (std::size_t i = 1; i < trail_.size(); ++i) {
    const double age = state_.time_s - trail_[i].time_s;
    const int alpha = static_cast<int>(200.0 * (1.0 - age / kTrailSeconds));
    painter.setPen(QPen(withAlpha(kZmpActual, std::clamp(alpha, 0, 255)), 1.2));
    painter.drawLine(toWidget(trail_[i - 1].zmp), toWidget(trail_[i].zmp));
  }
  drawCogSymbol(painter, toWidget(state_.cog), kCogRadius);
  drawReferenceSymbol(painter, toWidget(state_.zmp_reference), kReferenceRadius);
  drawActualSymbol(painter, toWidget(state_.zmp_actual), kActualRadius);
}

void GaitTopView::drawScaleBar(QPainter& painter) const {
  const double ppm = pixelsPerMetre();
  const double length_m = niceLength(90.0 / ppm);
  const double x0 = 10;
  const double y = height() - 10;
  const double x1 = x0 + length_m * ppm;
  painter.setPen(QPen(kText, 1.5));
  painter.drawLine(QPointF(x0, y), QPointF(x1, y));
  painter.drawLine(QPointF(x0, y - 4), QPointF(x0, y + 1));
  painter.drawLine(QPointF(x1, y - 4), QPointF(x1, y + 1));
  const QString label = length_m < 1.0 ? tr("%1 cm").arg(length_m * 100.0, 0, 'g', 3)
                                       : tr("%1 m").arg(length_m, 0, 'g', 3);
  painter.drawText(QRectF(x0, y - 18, x1 - x0, 14), Qt::AlignCenter, label);
}

void GaitTopView::drawLegend(QPainter& painter) const {
  // Compact, in the bottom right corner (behind the robot's right foot, where
  // least happens); the feet carry their L and R, the phase is written on top.
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 2.0));
  painter.setFont(small);
  const QFontMetricsF metrics(small);
  const QStringList labels = {tr("planned"), tr("support"), tr("ZMP ref"), tr("ZMP actual"),
                              tr("COG")};
  double text_width = 0;
  for (const QString& label : labels)
    text_width = std::max(text_width, metrics.horizontalAdvance(label));
  const double row = metrics.height();
  const QRectF box(width() - text_width - 28, height() - labels.size() * row - 8, text_width + 24,
                   labels.size() * row + 4);
  painter.setPen(Qt::NoPen);
  painter.setBrush(withAlpha(kBackground, 200));
  painter.drawRect(box);
  const double x = box.left() + 4;
  auto centre = [&](int i) { return QPointF(x + 7, box.top() + 2 + (i + 0.5) * row); };
  painter.setRenderHint(QPainter::Antialiasing, true);
  auto swatch = [&](int i, const QColor& edge, const QBrush& fill, Qt::PenStyle style) {
    painter.setPen(QPen(edge, 1.2, style));
    painter.setBrush(fill);
    painter.drawRect(QRectF(centre(i) - QPointF(6, 3.5), QSizeF(12, 7)));
  };
  swatch(0, kPlanned, Qt::NoBrush, Qt::DashLine);
  swatch(1, kSupportEdge, kSupportFill, Qt::SolidLine);
  drawReferenceSymbol(painter, centre(2), 4.0);
  drawActualSymbol(painter, centre(3), 3.0);
  drawCogSymbol(painter, centre(4), 4.0);
  painter.setPen(kText);
  for (int i = 0; i < labels.size(); ++i) {
    painter.drawText(QRectF(x + 17, centre(i).y() - row / 2, text_width + 2, row), Qt::AlignVCenter,
                     labels[i]);
  }

  // The phase, top left, in the support foot's colour (that of the time plots' strip).
  const bool single = state_.left_on_ground != state_.right_on_ground;
  const QString phase = !single                 ? tr("double support")
                        : state_.left_on_ground ? tr("single support: left")
                                                : tr("single support: right");
  painter.setFont(font());
  painter.setPen(single ? footColor(state_.left_on_ground) : kText);
  painter.drawText(QRectF(8, 4, width() - 16, 16), Qt::AlignLeft | Qt::AlignVCenter, phase);
}

}  // namespace attendant::widgets
