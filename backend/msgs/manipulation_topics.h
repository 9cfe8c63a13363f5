// The topics of the humanoid's arms and the objects it fetches, kept out of
// topics.h so that only the modules that use them include their messages.
// They are in the topic registry like every other topic.
#pragma once

#include "backend/msgs/manipulation_msgs.h"
#include "backend/msgs/topics.h"

namespace attendant::topics {

inline constexpr Topic<msg::DetectedObjects> kObjects{"/perception/objects"};
inline constexpr Topic<msg::ArmCommand> kArmCommand{"/arm/command"};
inline constexpr Topic<msg::ArmState> kArmState{"/arm/state"};

}  // namespace attendant::topics
