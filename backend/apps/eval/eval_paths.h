// Checks of the files and folders named on attendant-eval's command line,
// made before any work so a typo fails at once with the option's name.
#pragma once

#include <string>

#include "backend/core/status.h"

namespace attendant {

// kNotFound when `path` does not exist, kInvalidArgument when it is not a
// regular file; `what` says what is allowed ("a ROS 1 bag (.bag)").
Status checkInputFile(const std::string& option, const std::string& path, const std::string& what);

// The folder `prefix` writes into (the prefix's parent, "." for none) must
// exist: kNotFound otherwise.
Status checkOutputPrefix(const std::string& option, const std::string& prefix);

}  // namespace attendant
