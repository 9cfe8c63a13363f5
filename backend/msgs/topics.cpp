#include "backend/msgs/topics.h"

#include <stdexcept>

#include "backend/msgs/convert.h"
#include "backend/msgs/enrollment_convert.h"
#include "backend/msgs/escort_convert.h"
#include "backend/msgs/following_convert.h"
#include "backend/msgs/manipulation_convert.h"
#include "backend/msgs/manipulation_topics.h"
#include "backend/msgs/slam_convert.h"
#include "backend/msgs/slam_topics.h"

namespace attendant {
namespace {

template <typename T>
TopicInfo describe(Topic<T> topic, double rate_hz, TopicRole role, bool heavy = false) {
  using Proto = typename msg::ProtoOf<T>::type;
  TopicInfo info;
  info.name = std::string(topic.name);
  info.schema_name = Proto::descriptor()->full_name();
  info.nominal_rate_hz = rate_hz;
  info.role = role;
  info.heavy = heavy;
  info.native_type = typeid(T);
  info.descriptor = Proto::descriptor();
  info.encode = [](const void* native) {
    Proto proto;
    msg::toProto(*static_cast<const T*>(native), &proto);
    return proto.SerializeAsString();
  };
  info.decode = [](const std::string& bytes) -> std::shared_ptr<const void> {
    Proto proto;
    if (!proto.ParseFromString(bytes)) return nullptr;
    try {
      return std::make_shared<const T>(msg::fromProto(proto));
    } catch (const std::invalid_argument&) {
      return nullptr;  // parsed, but violates a structural rule of the native type
    }
  };
  return info;
}

std::vector<TopicInfo> buildRegistry() {
  using R = TopicRole;
  return {
      describe(topics::kCameraColor, 30.0, R::kSensor, true),
      describe(topics::kCameraDepth, 30.0, R::kSensor, true),
      describe(topics::kSkeletons, 30.0, R::kSensor),
      describe(topics::kLaserScan, 37.5, R::kSensor),
      describe(topics::kImu, 100.0, R::kSensor),
      describe(topics::kHandForce, 100.0, R::kSensor),
      describe(topics::kOdometry, 50.0, R::kSensor),
      describe(topics::kCmdVel, 0.0, R::kActuation),
      describe(topics::kGroundTruth, 30.0, R::kEvaluation),
      describe(topics::kCommand, 0.0, R::kSensor),  // operator input is needed to re-run
      describe(topics::kCommandReply, 0.0, R::kOutput),
      describe(topics::kBehaviorState, 0.0, R::kOutput),
      describe(topics::kSpeech, 0.0, R::kOutput),
      describe(topics::kEvents, 0.0, R::kOutput),
      describe(topics::kDiagnostics, 1.0, R::kOutput),
      describe(topics::kAttitude, 100.0, R::kOutput),
      describe(topics::kObstacle, 30.0, R::kOutput),
      describe(topics::kWheelchair, 30.0, R::kOutput),
      describe(topics::kWheelchairParticles, 10.0, R::kOutput),
      describe(topics::kFace, 30.0, R::kOutput),
      describe(topics::kFaceParticles, 10.0, R::kOutput),
      describe(topics::kGesture, 30.0, R::kOutput),
      describe(topics::kGaitState, 100.0, R::kOutput),
      describe(topics::kPeople, 37.5, R::kOutput),
      describe(topics::kRecognitionScores, 30.0, R::kOutput),
      describe(topics::kRecognitionFusion, 30.0, R::kOutput),
      describe(topics::kFollowState, 0.0, R::kOutput),
      describe(topics::kEnrollmentStatus, 0.0, R::kOutput),
      describe(topics::kObjects, 10.0, R::kOutput),
      describe(topics::kArmCommand, 0.0, R::kActuation),
      // The arms' sensors: needed to re-run the behaviour on a recording.
      describe(topics::kArmState, 10.0, R::kSensor),
      describe(topics::kMapPose, 37.5, R::kOutput),
      describe(topics::kMap, 1.0, R::kOutput, true),
  };
}

}  // namespace

const std::vector<TopicInfo>& topicRegistry() {
  static const std::vector<TopicInfo> registry = buildRegistry();
  return registry;
}

const TopicInfo* findTopic(std::string_view name) {
  for (const auto& info : topicRegistry()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace attendant
