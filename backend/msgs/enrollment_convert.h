// Converters of the enrollment messages (enrollment_msgs.h) and their
// ProtoOf entries, next to the others in convert.h.
#pragma once

#include "attendant/enrollment.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/enrollment_msgs.h"

namespace attendant::msg {

template <>
struct ProtoOf<EnrollmentStatus> {
  using type = ::attendant::EnrollmentStatus;
};
void toProto(const EnrollmentStatus& in, ::attendant::EnrollmentStatus* out);
// Throws std::invalid_argument for a state out of range or negative counts.
EnrollmentStatus fromProto(const ::attendant::EnrollmentStatus& in);

}  // namespace attendant::msg
