// The escort perception's estimates -> camera overlay layers, each its own
// toggle (short names, so all fit the camera view's toolbar): the grip-bar
// model at the bar filter's estimate ("bar", red lines as in the paper) and
// the filter's particles ("bar PF"), the straight image edges the filter
// extracted (Canny + HoughLinesP) and weighs the model against ("edges"),
// the face filter's particles with its
// estimate and the "face found" mark ("face PF"), the gesture arrow from
// hand to shoulder with phi and the recognised gesture ("gesture"), and the
// nearest obstacle point with its distance ("obstacle"). The estimates are
// in the base frame; BaseProjection puts them into the image. The edges are
// published in image pixels of the colour image the filter processed, the
// one the camera view shows.
#pragma once

#include <Eigen/Core>
#include <QString>
#include <vector>

#include "backend/msgs/escort_msgs.h"
#include "gui/camera_projection.h"
#include "widgets/overlay_types.h"

namespace attendant::gui {

inline const QString kBarModelLayer = QStringLiteral("bar");
inline const QString kBarParticleLayer = QStringLiteral("bar PF");
inline const QString kStraightEdgeLayer = QStringLiteral("edges");
inline const QString kFaceFilterLayer = QStringLiteral("face PF");
inline const QString kGestureLayer = QStringLiteral("gesture");
inline const QString kObstacleLayer = QStringLiteral("obstacle");

// A straight edge of the grip-bar model, model frame (origin on the floor
// below the bar's centre, x along the chair's heading, z up), m.
struct ModelSegment {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
};

// The model's edges at estimate.pose: solid red once the filter has
// converged, thin and translucent while it searches; a label above the bar
// centre with the best likelihood and the number of straight edges found.
widgets::OverlayLayer barModelLayer(const msg::WheelchairEstimate& estimate,
                                    const std::vector<ModelSegment>& edges,
                                    const BaseProjection& camera);
// One dot per particle (x, y, yaw of the model frame) at the bar centre it
// puts the grip bar (`bar_centre`, model frame), so the cloud sits on the bar.
widgets::OverlayLayer barParticleLayer(const msg::ParticleSet& particles,
                                       const Eigen::Vector3d& bar_centre,
                                       const BaseProjection& camera);
// The bar filter's straight edges of this frame as thin white segments,
// where the message puts them (at most msg::kMaxWheelchairEdges, the longest;
// the bar model layer's label counts all found).
widgets::OverlayLayer straightEdgeLayer(const msg::WheelchairEstimate& estimate);
// The face particles (either may be null), the estimate as a cross with its
// summed weight against the threshold, and when the face is found a green
// box of a face's size around the estimate labelled "FACE FOUND".
widgets::OverlayLayer faceFilterLayer(const msg::FaceEstimate* estimate,
                                      const msg::ParticleSet* particles,
                                      const BaseProjection& camera);
// The frame's feature points, and when the recogniser found a hand and a
// shoulder an arrow from the hand to the shoulder (the vector phi is measured
// on) labelled with phi and the gesture: bright for a confirmed gesture,
// grey otherwise. A raised hand (emergency stop) is a banner at the top left.
widgets::OverlayLayer gestureLayer(const msg::Gesture& gesture, const BaseProjection& camera);
// The nearest corridor point with its distance ahead of the chair: red when
// it stops the robot, orange otherwise; empty when the corridor is clear.
widgets::OverlayLayer obstacleLayer(const msg::ObstacleEstimate& obstacle,
                                    const BaseProjection& camera);

}  // namespace attendant::gui
