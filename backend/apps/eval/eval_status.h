// attendant-eval's exit codes and how a failed Status becomes one, shared by
// every subcommand so they report errors alike.
#pragma once

#include <iostream>

#include "backend/core/status.h"

namespace attendant {

inline constexpr int kEvalExitOk = 0;
inline constexpr int kEvalExitInternal = 1;
inline constexpr int kEvalExitUsage = 2;  // bad option, missing or malformed input

// Prints "attendant-eval: <message>" and returns the exit code: usage for
// bad arguments, missing files and malformed data, internal otherwise.
inline int evalFailure(const Status& status) {
  std::cerr << "attendant-eval: " << status.message() << "\n";
  const StatusCode c = status.code();
  const bool input =
      c == StatusCode::kInvalidArgument || c == StatusCode::kNotFound || c == StatusCode::kDataLoss;
  return input ? kEvalExitUsage : kEvalExitInternal;
}

}  // namespace attendant
