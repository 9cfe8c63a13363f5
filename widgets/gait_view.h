// The walking pattern over time: lateral ZMP reference and actual with the
// COG, the pushing offset and the hand force, and the support phase along
// the bottom (double support, single support on the left or right foot).
#pragma once

#include <QWidget>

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
  // Forgets every sample (a restarted simulation starts again at t = 0).
  void clear();
  TimeSeriesPlot* zmpPlot() const { return zmp_; }
  TimeSeriesPlot* forcePlot() const { return force_; }

 private:
  TimeSeriesPlot* zmp_;
  TimeSeriesPlot* force_;
  QLabel* summary_;
  int reference_, actual_, cog_, offset_, force_series_;
};

}  // namespace attendant::widgets
