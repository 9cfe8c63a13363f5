// The walking pattern from above (GaitTopView: feet, planned steps, support
// polygon, ZMP and COG) and, beside it, over time: lateral ZMP reference and
// actual with the COG, the pushing offset and the hand force, and the support
// phase along the bottom (double support, single support on the left or right).
#pragma once

#include <QWidget>

#include "widgets/gait_top_view.h"

class QLabel;

namespace attendant::widgets {

class TimeSeriesPlot;

struct GaitSample {
  double time_s = 0.0;
  double zmp_reference_y = 0.0;  // m, walking frame
  double zmp_actual_y = 0.0;     // m
  double cog_y = 0.0;            // m
  double push_offset_x = 0.0;    // m, the hand-force term of the ZMP
  double hand_force = 0.0;       // N
  enum class Support { kDouble, kLeft, kRight };
  Support support = Support::kDouble;
  bool walking = false;
  QString motion;  // "forward", "stop", ...
};

// GUI thread only.
class GaitView : public QWidget {
  Q_OBJECT

 public:
  explicit GaitView(QWidget* parent = nullptr);

  void addSample(const GaitSample& sample);
  void setTopState(const GaitTopState& state) { top_->setState(state); }
  // Forgets every sample (a restarted simulation starts again at t = 0).
  void clear();
  TimeSeriesPlot* zmpPlot() const { return zmp_; }
  TimeSeriesPlot* forcePlot() const { return force_; }
  GaitTopView* topView() const { return top_; }

 private:
  GaitTopView* top_;
  TimeSeriesPlot* zmp_;
  TimeSeriesPlot* force_;
  QLabel* summary_;
  int reference_, actual_, cog_, offset_, force_series_;
};

}  // namespace attendant::widgets
