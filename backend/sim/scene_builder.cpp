#include "backend/sim/scene_builder.h"

#include <cmath>

#include "backend/sim/robot_body.h"

namespace attendant::sim {
namespace {

Rgb toRgb(const RgbColor& c) { return {c[0], c[1], c[2]}; }

constexpr Rgb kShoes{35, 30, 30};
constexpr Rgb kFloor{150, 140, 125};
constexpr Rgb kWall{200, 200, 195};
constexpr Rgb kChairFrame{60, 60, 65};
constexpr Rgb kChairSeat{30, 50, 120};
constexpr Rgb kTyre{20, 20, 20};

// Limb radii (m), typical adult proportions.
constexpr double kTorsoRadius = 0.13;
constexpr double kHipRadius = 0.11;
constexpr double kUpperArmRadius = 0.045;
constexpr double kForearmRadius = 0.038;
constexpr double kThighRadius = 0.07;
constexpr double kShinRadius = 0.05;
constexpr double kFootRadius = 0.04;
constexpr double kHeadRadius = 0.1;
constexpr double kNeckRadius = 0.05;
constexpr double kNapeShare = 0.6;     // of the neck, from the head joint, covered by hair behind
constexpr double kNapeRadius = 0.052;  // m
// ORL images (92 x 112) show the face with some hair and background: about
// a real head's width across.
constexpr double kFaceWidth = 0.17;  // m
constexpr double kFaceHeight = kFaceWidth * 112.0 / 92.0;

const Eigen::Vector3d& joint(const JointPositions& joints, msg::Joint j) {
  return joints[static_cast<int>(j)];
}

void addCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Rgb color,
                int id, RenderScene* scene) {
  Capsule capsule;
  capsule.p0 = a;
  capsule.p1 = b;
  capsule.radius = radius;
  capsule.color = color;
  capsule.object_id = id;
  scene->capsules.push_back(capsule);
}

void addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Rgb color, int id,
            RenderScene* scene) {
  Box box;
  box.world_from_box = pose;
  box.size = size;
  box.color = color;
  box.object_id = id;
  scene->boxes.push_back(box);
}

}  // namespace

void addStaticWorld(const Scenario& scenario, RenderScene* scene) {
  // The floor: a thin slab whose top is at z = 0, larger than any scenario.
  addBox(makeTransform({0, 0, -0.05}, 0, 0, 0), {200, 200, 0.1}, kFloor, object_ids::kStatic,
         scene);
  for (const Wall& wall : scenario.walls) {
    const Eigen::Vector2d along = wall.to - wall.from;
    const double length = along.norm();
    if (length <= 0.0) continue;
    const Eigen::Vector2d mid = 0.5 * (wall.from + wall.to);
    addBox(makeTransform({mid.x(), mid.y(), 0.5 * wall.height}, 0, 0,
                         std::atan2(along.y(), along.x())),
           {length + wall.thickness, wall.thickness, wall.height}, kWall, object_ids::kStatic,
           scene);
  }
  for (const BoxObstacle& box : scenario.boxes) {
    addBox(makeTransform({box.center.x(), box.center.y(), 0.5 * box.size.z()}, 0, 0, box.yaw),
           box.size, toRgb(box.color), object_ids::kStatic, scene);
  }
}

void addObject(const PickableObject& object, const Eigen::Vector3d& position, RenderScene* scene) {
  Cylinder cylinder;
  cylinder.world_from_cylinder = makeTransform(position, 0, 0, 0);
  cylinder.radius = object.radius;
  cylinder.height = object.height;
  cylinder.color = toRgb(object.color);
  cylinder.object_id = object_ids::kObjects;
  scene->cylinders.push_back(cylinder);
}

void addWheelchair(const Pose2D& chair, double grip_bar_height, RenderScene* scene) {
  const Eigen::Isometry3d base = chair.toIsometry();
  const auto at = [&](double x, double y, double z) {
    return base * makeTransform({x, y, z}, 0, 0, 0);
  };
  const int id = object_ids::kWheelchair;
  const double bar_x = RobotBody::kGripBarBehindSeat;
  // Chair frame: x forward from the seat centre; the grip bar is at the back.
  addBox(at(0.0, 0.0, 0.48), {0.45, 0.46, 0.06}, kChairSeat, id, scene);    // seat
  addBox(at(-0.24, 0.0, 0.72), {0.04, 0.46, 0.42}, kChairSeat, id, scene);  // backrest
  addBox(at(0.34, 0.0, 0.12), {0.16, 0.40, 0.02}, kChairFrame, id, scene);  // footrest
  for (double side : {-1.0, 1.0}) {
    // Push handles rising behind the backrest to the grip bar.
    addCapsule((base * Eigen::Vector3d(-0.26, side * 0.23, 0.45)),
               (base * Eigen::Vector3d(-bar_x, side * 0.23, grip_bar_height)), 0.014, kChairFrame,
               id, scene);
    // Armrest frame and the front leg down to the caster.
    addCapsule(base * Eigen::Vector3d(-0.2, side * 0.25, 0.68),
               base * Eigen::Vector3d(0.2, side * 0.25, 0.68), 0.015, kChairFrame, id, scene);
    addCapsule(base * Eigen::Vector3d(0.22, side * 0.22, 0.46),
               base * Eigen::Vector3d(0.25, side * 0.22, 0.10), 0.015, kChairFrame, id, scene);
    // Large rear wheel: a thin cylinder whose axis is the chair's y axis.
    Cylinder wheel;
    wheel.world_from_cylinder = base *
                                makeTransform({-0.12, side * 0.29, 0.30}, -side * kPi / 2, 0, 0) *
                                makeTransform({0, 0, -0.015}, 0, 0, 0);
    wheel.radius = 0.30;
    wheel.height = 0.03;
    wheel.color = kTyre;
    wheel.object_id = id;
    scene->cylinders.push_back(wheel);
    Sphere caster;
    caster.centre = base * Eigen::Vector3d(0.26, side * 0.22, 0.07);
    caster.radius = 0.07;
    caster.color = kTyre;
    caster.object_id = id;
    scene->spheres.push_back(caster);
  }
  // The grip bar across the back, the target of the bar particle filter.
  addCapsule(base * Eigen::Vector3d(-bar_x, -0.25, grip_bar_height),
             base * Eigen::Vector3d(-bar_x, 0.25, grip_bar_height), 0.016, kChairFrame, id, scene);
}

void addPerson(const JointPositions& j, double head_yaw, double head_pitch,
               const PersonAppearance& look, RenderScene* scene) {
  using msg::Joint;
  const int id = look.object_id;
  const Rgb upper = toRgb(look.upper);
  const Rgb lower = toRgb(look.lower);
  const Rgb skin = toRgb(look.skin);
  // The torso's rounded top ends at the shoulder line, not above it.
  const Eigen::Vector3d hip_centre = joint(j, Joint::kHipCenter);
  const Eigen::Vector3d shoulder_centre = joint(j, Joint::kShoulderCenter);
  const Eigen::Vector3d down = (hip_centre - shoulder_centre).normalized();
  addCapsule(hip_centre, shoulder_centre + down * (0.7 * kTorsoRadius), kTorsoRadius, upper, id,
             scene);
  addCapsule(joint(j, Joint::kHipLeft), joint(j, Joint::kHipRight), kHipRadius, lower, id, scene);
  addCapsule(joint(j, Joint::kShoulderLeft), joint(j, Joint::kShoulderRight),
             kUpperArmRadius + 0.01, upper, id, scene);
  addCapsule(joint(j, Joint::kShoulderCenter), joint(j, Joint::kHead), kNeckRadius, skin, id,
             scene);
  for (const bool left : {true, false}) {
    const Joint shoulder = left ? Joint::kShoulderLeft : Joint::kShoulderRight;
    const Joint elbow = left ? Joint::kElbowLeft : Joint::kElbowRight;
    const Joint wrist = left ? Joint::kWristLeft : Joint::kWristRight;
    const Joint hand = left ? Joint::kHandLeft : Joint::kHandRight;
    const Joint hip = left ? Joint::kHipLeft : Joint::kHipRight;
    const Joint knee = left ? Joint::kKneeLeft : Joint::kKneeRight;
    const Joint ankle = left ? Joint::kAnkleLeft : Joint::kAnkleRight;
    const Joint foot = left ? Joint::kFootLeft : Joint::kFootRight;
    addCapsule(joint(j, shoulder), joint(j, elbow), kUpperArmRadius, upper, id, scene);
    addCapsule(joint(j, elbow), joint(j, wrist), kForearmRadius, skin, id, scene);
    addCapsule(joint(j, wrist), joint(j, hand), kForearmRadius * 0.9, skin, id, scene);
    addCapsule(joint(j, hip), joint(j, knee), kThighRadius, lower, id, scene);
    addCapsule(joint(j, knee), joint(j, ankle), kShinRadius, lower, id, scene);
    addCapsule(joint(j, ankle), joint(j, foot), kFootRadius, kShoes, id, scene);
  }
  const Eigen::Vector3d head = joint(j, Joint::kHead);
  Sphere skull;
  skull.centre = head;
  skull.radius = kHeadRadius;
  // Hair all round: from behind, a head shows no skin (the face quad is
  // single-sided), as a real head does.
  skull.color = toRgb(look.hair);
  skull.object_id = id;
  scene->spheres.push_back(skull);
  // Hair over the nape: from behind only the lower neck shows skin. As
  // narrow as the neck, so it hides no more of the view past the head.
  const Eigen::Vector3d backward(-std::cos(head_yaw), -std::sin(head_yaw), 0.0);
  const Eigen::Vector3d nape = head + kNapeShare * (shoulder_centre - head);
  addCapsule(head + backward * 0.03, nape + backward * 0.03, kNapeRadius, toRgb(look.hair), id,
             scene);

  // The face: a quad just in front of the head, facing where the head looks.
  const Eigen::Matrix3d head_rotation = (Eigen::AngleAxisd(head_yaw, Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(head_pitch, Eigen::Vector3d::UnitY()))
                                            .toRotationMatrix();
  const Eigen::Vector3d forward = head_rotation * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left = head_rotation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d up = head_rotation * Eigen::Vector3d::UnitZ();
  // Just outside the skull, or the sphere would poke through the image.
  const Eigen::Vector3d centre = head + forward * (kHeadRadius * 1.03) - up * 0.01;
  TexturedQuad face;
  // Corners top-left, top-right, bottom-right, bottom-left as seen from the
  // front: the viewer's left is the person's right.
  const Eigen::Vector3d half_width = left * (0.5 * kFaceWidth);
  const Eigen::Vector3d half_height = up * (0.5 * kFaceHeight);
  face.corners = {centre - half_width + half_height, centre + half_width + half_height,
                  centre + half_width - half_height, centre - half_width - half_height};
  if (look.face != nullptr) face.texture = *look.face;
  face.color = skin;
  face.object_id = id;
  scene->quads.push_back(face);
}

}  // namespace attendant::sim
