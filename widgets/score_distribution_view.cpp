#include "widgets/score_distribution_view.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace attendant::widgets {
namespace {

constexpr double kLeftMargin = 42;
constexpr double kRightMargin = 8;
constexpr double kTopMargin = 20;     // the title and the legend
constexpr double kBottomMargin = 30;  // tick labels and the axis label

const QColor kBackground(22, 24, 29);
const QColor kText(200, 204, 212);
const QColor kDimText(150, 155, 165);
const QColor kGrid(50, 54, 62);
const QColor kAcceptedShade(142, 224, 142, 26);

QString shareText(double share) { return QString::number(100.0 * share, 'f', 0) + " %"; }

}  // namespace

const QColor ScoreDistributionView::kGenuineColor(76, 175, 80, 190);
const QColor ScoreDistributionView::kImpostorColor(229, 83, 83, 190);
const QColor ScoreDistributionView::kThresholdColor(255, 213, 79);

ScoreDistributionView::ScoreDistributionView(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setDistribution({});
}

void ScoreDistributionView::setDistribution(const ScoreDistribution& distribution) {
  distribution_ = distribution;
  if (!(distribution_.max > distribution_.min)) distribution_.max = distribution_.min + 1.0;
  genuine_counts_ = binned(distribution_.genuine);
  impostor_counts_ = binned(distribution_.impostor);
  setToolTip(tr("%1: %2 genuine and %3 impostor validation scores; threshold %4 (accepted %5)")
                 .arg(distribution_.title)
                 .arg(distribution_.genuine.size())
                 .arg(distribution_.impostor.size())
                 .arg(distribution_.threshold, 0, 'g', 3)
                 .arg(distribution_.accept_below ? tr("at or below") : tr("at or above")));
  update();
}

QVector<int> ScoreDistributionView::binned(const QVector<double>& scores) const {
  QVector<int> counts(kBins, 0);
  const double span = distribution_.max - distribution_.min;
  for (double s : scores) {
    if (!std::isfinite(s)) continue;
    const int bin = static_cast<int>(std::floor((s - distribution_.min) / span * kBins));
    ++counts[std::clamp(bin, 0, kBins - 1)];
  }
  return counts;
}

double ScoreDistributionView::topShare() const {
  double top = 0.0;
  const auto scan = [&top](const QVector<int>& counts, int total) {
    if (total == 0) return;
    for (int c : counts) top = std::max(top, static_cast<double>(c) / total);
  };
  scan(genuine_counts_, distribution_.genuine.size());
  scan(impostor_counts_, distribution_.impostor.size());
  return top > 0.0 ? top : 1.0;
}

QRectF ScoreDistributionView::plotArea() const {
  return QRectF(kLeftMargin, kTopMargin, std::max(10.0, width() - kLeftMargin - kRightMargin),
                std::max(10.0, height() - kTopMargin - kBottomMargin));
}

double ScoreDistributionView::xOf(double score) const {
  const QRectF area = plotArea();
  const double t = (score - distribution_.min) / (distribution_.max - distribution_.min);
  return area.left() + std::clamp(t, 0.0, 1.0) * area.width();
}

double ScoreDistributionView::yOf(double share) const {
  const QRectF area = plotArea();
  return area.bottom() - share / (1.05 * topShare()) * area.height();
}

void ScoreDistributionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  const QRectF area = plotArea();
  const ScoreDistribution& d = distribution_;
  const int n_genuine = d.genuine.size();
  const int n_impostor = d.impostor.size();

  painter.setPen(kText);
  painter.drawText(QRectF(4, 0, width() - 8, kTopMargin), Qt::AlignLeft | Qt::AlignVCenter,
                   d.title);
  QFont small = painter.font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.5));
  painter.setFont(small);

  // Legend, right-aligned in the title row.
  const QFontMetrics metrics(small);
  const QString genuine_text = tr("genuine (%1)").arg(n_genuine);
  const QString impostor_text = tr("impostor (%1)").arg(n_impostor);
  double x = width() - kRightMargin - metrics.horizontalAdvance(impostor_text);
  const double legend_y = kTopMargin / 2;
  painter.drawText(QPointF(x, legend_y + metrics.ascent() / 2.0 - 1), impostor_text);
  painter.fillRect(QRectF(x - 12, legend_y - 4, 8, 8), kImpostorColor);
  x -= 20 + metrics.horizontalAdvance(genuine_text);
  painter.drawText(QPointF(x, legend_y + metrics.ascent() / 2.0 - 1), genuine_text);
  painter.fillRect(QRectF(x - 12, legend_y - 4, 8, 8), kGenuineColor);

  // Axes: score ticks at every fifth bin edge, the share at the top.
  painter.setPen(kGrid);
  painter.drawLine(area.bottomLeft(), area.bottomRight());
  painter.drawLine(area.bottomLeft(), area.topLeft());
  for (int i = 0; i <= kBins; i += kBins / 4) {
    const double score = d.min + (d.max - d.min) * i / kBins;
    const double tick_x = xOf(score);
    painter.setPen(kGrid);
    painter.drawLine(QPointF(tick_x, area.bottom()), QPointF(tick_x, area.bottom() + 3));
    painter.setPen(kDimText);
    painter.drawText(QRectF(tick_x - 24, area.bottom() + 3, 48, 13), Qt::AlignCenter,
                     QString::number(score, 'g', 3));
  }
  painter.drawText(QRectF(area.left(), area.bottom() + 15, area.width(), 14), Qt::AlignCenter,
                   d.score_label);
  // The tallest bin's share, with a faint line at its height.
  const double top_y = yOf(topShare());
  painter.drawText(QRectF(0, top_y - 7, kLeftMargin - 4, 14), Qt::AlignRight | Qt::AlignVCenter,
                   shareText(topShare()));
  painter.setPen(kGrid);
  painter.drawLine(QPointF(area.left(), top_y), QPointF(area.right(), top_y));
  painter.setPen(kDimText);
  painter.drawText(QRectF(0, area.bottom() - 8, kLeftMargin - 4, 14),
                   Qt::AlignRight | Qt::AlignVCenter, "0");

  if (n_genuine == 0 && n_impostor == 0) {
    painter.setPen(kDimText);
    painter.drawText(area, Qt::AlignCenter, tr("no validation scores"));
    return;
  }

  // The accepted side of the threshold, shaded under the bars.
  const double threshold_x = xOf(d.threshold);
  const QRectF accepted =
      d.accept_below ? QRectF(QPointF(area.left(), area.top()), QPointF(threshold_x, area.bottom()))
                     : QRectF(QPointF(threshold_x, area.top()), area.bottomRight());
  painter.fillRect(accepted, kAcceptedShade);

  // Impostors first, genuine over them: where they overlap both show.
  const auto drawBars = [&](const QVector<int>& counts, int total, const QColor& color) {
    if (total == 0) return;
    for (int i = 0; i < kBins; ++i) {
      if (counts[i] == 0) continue;
      const double x0 = xOf(d.min + (d.max - d.min) * i / kBins);
      const double x1 = xOf(d.min + (d.max - d.min) * (i + 1) / kBins);
      const double y = yOf(static_cast<double>(counts[i]) / total);
      painter.fillRect(QRectF(QPointF(x0 + 0.5, y), QPointF(x1 - 0.5, area.bottom())), color);
    }
  };
  drawBars(impostor_counts_, n_impostor, kImpostorColor);
  drawBars(genuine_counts_, n_genuine, kGenuineColor);

  painter.setPen(QPen(kThresholdColor, 2.0));
  painter.drawLine(QPointF(threshold_x, area.top()), QPointF(threshold_x, area.bottom()));
  const QString label = (d.accept_below ? QString("\u2264 ") : QString("\u2265 ")) +
                        QString::number(d.threshold, 'g', 3);
  const double label_width = metrics.horizontalAdvance(label) + 4;
  // Beside the line, on the side with room for it.
  const double label_x =
      threshold_x + label_width + 4 <= area.right() ? threshold_x + 4 : threshold_x - label_width;
  painter.drawText(QRectF(label_x, area.top(), label_width, 14), Qt::AlignLeft | Qt::AlignVCenter,
                   label);
}

}  // namespace attendant::widgets
