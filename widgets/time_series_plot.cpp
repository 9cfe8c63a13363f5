#include "widgets/time_series_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

namespace attendant::widgets {
namespace {

constexpr double kLeftMargin = 48;
constexpr double kRightMargin = 8;
constexpr double kTopMargin = 20;
constexpr double kBottomMargin = 30;  // time labels and the state strip
constexpr double kStripHeight = 6;

// 1, 2 or 5 times a power of ten, close to range / 5.
double niceStep(double range) {
  const double raw = range / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (raw <= m * magnitude) return m * magnitude;
  }
  return 10.0 * magnitude;
}

}  // namespace

TimeSeriesPlot::TimeSeriesPlot(const QString& title, QWidget* parent)
    : QWidget(parent), title_(title) {
  setMinimumSize(240, 120);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

int TimeSeriesPlot::addSeries(const QString& name, const QColor& color, double width) {
  series_.append(Series{name, color, width, {}});
  return series_.size() - 1;
}

void TimeSeriesPlot::setBand(int lower_series, int upper_series, const QColor& fill) {
  band_ = Band{lower_series, upper_series, fill};
}

int TimeSeriesPlot::addThreshold(double value, const QColor& color, const QString& label) {
  thresholds_.append(Threshold{value, color, label});
  return thresholds_.size() - 1;
}

void TimeSeriesPlot::setThresholdValue(int index, double value) {
  if (index < 0 || index >= thresholds_.size()) return;
  thresholds_[index].value = value;
  update();
}

void TimeSeriesPlot::addSample(int series, double time_s, double value) {
  if (series < 0 || series >= series_.size() || !std::isfinite(value)) return;
  series_[series].samples.emplace_back(time_s, value);
  latest_t_ = std::max(latest_t_, time_s);
  trim();
  update();
}

void TimeSeriesPlot::setState(double time_s, const QColor& color, const QString& label) {
  if (!states_.empty() && states_.back().color == color && states_.back().label == label) return;
  states_.push_back(StateMark{time_s, color, label});
  update();
}

void TimeSeriesPlot::clear() {
  for (Series& s : series_) s.samples.clear();
  states_.clear();
  latest_t_ = 0.0;
  update();
}

void TimeSeriesPlot::trim() {
  // Keep a little more than the window so the left edge never shows a gap.
  const double keep_from = latest_t_ - 1.2 * window_s_;
  for (Series& s : series_) {
    while (!s.samples.empty() && s.samples.front().x() < keep_from) s.samples.pop_front();
  }
  while (states_.size() > 1 && states_[1].t < keep_from) states_.pop_front();
}

double TimeSeriesPlot::windowStart() const {
  // Until a whole window has passed the axis starts at 0 s rather than
  // showing negative times (stamps are seconds since the source started).
  return std::max(0.0, latest_t_ - window_s_);
}

QRectF TimeSeriesPlot::plotArea() const {
  return QRectF(kLeftMargin, kTopMargin, std::max(10.0, width() - kLeftMargin - kRightMargin),
                std::max(10.0, height() - kTopMargin - kBottomMargin));
}

std::pair<double, double> TimeSeriesPlot::valueRange() const {
  if (fixed_range_) return *fixed_range_;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const double from = windowStart();
  for (const Series& s : series_) {
    for (const QPointF& p : s.samples) {
      if (p.x() < from) continue;
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  for (const Threshold& t : thresholds_) {
    lo = std::min(lo, t.value);
    hi = std::max(hi, t.value);
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad};
}

QPointF TimeSeriesPlot::toWidget(double time_s, double value) const {
  const QRectF area = plotArea();
  const auto [lo, hi] = valueRange();
  const double t0 = windowStart();
  const double x = area.left() + (time_s - t0) / window_s_ * area.width();
  const double y = area.bottom() - (value - lo) / (hi - lo) * area.height();
  return QPointF(x, y);
}

void TimeSeriesPlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(22, 24, 29));
  const QRectF area = plotArea();
  const auto [lo, hi] = valueRange();
  const double t0 = windowStart();
  painter.setPen(QColor(200, 204, 212));
  painter.drawText(QRectF(kLeftMargin, 0, area.width(), kTopMargin), Qt::AlignVCenter,
                   title_ + (y_label_.isEmpty() ? QString() : "  [" + y_label_ + "]"));
  const QFont normal = painter.font();

  // Grid and axis labels.
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.5));
  painter.setFont(small);
  const double step = niceStep(hi - lo);
  // Multiples of the step counted in integers, so zero is exactly 0 (summing
  // steps labelled it "4.7e-18").
  for (double i = std::ceil(lo / step); i * step <= hi; ++i) {
    const double v = i * step;
    const double y = toWidget(t0, v).y();
    painter.setPen(QColor(50, 54, 62));
    painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
    painter.setPen(QColor(150, 155, 165));
    painter.drawText(QRectF(0, y - 8, kLeftMargin - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
                     QString::number(v, 'g', 3));
  }
  const double t_step = niceStep(window_s_);
  for (double t = std::ceil(t0 / t_step) * t_step; t <= t0 + window_s_ + 1e-9; t += t_step) {
    const double x = toWidget(t, lo).x();
    painter.setPen(QColor(50, 54, 62));
    painter.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
    painter.setPen(QColor(150, 155, 165));
    painter.drawText(QRectF(x - 30, area.bottom() + kStripHeight + 1, 60, 14), Qt::AlignCenter,
                     QString::number(t, 'f', t_step < 1 ? 1 : 0) + " s");
  }

  painter.save();
  painter.setClipRect(area.adjusted(0, -2, 0, kStripHeight + 2));
  painter.setRenderHint(QPainter::Antialiasing, true);

  // State strip below the plot area.
  for (std::size_t i = 0; i < states_.size(); ++i) {
    const double from = std::max(states_[i].t, t0);
    const double to = i + 1 < states_.size() ? states_[i + 1].t : latest_t_;
    if (to < t0) continue;
    const double x0 = toWidget(from, lo).x();
    const double x1 = toWidget(to, lo).x();
    painter.fillRect(QRectF(x0, area.bottom() + 1, std::max(1.0, x1 - x0), kStripHeight - 1),
                     states_[i].color);
  }

  if (band_ && band_->lower < series_.size() && band_->upper < series_.size()) {
    const auto& lower = series_[band_->lower].samples;
    const auto& upper = series_[band_->upper].samples;
    const std::size_t n = std::min(lower.size(), upper.size());
    if (n > 1) {
      QPainterPath path;
      path.moveTo(toWidget(upper[0].x(), upper[0].y()));
      for (std::size_t i = 1; i < n; ++i) path.lineTo(toWidget(upper[i].x(), upper[i].y()));
      for (std::size_t i = n; i-- > 0;) path.lineTo(toWidget(lower[i].x(), lower[i].y()));
      path.closeSubpath();
      painter.fillPath(path, band_->fill);
    }
  }
  for (const Threshold& t : thresholds_) {
    QPen pen(t.color, 1.2, Qt::DashLine);
    painter.setPen(pen);
    const double y = toWidget(t0, t.value).y();
    painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
    painter.drawText(QPointF(area.left() + 4, y - 3), t.label);
  }
  for (int s = 0; s < series_.size(); ++s) {
    if (band_ && (s == band_->lower || s == band_->upper)) continue;  // drawn as the band
    const Series& series = series_[s];
    if (series.samples.size() < 2) continue;
    QPainterPath path;
    path.moveTo(toWidget(series.samples[0].x(), series.samples[0].y()));
    for (std::size_t i = 1; i < series.samples.size(); ++i) {
      path.lineTo(toWidget(series.samples[i].x(), series.samples[i].y()));
    }
    painter.strokePath(path, QPen(series.color, series.width));
  }
  painter.restore();

  // Legend, top right beside the title; inside the plot area, top left, when
  // the widget is too narrow for both on one line.
  const QString title_text = title_ + (y_label_.isEmpty() ? QString() : "  [" + y_label_ + "]");
  const double title_end = kLeftMargin + QFontMetrics(normal).horizontalAdvance(title_text) + 12;
  struct Entry {
    QString name;
    QColor color;
    double width;
  };
  QVector<Entry> entries;
  double legend_width = 0;
  for (int s = 0; s < series_.size(); ++s) {
    if (band_ && s == band_->lower) continue;
    const QColor color = band_ && s == band_->upper ? band_->fill : series_[s].color;
    const double w = painter.fontMetrics().horizontalAdvance(series_[s].name) + 18;
    entries.append({series_[s].name, color, w});
    legend_width += w;
  }
  const bool inside = area.right() - legend_width < title_end;
  double x = inside ? area.left() + 4 : area.right() - legend_width;
  const double y = inside ? area.top() + 2 : 6;
  for (const Entry& entry : entries) {
    painter.fillRect(QRectF(x, y, 10, 8), entry.color);
    painter.setPen(QColor(200, 204, 212));
    painter.drawText(QPointF(x + 13, y + 8), entry.name);
    x += entry.width;
  }
  if (!states_.empty()) {
    painter.setPen(states_.back().color.lighter(130));
    painter.drawText(QRectF(area.left(), area.top(), area.width() - 4, 16),
                     Qt::AlignRight | Qt::AlignVCenter, states_.back().label);
  }
}

}  // namespace attendant::widgets
