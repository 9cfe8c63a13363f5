// Turns the simulated world into render primitives for the RGB-D camera:
// the static map, the wheelchair, pickable objects and people (limbs as
// capsules, the head as a hair-coloured sphere with the identity's real face
// image on a quad in front of it).
#pragma once

#include <opencv2/core/mat.hpp>

#include "backend/core/geometry.h"
#include "backend/sim/body/skeleton_tree.h"
#include "backend/sim/render/render_scene.h"
#include "backend/sim/scenario.h"

namespace attendant::sim {

// Object ids written into the renderer's id image.
namespace object_ids {
inline constexpr int kStatic = 0;         // floor, walls, boxes
inline constexpr int kWheelchair = 1;     // the chair frame, seat, wheels and grip bar
inline constexpr int kObjects = 2;        // things to pick up
inline constexpr int kFirstPerson = 100;  // person i has kFirstPerson + i
}  // namespace object_ids

// The floor (a large thin box), walls and boxes. Built once per run.
void addStaticWorld(const Scenario& scenario, RenderScene* scene);

// A pickable object standing with its base at `position` (world).
void addObject(const PickableObject& object, const Eigen::Vector3d& position, RenderScene* scene);

// The wheelchair with its seat centre at `chair` (heading = chair.yaw): frame,
// seat, backrest, two large rear wheels, two casters, footrest and the grip
// bar behind the backrest at `grip_bar_height`.
void addWheelchair(const Pose2D& chair, double grip_bar_height, RenderScene* scene);

struct PersonAppearance {
  RgbColor upper;                     // shirt: torso and upper arms
  RgbColor lower;                     // trousers: hips and legs
  RgbColor skin = kDefaultSkinColor;  // neck, forearms, hands, an untextured face
  RgbColor hair = kDefaultHairColor;  // the skull around the face
  // The ORL face image for the current view (RGB in the skin tone, or grey);
  // nullptr: plain skin.
  const cv::Mat* face = nullptr;
  int object_id = object_ids::kFirstPerson;
};

// A person from their joints in the world frame and the direction their face
// points (yaw about z, pitch positive looking down; rad).
void addPerson(const JointPositions& world_joints, double head_yaw, double head_pitch,
               const PersonAppearance& appearance, RenderScene* scene);

}  // namespace attendant::sim
