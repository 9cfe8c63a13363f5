#include "backend/sim/scenario_loader.h"

#include <fstream>
#include <sstream>

#include "backend/core/config/yaml_reader.h"

namespace attendant::sim {
namespace {

// m/s^2: what the shopping robot's base brakes at unless the scenario says.
constexpr double kDiffDriveDefaultDecel = 2.0;

Eigen::Vector2d point2(YamlMapReader& reader, const char* key, bool required) {
  const auto v = reader.numbers(key, 2, required);
  return v.size() == 2 ? Eigen::Vector2d(v[0], v[1]) : Eigen::Vector2d::Zero();
}

// [x, y, yaw_deg]
Pose2D pose(YamlMapReader& reader, const char* key, bool required) {
  const auto v = reader.numbers(key, 3, required);
  if (v.size() != 3) return {};
  return {v[0], v[1], normalizeAngle(degToRad(v[2]))};
}

RgbColor color(YamlMapReader& reader, const char* key, RgbColor fallback) {
  const auto v = reader.numbers(key, 3, false);
  if (v.empty()) return fallback;
  RgbColor out{};
  for (int i = 0; i < 3; ++i) {
    if (v[i] < 0 || v[i] > 255) {
      reader.fail(reader.where(key) + ": '" + reader.path() + "." + key +
                  "' must be [r, g, b] with each in [0, 255]");
      return fallback;
    }
    out[i] = static_cast<std::uint8_t>(v[i]);
  }
  return out;
}

void readMap(YamlMapReader map, Scenario* scenario) {
  map.allowKeys({"walls", "boxes", "floor", "objects"});
  for (auto& w : map.list("walls")) {
    w.allowKeys({"from", "to", "thickness", "height"});
    Wall wall;
    wall.from = point2(w, "from", true);
    wall.to = point2(w, "to", true);
    wall.thickness = w.number("thickness", wall.thickness, 0.01, 2.0, "m");
    wall.height = w.number("height", wall.height, 0.1, 10.0, "m");
    scenario->walls.push_back(wall);
  }
  for (auto& b : map.list("boxes")) {
    b.allowKeys({"name", "center", "size", "yaw", "color"});
    BoxObstacle box;
    box.name = b.text("name", "box_" + std::to_string(scenario->boxes.size() + 1));
    box.center = point2(b, "center", true);
    const auto size = b.numbers("size", 3, false);
    if (size.size() == 3) box.size = {size[0], size[1], size[2]};
    if (box.size.minCoeff() <= 0.0) b.fail(b.where("size") + ": box sizes must be positive (m)");
    box.yaw = degToRad(b.number("yaw", 0.0, -360, 360, "deg"));
    box.color = color(b, "color", box.color);
    scenario->boxes.push_back(box);
  }
  for (auto& f : map.list("floor")) {
    f.allowKeys({"name", "type", "min", "max", "roughness", "slope", "rolling_resistance"});
    FloorRegion region;
    region.name = f.text("name", "floor_" + std::to_string(scenario->floor.size() + 1));
    const std::string type = f.requiredChoice("type", {"even", "rough", "slope"});
    region.type = type == "rough"   ? FloorType::kRough
                  : type == "slope" ? FloorType::kSlope
                                    : FloorType::kEven;
    region.min = point2(f, "min", true);
    region.max = point2(f, "max", true);
    region.roughness = degToRad(f.number("roughness", type == "rough" ? 1.5 : 0.0, 0, 20, "deg"));
    region.slope = degToRad(f.number("slope", 0.0, -15, 15, "deg"));
    region.rolling_resistance =
        f.number("rolling_resistance", type == "rough" ? 0.05 : 0.015, 0.0, 0.5, "(coefficient)");
    if (f.ok() && (region.max.array() <= region.min.array()).any()) {
      f.fail(f.where() + ": floor region '" + region.name + "' needs max > min in x and y");
    }
    scenario->floor.push_back(region);
  }
  for (auto& o : map.list("objects")) {
    o.allowKeys({"name", "position", "radius", "height", "color"});
    PickableObject object;
    object.name = o.requiredText("name");
    const auto p = o.numbers("position", 3, true);
    if (p.size() == 3) object.position = {p[0], p[1], p[2]};
    object.radius = o.number("radius", object.radius, 0.01, 0.3, "m");
    object.height = o.number("height", object.height, 0.02, 1.0, "m");
    object.color = color(o, "color", object.color);
    scenario->objects.push_back(object);
  }
}

void readRobot(YamlMapReader r, RobotSpec* robot) {
  r.allowKeys({"type", "pose", "max_linear_speed", "max_angular_speed", "max_linear_accel",
               "max_linear_decel", "max_angular_accel", "odometry_drift", "walking_slip",
               "wheelchair_mass", "push_distance"});
  const std::string type = r.requiredChoice("type", {"diff_drive", "humanoid_wheelchair"});
  robot->type = type == "diff_drive" ? RobotType::kDiffDrive : RobotType::kHumanoidWheelchair;
  robot->pose = pose(r, "pose", true);
  robot->max_linear_speed = r.number("max_linear_speed", robot->max_linear_speed, 0.05, 3, "m/s");
  robot->max_angular_speed =
      r.number("max_angular_speed", robot->max_angular_speed, 0.05, 6, "rad/s");
  robot->max_linear_accel =
      r.number("max_linear_accel", robot->max_linear_accel, 0.05, 10, "m/s^2");
  if (r.has("max_linear_decel")) {
    robot->max_linear_decel =
        r.number("max_linear_decel", robot->max_linear_accel, 0.05, 10, "m/s^2");
  } else if (robot->type == RobotType::kDiffDrive) {
    robot->max_linear_decel = kDiffDriveDefaultDecel;
  }
  robot->max_angular_accel =
      r.number("max_angular_accel", robot->max_angular_accel, 0.05, 20, "rad/s^2");
  robot->odometry_drift = r.number("odometry_drift", robot->odometry_drift, 0, 0.5, "(fraction)");
  robot->walking_slip = r.number("walking_slip", robot->walking_slip, 0, 0.3, "(fraction)");
  robot->wheelchair_mass = r.number("wheelchair_mass", robot->wheelchair_mass, 10, 300, "kg");
  robot->push_distance = r.number("push_distance", robot->push_distance, 0.2, 1.5, "m");
}

ScriptStep readStep(YamlMapReader& s) {
  s.allowKeys({"at", "do", "target", "speed", "yaw", "duration", "direction"});
  ScriptStep step;
  const std::string action = s.requiredChoice(
      "do", {"walk_to", "stop", "turn", "look_back", "point", "raise_hand", "wait", "sit"});
  static const std::pair<const char*, ActionType> kActions[] = {
      {"walk_to", ActionType::kWalkTo}, {"stop", ActionType::kStop},
      {"turn", ActionType::kTurn},      {"look_back", ActionType::kLookBack},
      {"point", ActionType::kPoint},    {"raise_hand", ActionType::kRaiseHand},
      {"wait", ActionType::kWait},      {"sit", ActionType::kSit}};
  for (const auto& [name, type] : kActions) {
    if (action == name) step.action = type;
  }
  step.at = s.number("at", -1.0, 0.0, 36000.0, "s");
  step.duration = s.number("duration", 1.0, 0.0, 36000.0, "s");
  if (step.action == ActionType::kWalkTo) {
    step.target = point2(s, "target", true);
    step.speed = s.number("speed", 1.0, 0.05, 3.0, "m/s");
  }
  if (step.action == ActionType::kTurn) {
    step.yaw = degToRad(s.requiredNumber("yaw", -360, 360, "deg"));
  }
  if (step.action == ActionType::kPoint) {
    const std::string direction = s.requiredChoice("direction", {"LEFT", "RIGHT", "FORWARD"});
    step.direction = direction == "LEFT"    ? PointDirection::kLeft
                     : direction == "RIGHT" ? PointDirection::kRight
                                            : PointDirection::kForward;
  }
  return step;
}

void readPeople(YamlMapReader& root, Scenario* scenario) {
  for (auto& p : root.list("people")) {
    p.allowKeys({"name", "role", "face", "body", "upper_color", "lower_color", "skin_color",
                 "hair_color", "pose", "accel", "enroll", "script"});
    PersonSpec person;
    person.name = p.requiredText("name");
    const std::string role =
        p.choice("role", "pedestrian", {"user", "pedestrian", "wheelchair_user"});
    person.role = role == "user"              ? PersonRole::kUser
                  : role == "wheelchair_user" ? PersonRole::kWheelchairUser
                                              : PersonRole::kPedestrian;
    person.face_subject = static_cast<int>(p.integer("face", 1, 1, 40));
    person.body_subject = static_cast<int>(p.integer("body", 1, 1, 10));
    person.upper_color = color(p, "upper_color", person.upper_color);
    person.lower_color = color(p, "lower_color", person.lower_color);
    person.skin_color = color(p, "skin_color", person.skin_color);
    person.hair_color = color(p, "hair_color", person.hair_color);
    if (person.role != PersonRole::kWheelchairUser) person.pose = pose(p, "pose", true);
    person.accel = p.number("accel", person.accel, 0.2, 20.0, "m/s^2");
    person.enroll = p.flag("enroll", person.role == PersonRole::kUser);
    for (auto& s : p.list("script")) person.script.push_back(readStep(s));
    scenario->people.push_back(person);
  }
}

void readSensors(YamlMapReader s, Scenario* scenario) {
  s.allowKeys({"camera", "laser", "imu"});
  auto camera = s.map("camera");
  camera.allowKeys({"enabled", "rate", "depth_noise_k", "skeleton_noise"});
  scenario->camera.enabled = camera.flag("enabled", true);
  scenario->camera.rate_hz = camera.number("rate", 30.0, 1.0, 60.0, "Hz");
  scenario->camera.depth_noise_k = camera.number("depth_noise_k", 1.43e-3, 0.0, 0.05, "1/m");
  scenario->camera.skeleton_noise = camera.number("skeleton_noise", 0.015, 0.0, 0.2, "m");
  auto laser = s.map("laser");
  laser.allowKeys({"enabled", "rate", "range_noise", "max_range", "height"});
  scenario->laser.enabled = laser.flag("enabled", true);
  scenario->laser.rate_hz = laser.number("rate", 37.5, 1.0, 100.0, "Hz");
  scenario->laser.range_noise = laser.number("range_noise", 0.01, 0.0, 0.5, "m");
  scenario->laser.max_range = laser.number("max_range", 8.0, 1.0, 60.0, "m");
  scenario->laser.height = laser.number("height", 0.3, 0.05, 1.5, "m");
  auto imu = s.map("imu");
  imu.allowKeys({"rate", "noise"});
  scenario->imu.rate_hz = imu.number("rate", 100.0, 10.0, 1000.0, "Hz");
  scenario->imu.noise = degToRad(imu.number("noise", 0.05, 0.0, 5.0, "deg"));
}

}  // namespace

Result<Scenario> parseScenario(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root_node;
  try {
    root_node = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    return invalidArgument(source_name + ":" + std::to_string(error.mark.line + 1) +
                           ": YAML syntax error: " + error.msg);
  }
  Status error;
  YamlMapReader root(root_node, source_name, "", &error);
  if (!root_node.IsMap()) return invalidArgument(source_name + ": a scenario must be a YAML map");
  root.allowKeys(
      {"name", "description", "seed", "duration", "robot", "map", "people", "commands", "sensors"});
  Scenario scenario;
  scenario.file = source_name;
  scenario.name = root.requiredText("name");
  scenario.description = root.text("description", "");
  scenario.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, (1LL << 62)));
  scenario.duration = root.number("duration", 60.0, 0.1, 36000.0, "s");
  if (root.ok() && !root.has("robot")) root.fail(source_name + ": 'robot' is required");
  readRobot(root.map("robot"), &scenario.robot);
  readMap(root.map("map"), &scenario);
  readPeople(root, &scenario);
  for (auto& c : root.list("commands")) {
    c.allowKeys({"at", "command"});
    TimedCommand command;
    command.at = c.requiredNumber("at", 0.0, 36000.0, "s");
    const std::string name = c.requiredText("command");
    if (c.ok() && !msg::parseCommandKind(name, &command.kind)) {
      c.fail(c.where("command") + ": unknown command '" + name +
             "'; allowed: GO_FORWARD, GO_BACKWARD, TURN_LEFT, TURN_RIGHT, STOP, EMERGENCY_STOP, "
             "FOLLOW_ME, STOP_FOLLOWING, SEARCH, LEAVE_WHEELCHAIR, RETURN_TO_WHEELCHAIR, "
             "HAND_OVER");
    }
    scenario.commands.push_back(command);
  }
  readSensors(root.map("sensors"), &scenario);
  if (!error.isOk()) return error;
  int wheelchair_users = 0;
  for (const auto& person : scenario.people) {
    wheelchair_users += person.role == PersonRole::kWheelchairUser ? 1 : 0;
  }
  const bool humanoid = scenario.robot.type == RobotType::kHumanoidWheelchair;
  if (wheelchair_users > (humanoid ? 1 : 0)) {
    return invalidArgument(source_name + ": " + std::to_string(wheelchair_users) +
                           " people have role wheelchair_user; allowed: at most one, and only "
                           "with robot type humanoid_wheelchair");
  }
  return scenario;
}

Result<Scenario> loadScenarioFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    return notFound("scenario file '" + path +
                    "' cannot be opened (scenarios live in sessions/scenarios/)");
  }
  std::stringstream text;
  text << file.rdbuf();
  return parseScenario(text.str(), path);
}

}  // namespace attendant::sim
