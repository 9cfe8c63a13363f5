// The bodies of the simulated people: each person's identity (real face
// images, body dimensions measured from a real subject's skeleton) and
// their joints in the world frame for the current activity.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/sim/body/human_kinematics.h"
#include "backend/sim/body/orl_face_set.h"
#include "backend/sim/person_motion.h"
#include "backend/sim/scenario.h"

namespace attendant::sim {

struct PersonBody {
  std::unique_ptr<HumanKinematics> kinematics;
  std::optional<OrlFaceSet> faces;  // absent when the face data is not available
  // faces->images() coloured in the person's skin tone (RGB), same order.
  std::vector<cv::Mat> face_textures;
  bool measured = false;  // dimensions from the real subject (else a typical adult)
};

// World-frame joints and head direction of a person right now.
struct PersonWorldPose {
  JointPositions joints{};
  double head_yaw = 0.0;    // rad, world frame
  double head_pitch = 0.0;  // rad, positive looking down
};

// Loads every person's identity. Missing real data is not an error: the
// person gets typical adult dimensions and no face texture, and `warnings`
// says so.
std::vector<PersonBody> loadPeopleBodies(const Scenario& scenario,
                                         std::vector<std::string>* warnings);

// The body model's activity for what the person's script makes them do.
Activity bodyActivity(const PersonActivity& activity);

PersonWorldPose worldPose(const PersonBody& body, const Pose2D& pose,
                          const PersonActivity& activity);

}  // namespace attendant::sim
