#include "gui/camera_overlay_feeder.h"

#include "backend/core/logging.h"
#include "backend/perception/escort/wheelchair_model.h"
#include "gui/dress_patch_adapter.h"
#include "widgets/camera_view.h"

namespace attendant::gui {

CameraOverlayFeeder::CameraOverlayFeeder(const Config& config, const std::string& behavior)
    : escort_mount_(cameraMountFromConfig(config, "escort")),
      following_mount_(cameraMountFromConfig(config, "following")),
      bar_centre_(0.0, 0.0, 0.92),
      dress_patch_size_(static_cast<int>(config.getInt("recognition.dress.patch_size"))) {
  useBehavior(behavior);
  const Result<perception::WheelchairModel> model = perception::WheelchairModel::builtin();
  if (!model.isOk()) {
    // The backend fails on the same model; the console still runs without it.
    moduleLogger("console")->warn("no grip-bar model to draw: {}", model.status().message());
    return;
  }
  for (const perception::ModelEdge& edge : model.value().edges()) {
    bar_edges_.push_back({edge.from.cast<double>(), edge.to.cast<double>()});
  }
  bar_centre_ = model.value().gripBarCentre().cast<double>();
}

void CameraOverlayFeeder::useBehavior(const std::string& behavior) {
  base_from_optical_ = behavior == "escort" ? escort_mount_ : following_mount_;
}

void CameraOverlayFeeder::setLayer(widgets::CameraView& view, const widgets::OverlayLayer& layer,
                                   Stamp stamp) {
  view.setLayer(layer);
  layer_stamps_[layer.name] = stamp;
}

void CameraOverlayFeeder::clearStale(widgets::CameraView& view, Stamp image) {
  for (auto it = layer_stamps_.begin(); it != layer_stamps_.end();) {
    if ((image - it->second).toSeconds() > kStaleAfterS) {
      view.clearLayer(it->first);
      it = layer_stamps_.erase(it);
    } else {
      ++it;
    }
  }
}

void CameraOverlayFeeder::feed(const BridgeFrame& frame, int image_width, int image_height,
                               widgets::CameraView& view) {
  if (!frame.states.empty()) useBehavior(frame.states.back()->behavior);
  const CameraProjection camera = CameraProjection::kinectFor(image_width, image_height);
  const BaseProjection base(camera, base_from_optical_);
  if (frame.wheelchair) {
    // The edges first, so the model's lines are drawn over them.
    setLayer(view, straightEdgeLayer(*frame.wheelchair), frame.wheelchair->header.stamp);
    setLayer(view, barModelLayer(*frame.wheelchair, bar_edges_, base),
             frame.wheelchair->header.stamp);
  }
  if (frame.wheelchair_particles) {
    setLayer(view, barParticleLayer(*frame.wheelchair_particles, bar_centre_, base),
             frame.wheelchair_particles->header.stamp);
  }
  if (frame.face) face_ = frame.face;
  if (frame.face_particles) face_particles_ = frame.face_particles;
  if (frame.face || frame.face_particles) {
    const Stamp newest = face_ ? face_->header.stamp : face_particles_->header.stamp;
    setLayer(view, faceFilterLayer(face_.get(), face_particles_.get(), base), newest);
  }
  if (frame.gesture)
    setLayer(view, gestureLayer(*frame.gesture, base), frame.gesture->header.stamp);
  if (frame.obstacle) {
    setLayer(view, obstacleLayer(*frame.obstacle, base), frame.obstacle->header.stamp);
  }
  if (frame.color) clearStale(view, frame.color->header.stamp);
  if (frame.skeletons) {
    view.setLayer(dressPatchLayer(*frame.skeletons, camera, QSize(image_width, image_height),
                                  dress_patch_size_));
  }
}

void CameraOverlayFeeder::clear(widgets::CameraView& view) {
  face_.reset();
  face_particles_.reset();
  layer_stamps_.clear();
  for (const QString& name : view.layerNames()) view.clearLayer(name);
}

}  // namespace attendant::gui
