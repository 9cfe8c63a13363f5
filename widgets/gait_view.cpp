#include "widgets/gait_view.h"

#include <QLabel>
#include <QSplitter>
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
      return QObject::tr("double");
    case GaitSample::Support::kLeft:
      return QObject::tr("left");
    case GaitSample::Support::kRight:
      return QObject::tr("right");
  }
  return QString();
}

}  // namespace

GaitView::GaitView(QWidget* parent)
    : QWidget(parent),
      top_(new GaitTopView(this)),
      zmp_(new TimeSeriesPlot(tr("Lateral ZMP and COG"), this)),
      force_(new TimeSeriesPlot(tr("Hand force, pushing offset"), this)),
      summary_(new QLabel(tr("no gait state yet"), this)) {
  zmp_->setYLabel("m");
  zmp_->setTimeWindow(10.0);
  reference_ = zmp_->addSeries(tr("ref"), QColor(255, 190, 80), 1.5);
  actual_ = zmp_->addSeries(tr("actual"), QColor(240, 240, 240), 1.2);
  cog_ = zmp_->addSeries(tr("COG"), QColor(120, 180, 255), 1.5);

  force_->setTimeWindow(10.0);
  force_series_ = force_->addSeries(tr("force [N]"), QColor(255, 120, 100), 1.5);
  offset_ = force_->addSeries(tr("offset [cm]"), QColor(150, 230, 150), 1.5);
  summary_->setObjectName("gaitSummary");
  summary_->setWordWrap(true);
  top_->setObjectName("gaitTopView");

  // The key to the plots' support strip.
  QString key = tr("strip:");
  for (const auto support :
       {GaitSample::Support::kDouble, GaitSample::Support::kLeft, GaitSample::Support::kRight}) {
    key += QStringLiteral(" <span style=\"color:%1\">&#9632;</span> %2")
               .arg(supportColor(support).name(), supportName(support));
  }
  auto* strip_key = new QLabel(key, this);
  strip_key->setObjectName("gaitStripKey");
  strip_key->setWordWrap(true);

  auto* plots = new QWidget(this);
  auto* plot_layout = new QVBoxLayout(plots);
  plot_layout->setContentsMargins(0, 0, 0, 0);
  plot_layout->addWidget(summary_);
  plot_layout->addWidget(strip_key);
  plot_layout->addWidget(zmp_, 1);
  plot_layout->addWidget(force_, 1);
  // The operator drags the split to give the top view or the plots more room.
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(top_);
  splitter->addWidget(plots);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(splitter);
}

void GaitView::addSample(const GaitSample& s) {
  zmp_->addSample(reference_, s.time_s, s.zmp_reference_y);
  zmp_->addSample(actual_, s.time_s, s.zmp_actual_y);
  zmp_->addSample(cog_, s.time_s, s.cog_y);
  force_->addSample(force_series_, s.time_s, s.hand_force);
  force_->addSample(offset_, s.time_s, s.push_offset_x * 100.0);
  // The strip only: the phase is written in the top view, and a label here
  // would cover the legend of a plot as narrow as the dock makes it.
  const QColor color = supportColor(s.support);
  zmp_->setState(s.time_s, color, QString());
  force_->setState(s.time_s, color, QString());
  summary_->setText(tr("%1, %2 \u00b7 hand %3 N \u00b7 offset %4 cm")
                        .arg(s.walking ? tr("walking") : tr("standing"), s.motion)
                        .arg(s.hand_force, 0, 'f', 1)
                        .arg(s.push_offset_x * 100.0, 0, 'f', 1));
}

void GaitView::clear() {
  top_->clear();
  zmp_->clear();
  force_->clear();
  summary_->setText(tr("no gait state yet"));
}

}  // namespace attendant::widgets
