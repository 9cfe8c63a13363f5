// The topic registry: every topic's name, native type, schema and nominal
// rate, defined once and used by the bus, the recorder, the transport and
// the console.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "backend/msgs/enrollment_msgs.h"
#include "backend/msgs/escort_msgs.h"
#include "backend/msgs/following_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/msgs/sensor_msgs.h"

namespace google::protobuf {
class Descriptor;
}

namespace attendant {

// A typed topic name: publishing or subscribing with the wrong type does not compile.
template <typename T>
struct Topic {
  using Message = T;
  std::string_view name;
};

namespace topics {
inline constexpr Topic<msg::RawImage> kCameraColor{"/camera/color"};
inline constexpr Topic<msg::RawImage> kCameraDepth{"/camera/depth"};
inline constexpr Topic<msg::Skeletons> kSkeletons{"/camera/skeletons"};
inline constexpr Topic<msg::LaserScan> kLaserScan{"/laser/scan"};
inline constexpr Topic<msg::Imu> kImu{"/imu"};
inline constexpr Topic<msg::HandForce> kHandForce{"/hand_force"};
inline constexpr Topic<msg::Odometry> kOdometry{"/odom"};
inline constexpr Topic<msg::BaseVelocity> kCmdVel{"/cmd_vel"};
inline constexpr Topic<msg::GroundTruth> kGroundTruth{"/ground_truth"};
inline constexpr Topic<msg::Command> kCommand{"/command"};
inline constexpr Topic<msg::CommandReply> kCommandReply{"/command_reply"};
inline constexpr Topic<msg::BehaviorState> kBehaviorState{"/behavior/state"};
inline constexpr Topic<msg::Speech> kSpeech{"/speech"};
inline constexpr Topic<msg::Event> kEvents{"/events"};
inline constexpr Topic<msg::Diagnostics> kDiagnostics{"/diagnostics"};
inline constexpr Topic<msg::AttitudeMonitor> kAttitude{"/perception/attitude"};
inline constexpr Topic<msg::ObstacleEstimate> kObstacle{"/perception/obstacle"};
inline constexpr Topic<msg::WheelchairEstimate> kWheelchair{"/perception/wheelchair"};
inline constexpr Topic<msg::ParticleSet> kWheelchairParticles{"/perception/wheelchair/particles"};
inline constexpr Topic<msg::FaceEstimate> kFace{"/perception/face"};
inline constexpr Topic<msg::ParticleSet> kFaceParticles{"/perception/face/particles"};
inline constexpr Topic<msg::Gesture> kGesture{"/perception/gesture"};
inline constexpr Topic<msg::GaitState> kGaitState{"/gait/state"};
inline constexpr Topic<msg::PeopleTracks> kPeople{"/perception/people"};
inline constexpr Topic<msg::ModalityScores> kRecognitionScores{"/recognition/scores"};
inline constexpr Topic<msg::FusionResult> kRecognitionFusion{"/recognition/fusion"};
inline constexpr Topic<msg::FollowState> kFollowState{"/following/state"};
inline constexpr Topic<msg::EnrollmentStatus> kEnrollmentStatus{"/enrollment/status"};
}  // namespace topics

enum class TopicRole {
  kSensor,      // raw input; needed to re-run the backend on a recording
  kOutput,      // produced by the backend
  kActuation,   // commands to the robot's motors: the end of the sensor-to-command path
  kEvaluation,  // ground truth: recorded, never read by perception
};

struct TopicInfo {
  std::string name;
  std::string schema_name;       // fully qualified protobuf message name
  double nominal_rate_hz = 0.0;  // 0 for event-driven topics
  TopicRole role = TopicRole::kOutput;
  bool heavy = false;  // images and clouds: dropped first under load
  std::type_index native_type = typeid(void);
  const google::protobuf::Descriptor* descriptor = nullptr;
  // Native message (a pointer to the topic's native type) -> serialized protobuf.
  std::function<std::string(const void*)> encode;
  // Serialized protobuf -> native message; nullptr if the bytes do not parse.
  std::function<std::shared_ptr<const void>(const std::string&)> decode;
};

// All topics, in a stable order.
const std::vector<TopicInfo>& topicRegistry();
// nullptr for an unknown name.
const TopicInfo* findTopic(std::string_view name);

}  // namespace attendant
