// Converters of the user-following messages (following_msgs.h) and their
// ProtoOf entries, next to the others in convert.h.
#pragma once

#include "attendant/following.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/following_msgs.h"

namespace attendant::msg {

ATTENDANT_PROTO_OF(PeopleTracks, ::attendant::PeopleTracks);
ATTENDANT_PROTO_OF(ModalityScores, ::attendant::ModalityScores);
ATTENDANT_PROTO_OF(FusionResult, ::attendant::FusionResult);
ATTENDANT_PROTO_OF(FollowState, ::attendant::FollowState);

}  // namespace attendant::msg
