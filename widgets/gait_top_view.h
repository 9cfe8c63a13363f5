// The walking pattern seen from above: the feet standing now, the planned
// footsteps, the support polygon, the ZMP (reference and actual, with a short
// trail of the actual one) and the COG. The view follows the robot: centred
// on the stance (between the two feet), the heading pointing up.
#pragma once

#include <QPolygonF>
#include <QWidget>
#include <deque>
#include <vector>

namespace attendant::widgets {

// A sole on the floor, standing or planned. Walking frame: x, y in m, yaw in rad.
struct GaitFootPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  bool left = true;
};

// One gait state, everything in the same walking frame (x forward at the
// start, y to the left, metres).
struct GaitTopState {
  double time_s = 0.0;
  double heading = 0.0;  // rad, mean heading of the feet
  GaitFootPose left_foot;
  GaitFootPose right_foot;
  // Feet carrying weight; in single support the other one swings and its pose
  // is where it lifted off.
  bool left_on_ground = true;
  bool right_on_ground = true;
  std::vector<GaitFootPose> planned;  // not yet landed, in order; the first is the swing target
  double foot_length = 0.24;          // m, sole along the foot's heading
  double foot_width = 0.14;           // m
  QPolygonF support_polygon;          // m, the convex hull of the soles on the ground
  QPointF zmp_reference;              // m
  QPointF zmp_actual;                 // m
  QPointF cog;                        // m, projected onto the floor
};

// The sole's four corners in the walking frame, counter-clockwise from the heel's right.
QPolygonF soleOutline(const GaitFootPose& foot, double length, double width);

// GUI thread only.
class GaitTopView : public QWidget {
  Q_OBJECT

 public:
  explicit GaitTopView(QWidget* parent = nullptr);

  // Also appends the actual ZMP to the trail (the last kTrailSeconds of states).
  void setState(const GaitTopState& state);
  void clear();
  bool hasState() const { return has_state_; }
  const GaitTopState& state() const { return state_; }
  // Where a walking-frame point (m) is drawn, in widget pixels.
  QPointF toWidget(const QPointF& walking_m) const;
  double pixelsPerMetre() const;
  int trailSize() const { return static_cast<int>(trail_.size()); }

  static constexpr double kTrailSeconds = 1.5;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct TrailPoint {
    double time_s;
    QPointF zmp;
  };
  void followStance(const GaitTopState& state);
  QPointF toWalking(const QPointF& widget_px) const;
  void drawGrid(QPainter& painter) const;
  void drawFoot(QPainter& painter, const GaitFootPose& foot, bool on_ground) const;
  void drawPlanned(QPainter& painter) const;
  void drawMarkers(QPainter& painter) const;
  void drawScaleBar(QPainter& painter) const;
  void drawLegend(QPainter& painter) const;

  GaitTopState state_;
  bool has_state_ = false;
  std::deque<TrailPoint> trail_;
  // The view's centre (m, walking frame) and the heading drawn upwards, eased
  // towards the stance so a landing foot does not make the picture jump.
  QPointF view_centre_;
  double view_heading_ = 0.0;
};

}  // namespace attendant::widgets
