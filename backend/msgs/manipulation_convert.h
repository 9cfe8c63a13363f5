// Converters of the manipulation messages (manipulation_msgs.h <->
// proto/attendant/manipulation.proto) and their ProtoOf entries.
#pragma once

#include "attendant/manipulation.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/manipulation_msgs.h"

namespace attendant::msg {

#define ATTENDANT_MANIPULATION_PROTO_OF(NATIVE, PROTO) \
  template <>                                          \
  struct ProtoOf<NATIVE> {                             \
    using type = PROTO;                                \
  };                                                   \
  void toProto(const NATIVE& in, PROTO* out);          \
  NATIVE fromProto(const PROTO& in)

ATTENDANT_MANIPULATION_PROTO_OF(DetectedObjects, ::attendant::DetectedObjects);
ATTENDANT_MANIPULATION_PROTO_OF(ArmCommand, ::attendant::ArmCommand);
ATTENDANT_MANIPULATION_PROTO_OF(ArmState, ::attendant::ArmState);

#undef ATTENDANT_MANIPULATION_PROTO_OF

}  // namespace attendant::msg
