// Converters of the escort messages (escort_msgs.h <-> proto/attendant/escort.proto)
// and their ProtoOf entries, for the topic registry.
#pragma once

#include "attendant/escort.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/escort_msgs.h"

namespace attendant::msg {

ATTENDANT_PROTO_OF(ObstacleEstimate, ::attendant::ObstacleEstimate);
// fromProto throws std::invalid_argument when the packed arrays differ in length.
ATTENDANT_PROTO_OF(ParticleSet, ::attendant::ParticleSet);
// fromProto throws std::invalid_argument when the edge arrays differ in length.
ATTENDANT_PROTO_OF(WheelchairEstimate, ::attendant::WheelchairEstimate);
ATTENDANT_PROTO_OF(FaceEstimate, ::attendant::FaceEstimate);
// fromProto throws std::invalid_argument when the point arrays differ in length.
ATTENDANT_PROTO_OF(Gesture, ::attendant::Gesture);
ATTENDANT_PROTO_OF(GaitState, ::attendant::GaitState);

}  // namespace attendant::msg
