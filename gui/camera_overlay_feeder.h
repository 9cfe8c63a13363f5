// Feeds the camera view's escort overlay layers (grip-bar model, particles
// and straight edges, face filter, gesture, obstacle) and the dress-colour patches
// from the bridge's frames. The face estimate and its particles arrive on two
// topics at different rates, so the latest of each is kept and the layer is
// redrawn when either arrives. A layer whose data is older than the image
// by more than kStaleAfterS is cleared: the escort runs its filters only
// where they apply (no face or gesture while the robot is away from the
// chair), and an old estimate drawn on a new image would be a lie.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backend/core/config/config.h"
#include "gui/backend_bridge.h"
#include "gui/escort_overlay_adapter.h"

namespace attendant::widgets {
class CameraView;
}

namespace attendant::gui {

// GUI thread only.
class CameraOverlayFeeder {
 public:
  // The behaviour picks the camera mount (cameraMountFromConfig); the bar
  // model is the one the bar filter uses (resources/models, compiled in).
  // A recorded session viewed as it was runs no behaviour ("none"), so the
  // behaviour named by the frames' /behavior/state messages picks it from
  // then on.
  CameraOverlayFeeder(const Config& config, const std::string& behavior);

  // `image_width` x `image_height`: the colour image the overlays sit on.
  void feed(const BridgeFrame& frame, int image_width, int image_height, widgets::CameraView& view);
  // After a seek: forgets the kept estimates and empties every layer of the
  // view (the skeletons' too), so nothing from before the jump stays drawn
  // until the messages at the new time arrive.
  void clear(widgets::CameraView& view);

 private:
  void useBehavior(const std::string& behavior);
  void setLayer(widgets::CameraView& view, const widgets::OverlayLayer& layer, Stamp stamp);
  void clearStale(widgets::CameraView& view, Stamp image);

  static constexpr double kStaleAfterS = 0.5;

  Eigen::Isometry3d escort_mount_;     // the humanoid's head camera
  Eigen::Isometry3d following_mount_;  // the base's chest camera
  Eigen::Isometry3d base_from_optical_;
  std::vector<ModelSegment> bar_edges_;  // model frame
  Eigen::Vector3d bar_centre_;           // model frame
  int dress_patch_size_ = 5;             // px
  std::shared_ptr<const msg::FaceEstimate> face_;
  std::shared_ptr<const msg::ParticleSet> face_particles_;
  std::map<QString, Stamp> layer_stamps_;  // the newest data each layer shows
};

}  // namespace attendant::gui
