#include "widgets/gait_view.h"

#include <QLabel>
#include <QVBoxLayout>

#include "widgets/time_series_plot.h"

namespace attendant::widgets {
namespace {

QColor supportColor(GaitSample::Support support) {
  switch (support) {
    case GaitSample::Support::kDouble:
      return QColor(110, 114, 124);
    case GaitSample::Support::kLeft:
      return QColor(70, 140, 230);
    case GaitSample::Support::kRight:
      return QColor(70, 190, 100);
  }
  return Qt::gray;
}

QString supportName(GaitSample::Support support) {
  switch (support) {
    case GaitSample::Support::kDouble:
      return QObject::tr("double support");
    case GaitSample::Support::kLeft:
      return QObject::tr("single support: left");
    case GaitSample::Support::kRight:
      return QObject::tr("single support: right");
  }
  return QString();
}

}  // namespace

GaitView::GaitView(QWidget* parent)
    : QWidget(parent),
      zmp_(new TimeSeriesPlot(tr("Lateral ZMP and COG"), this)),
      force_(new TimeSeriesPlot(tr("Hand force, pushing offset"), this)),
      summary_(new QLabel(tr("no gait state yet"), this)) {
  zmp_->setYLabel("m");
  zmp_->setTimeWindow(10.0);
  reference_ = zmp_->addSeries(tr("ZMP ref"), QColor(255, 190, 80), 1.5);
  actual_ = zmp_->addSeries(tr("ZMP actual"), QColor(240, 240, 240), 1.2);
  cog_ = zmp_->addSeries(tr("COG"), QColor(120, 180, 255), 1.5);

  force_->setTimeWindow(10.0);
  force_series_ = force_->addSeries(tr("hand force [N]"), QColor(255, 120, 100), 1.5);
  offset_ = force_->addSeries(tr("push offset [cm]"), QColor(150, 230, 150), 1.5);
  summary_->setObjectName("gaitSummary");
  summary_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(summary_);
  layout->addWidget(zmp_, 1);
  layout->addWidget(force_, 1);
}

void GaitView::addSample(const GaitSample& s) {
  zmp_->addSample(reference_, s.time_s, s.zmp_reference_y);
  zmp_->addSample(actual_, s.time_s, s.zmp_actual_y);
  zmp_->addSample(cog_, s.time_s, s.cog_y);
  force_->addSample(force_series_, s.time_s, s.hand_force);
  force_->addSample(offset_, s.time_s, s.push_offset_x * 100.0);
  const QColor color = supportColor(s.support);
  zmp_->setState(s.time_s, color, supportName(s.support));
  force_->setState(s.time_s, color, supportName(s.support));
  summary_->setText(tr("%1, %2   hand force %3 N   offset %4 cm")
                        .arg(s.walking ? tr("walking") : tr("standing"), s.motion)
                        .arg(s.hand_force, 0, 'f', 1)
                        .arg(s.push_offset_x * 100.0, 0, 'f', 1));
}

void GaitView::clear() {
  zmp_->clear();
  force_->clear();
  summary_->setText(tr("no gait state yet"));
}

}  // namespace attendant::widgets
