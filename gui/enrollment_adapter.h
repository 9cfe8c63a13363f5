// /enrollment/status -> the enrollment panel's progress.
#pragma once

#include "backend/msgs/enrollment_msgs.h"
#include "widgets/enrollment_panel.h"

namespace attendant::gui {

widgets::EnrollmentProgress enrollmentProgress(const msg::EnrollmentStatus& status);

}  // namespace attendant::gui
