// Exit codes shared by the command-line tools, and turning an error into
// a message and its code.
#pragma once

#include <iostream>
#include <string>

#include "backend/core/status.h"

namespace attendant::apps {

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;     // bad arguments, files or names: the user's to fix
constexpr int kExitInternal = 3;  // anything else: ours

// Prints "program: message" on stderr and returns the exit code for it.
inline int reportFailure(const char* program, const Status& status) {
  std::cerr << program << ": " << status.message() << "\n";
  const StatusCode code = status.code();
  const bool input = code == StatusCode::kInvalidArgument || code == StatusCode::kNotFound ||
                     code == StatusCode::kDataLoss || code == StatusCode::kFailedPrecondition;
  return input ? kExitUsage : kExitInternal;
}

}  // namespace attendant::apps
