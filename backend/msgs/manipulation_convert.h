// Converters of the manipulation messages (manipulation_msgs.h <->
// proto/attendant/manipulation.proto) and their ProtoOf entries.
#pragma once

#include "attendant/manipulation.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/manipulation_msgs.h"

namespace attendant::msg {

ATTENDANT_PROTO_OF(DetectedObjects, ::attendant::DetectedObjects);
ATTENDANT_PROTO_OF(ArmCommand, ::attendant::ArmCommand);
ATTENDANT_PROTO_OF(ArmState, ::attendant::ArmState);

}  // namespace attendant::msg
