#include "backend/control/escort/fetch_task.h"

#include <algorithm>
#include <cmath>

namespace attendant::control {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Component-wise median: robust to the odd sighting of something else.
Eigen::Vector2d median(std::vector<Eigen::Vector2d> points) {
  Eigen::Vector2d out;
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> values;
    for (const auto& p : points) values.push_back(p[axis]);
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    out[axis] = values[values.size() / 2];
  }
  return out;
}

NavigatorLimits limitsFor(const FetchOptions& options) {
  NavigatorLimits limits;
  limits.max_linear = options.walk_speed;
  limits.max_angular = options.turn_rate;
  return limits;
}

}  // namespace

FetchOptions FetchOptions::fromConfig(const Config& c) {
  FetchOptions o;
  o.walk_speed = c.getDouble("behavior.escort.fetch.walk_speed");
  o.turn_rate = c.getDouble("behavior.escort.fetch.turn_rate");
  o.back_off = c.getDouble("behavior.escort.fetch.back_off");
  o.search_distance = c.getDouble("behavior.escort.fetch.search_distance");
  o.view_distance = c.getDouble("behavior.escort.fetch.view_distance");
  o.ray_corridor = c.getDouble("behavior.escort.fetch.ray_corridor");
  o.reach_distance = c.getDouble("behavior.escort.fetch.reach_distance");
  o.object_confirm = static_cast<int>(c.getInt("behavior.escort.fetch.object_confirm"));
  o.bar_nominal = {c.getDouble("escort.bar_prior_x"), c.getDouble("escort.bar_prior_y"), 0.0};
  o.bar_alignment_xy = c.getDouble("behavior.escort.fetch.bar_alignment_xy");
  o.bar_alignment_yaw = c.getDouble("behavior.escort.fetch.bar_alignment_yaw");
  o.bar_confirm = static_cast<int>(c.getInt("behavior.escort.fetch.bar_confirm"));
  o.bar_steady_xy = c.getDouble("behavior.escort.fetch.bar_steady_xy");
  o.bar_steady_yaw = c.getDouble("behavior.escort.fetch.bar_steady_yaw");
  o.max_alignments = static_cast<int>(c.getInt("behavior.escort.fetch.max_alignments"));
  return o;
}

FetchTask::FetchTask(FetchOptions options) : options_(options), navigator_(limitsFor(options)) {}

const char* FetchTask::phaseName() const {
  switch (phase_) {
    case Phase::kIdle:
      return "idle";
    case Phase::kReleasing:
      return "releasing";
    case Phase::kBackingOff:
      return "backing_off";
    case Phase::kSearching:
      return "searching";
    case Phase::kApproaching:
      return "approaching";
    case Phase::kPicking:
      return "picking";
    case Phase::kReturnBackOff:
      return "returning_behind_chair";
    case Phase::kReturnFinal:
      return "returning_to_bar";
    case Phase::kRecognising:
      return "recognising";
    case Phase::kAligning:
      return "aligning";
    case Phase::kGrasping:
      return "grasping";
  }
  return "unknown";
}

void FetchTask::begin(const PointedRay& ray, const Pose2D& odometry) {
  release_pose_ = odometry;
  ray_origin_ = odometry.transformPoint(ray.origin);
  ray_direction_ = Eigen::Rotation2Dd(odometry.yaw) * ray.direction.normalized();
  sightings_.clear();
  object_.reset();
  bar_decided_.reset();
  alignments_ = 0;
  phase_ = Phase::kReleasing;
  awaited_arm_id_ = 0;
}

Pose2D FetchTask::releasePoseBackedOff() const {
  return release_pose_.compose({-options_.back_off, 0.0, 0.0});
}

msg::ArmCommand FetchTask::armCommand(Stamp now, msg::ArmAction action) {
  msg::ArmCommand command;
  command.header.stamp = now;
  command.id = next_arm_id_++;
  command.action = action;
  awaited_arm_id_ = command.id;
  return command;
}

std::optional<bool> FetchTask::armResult(const Inputs& in) const {
  if (awaited_arm_id_ == 0 || in.arm == nullptr) return std::nullopt;
  if (in.arm->last_command_id != awaited_arm_id_ || in.arm->busy) return std::nullopt;
  return in.arm->last_succeeded;
}

void FetchTask::setGoal(const NavigationGoal& goal) {
  goal_ = goal;
  navigator_.reset();
}

void FetchTask::onStateEntered(EscortState state, const Inputs& in, Output* out) {
  const Pose2D& pose = *in.odometry;
  switch (state) {
    case EscortState::kWalkingToObject:
      if (phase_ == Phase::kReleasing) out->arm = armCommand(in.now, msg::ArmAction::kReleaseBar);
      break;
    case EscortState::kPickingUp:
      if (object_) {
        phase_ = Phase::kPicking;
        msg::ArmCommand pick = armCommand(in.now, msg::ArmAction::kPick);
        const Eigen::Vector2d local = pose.inverse().transformPoint(*object_);
        pick.target = {local.x(), local.y(), 0.0};
        out->arm = pick;
      }
      break;
    case EscortState::kReturning:
      if (phase_ != Phase::kAligning) {
        // Back to the spot behind the chair first, facing it, then straight
        // up to the bar: the way the robot left, clear of the chair.
        phase_ = Phase::kReturnBackOff;
        setGoal({releasePoseBackedOff(), true, false});
      }
      break;
    case EscortState::kRecognisingBar:
      phase_ = Phase::kRecognising;
      recognising_since_ = in.now;
      bar_window_.clear();
      break;
    case EscortState::kGrasping:
      if (bar_decided_) {
        phase_ = Phase::kGrasping;
        msg::ArmCommand grasp = armCommand(in.now, msg::ArmAction::kGraspBar);
        grasp.bar = *bar_decided_;
        out->arm = grasp;
      }
      break;
    case EscortState::kWaiting:
    case EscortState::kWaitingForFace:
      phase_ = Phase::kIdle;
      break;
    default:
      break;
  }
}

bool FetchTask::walk(const Pose2D& pose, Output* out) {
  const GoalNavigator::Command command = navigator_.update(pose, goal_);
  out->linear = command.linear;
  out->angular = command.angular;
  return command.arrived;
}

msg::ArmCommand FetchTask::handOver(Stamp now) {
  msg::ArmCommand command = armCommand(now, msg::ArmAction::kHandOver);
  awaited_arm_id_ = 0;  // the machine has moved on; the arm state shows the outcome
  return command;
}

void FetchTask::observeObjects(const msg::DetectedObjects& objects, const Pose2D& pose) {
  // The candidate nearest the pointed ray, if any lies in its corridor.
  std::optional<Eigen::Vector2d> best;
  double best_lateral = options_.ray_corridor;
  for (const msg::DetectedObject& object : objects.objects) {
    const Eigen::Vector2d p = pose.transformPoint(object.centroid.head<2>());
    const double along = (p - ray_origin_).dot(ray_direction_);
    const double lateral = std::abs(cross2(ray_direction_, p - ray_origin_));
    if (along < 0.2 || along > options_.search_distance + options_.ray_corridor) continue;
    if (lateral <= best_lateral) {
      best = p;
      best_lateral = lateral;
    }
  }
  if (!best) return;
  sightings_.push_back(*best);
  constexpr std::size_t kKept = 9;
  if (sightings_.size() > kKept) sightings_.erase(sightings_.begin());
  const Eigen::Vector2d centre = object_ ? *object_ : median(sightings_);
  std::vector<Eigen::Vector2d> agreeing;
  for (const auto& s : sightings_) {
    if ((s - centre).norm() <= options_.object_agreement) agreeing.push_back(s);
  }
  if (static_cast<int>(agreeing.size()) >= options_.object_confirm) object_ = median(agreeing);
}

void FetchTask::observeBar(const msg::WheelchairEstimate& bar, const Pose2D& pose, Output* out) {
  // Estimates from before the filter restarted on arrival do not count.
  if (bar.header.stamp < recognising_since_ + Duration::seconds(options_.bar_settle_s)) return;
  if (!bar.converged) {
    bar_window_.clear();
    return;
  }
  bar_window_.push_back(bar.pose);
  if (static_cast<int>(bar_window_.size()) > options_.bar_confirm) {
    bar_window_.erase(bar_window_.begin());
  }
  if (static_cast<int>(bar_window_.size()) < options_.bar_confirm) return;
  // A converged filter can still be creeping towards the truth (the yaw
  // settles last): decide on a window of estimates that no longer move.
  Eigen::Vector2d mean_position = Eigen::Vector2d::Zero();
  double mean_yaw = 0.0;
  for (const Pose2D& p : bar_window_) {
    mean_position += p.position();
    mean_yaw += normalizeAngle(p.yaw - bar_window_.front().yaw);
  }
  mean_position /= static_cast<double>(bar_window_.size());
  mean_yaw = normalizeAngle(bar_window_.front().yaw + mean_yaw / bar_window_.size());
  for (const Pose2D& p : bar_window_) {
    if ((p.position() - mean_position).norm() > options_.bar_steady_xy ||
        std::abs(normalizeAngle(p.yaw - mean_yaw)) > options_.bar_steady_yaw) {
      return;
    }
  }
  const Pose2D estimate{mean_position.x(), mean_position.y(), mean_yaw};
  bar_window_.clear();
  const double off_xy = (estimate.position() - options_.bar_nominal.position()).norm();
  const double off_yaw = std::abs(normalizeAngle(estimate.yaw - options_.bar_nominal.yaw));
  if ((off_xy > options_.bar_alignment_xy || off_yaw > options_.bar_alignment_yaw) &&
      alignments_ < options_.max_alignments) {
    // Where the base must stand for the bar to be where the hands hold it.
    const Pose2D target = pose.compose(estimate.compose(options_.bar_nominal.inverse()));
    const Eigen::Vector2d local = pose.inverse().transformPoint(target.position());
    setGoal({target, true, local.x() < 0.0});
    phase_ = Phase::kAligning;
    ++alignments_;
    out->event = EscortEvent::kBarMisaligned;
    return;
  }
  bar_decided_ = estimate;
  out->event = EscortEvent::kBarRecognised;
}

FetchTask::Output FetchTask::update(const Inputs& in) {
  Output out;
  if (!in.odometry) return out;  // nothing to steer by yet
  const Pose2D& pose = *in.odometry;
  if (in.state != last_state_) {
    last_state_ = in.state;
    onStateEntered(in.state, in, &out);
  }
  if (in.objects != nullptr && (phase_ == Phase::kBackingOff || phase_ == Phase::kSearching ||
                                phase_ == Phase::kApproaching)) {
    observeObjects(*in.objects, pose);
  }
  // Stops, suspensions and the other states stand still.
  const bool may_walk =
      in.state == EscortState::kWalkingToObject || in.state == EscortState::kReturning;
  switch (phase_) {
    case Phase::kReleasing:
      if (const auto done = armResult(in)) {
        awaited_arm_id_ = 0;
        if (in.arm->holding_bar) {
          out.arm = armCommand(in.now, msg::ArmAction::kReleaseBar);  // try again
        } else {
          phase_ = Phase::kBackingOff;
          setGoal({releasePoseBackedOff(), false, true});
        }
      }
      break;
    case Phase::kBackingOff:
      if (may_walk && walk(pose, &out)) {
        phase_ = Phase::kSearching;
        const Eigen::Vector2d end =
            ray_origin_ +
            std::max(0.3, options_.search_distance - options_.view_distance) * ray_direction_;
        setGoal({{end.x(), end.y(), 0.0}, false, false});
      }
      break;
    case Phase::kSearching:
      if (object_) {
        phase_ = Phase::kApproaching;
        // Stand reach_distance short of it on the line from here, facing it.
        approach_direction_ = (*object_ - pose.position()).normalized();
      } else {
        if (may_walk && walk(pose, &out)) out.event = EscortEvent::kObjectNotFound;
        break;
      }
      [[fallthrough]];
    case Phase::kApproaching:
      if (may_walk && object_) {
        // The goal follows the object's refined position along a fixed line.
        const Eigen::Vector2d stand = *object_ - options_.reach_distance * approach_direction_;
        const double heading = std::atan2(approach_direction_.y(), approach_direction_.x());
        goal_ = {{stand.x(), stand.y(), heading}, true, false};
        if (walk(pose, &out)) out.event = EscortEvent::kArrivedAtObject;
      }
      break;
    case Phase::kPicking:
      if (const auto done = armResult(in)) {
        awaited_arm_id_ = 0;
        out.event = *done ? EscortEvent::kObjectPicked : EscortEvent::kPickFailed;
      }
      break;
    case Phase::kReturnBackOff:
      if (may_walk && walk(pose, &out)) {
        phase_ = Phase::kReturnFinal;
        setGoal({release_pose_, true, false});
      }
      break;
    case Phase::kReturnFinal:
    case Phase::kAligning:
      if (may_walk && walk(pose, &out)) out.event = EscortEvent::kArrivedAtChair;
      break;
    case Phase::kRecognising:
      if (in.bar != nullptr) observeBar(*in.bar, pose, &out);
      break;
    case Phase::kGrasping:
      if (const auto done = armResult(in)) {
        awaited_arm_id_ = 0;
        out.event = *done ? EscortEvent::kGrasped : EscortEvent::kGraspFailed;
      }
      break;
    case Phase::kIdle:
      break;
  }
  return out;
}

}  // namespace attendant::control
