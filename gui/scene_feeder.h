// Feeds the 3D scene view from the bridge's frames: what each refresh
// brought goes through the scene adapters into the view's layers.
#pragma once

#include <memory>
#include <string>

#include "backend/core/config/config.h"
#include "gui/backend_bridge.h"
#include "gui/scene_adapter.h"
#include "widgets/scene3d_types.h"

namespace attendant::widgets {
class Scene3dView;
}

namespace attendant::gui {

// GUI thread only.
class SceneFeeder {
 public:
  // The behaviour picks the robot model and the camera mount: "escort" is
  // the humanoid pushing the wheelchair, anything else the wheeled base.
  // A behaviour reported in /behavior/state later wins (a session opened in
  // view mode starts as "none" and replays the recorded behaviour).
  SceneFeeder(const Config& config, const std::string& behavior);

  void feed(const BridgeFrame& frame, widgets::Scene3dView& view);
  // Empties what the feeder drew (a restarted simulation starts afresh; the
  // other behaviour may draw none of it).
  static void clear(widgets::Scene3dView& view);

 private:
  void useBehavior(const std::string& behavior);

  Eigen::Isometry3d escort_mount_;
  Eigen::Isometry3d following_mount_;
  DepthCloudOptions cloud_options_;
  widgets::SceneRobotKind robot_kind_;
  std::shared_ptr<const msg::RawImage> color_;  // the latest, to colour the cloud
  PeopleTrails trails_;
};

}  // namespace attendant::gui
