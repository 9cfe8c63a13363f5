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

void CameraOverlayFeeder::feed(const BridgeFrame& frame, int image_width, int image_height,
                               widgets::CameraView& view) {
  if (!frame.states.empty()) useBehavior(frame.states.back()->behavior);
  const CameraProjection camera = CameraProjection::kinectFor(image_width, image_height);
  const BaseProjection base(camera, base_from_optical_);
  if (frame.wheelchair) view.setLayer(barModelLayer(*frame.wheelchair, bar_edges_, base));
  if (frame.wheelchair_particles) {
    view.setLayer(barParticleLayer(*frame.wheelchair_particles, bar_centre_, base));
  }
  if (frame.face) face_ = frame.face;
  if (frame.face_particles) face_particles_ = frame.face_particles;
  if (frame.face || frame.face_particles) {
    view.setLayer(faceFilterLayer(face_.get(), face_particles_.get(), base));
  }
  if (frame.gesture) view.setLayer(gestureLayer(*frame.gesture, base));
  if (frame.obstacle) view.setLayer(obstacleLayer(*frame.obstacle, base));
  if (frame.skeletons) {
    view.setLayer(dressPatchLayer(*frame.skeletons, camera, QSize(image_width, image_height),
                                  dress_patch_size_));
  }
}

void CameraOverlayFeeder::clear(widgets::CameraView& view) {
  face_.reset();
  face_particles_.reset();
  for (const QString& name : view.layerNames()) view.clearLayer(name);
}

}  // namespace attendant::gui
