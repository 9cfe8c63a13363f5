// Runs one of the project's executables the way a user would, for the CLI
// tests: exit code and everything it printed.
#pragma once

#include <string>

namespace attendant::testing {

struct CommandOutcome {
  int exit_code = -1;  // -1 when it could not run or did not exit normally
  std::string output;  // stdout and stderr together
};

// `program arguments` through the shell (arguments are shell words).
CommandOutcome runCommand(const std::string& program, const std::string& arguments);

struct SeparateOutcome {
  int exit_code = -1;  // as in CommandOutcome
  std::string out;     // stdout (a report, JSON)
  std::string err;     // stderr (logs, error messages)
};

// The same with stdout and stderr kept apart (stderr through a temporary
// file of its own, so tests running in parallel do not share it).
SeparateOutcome runCommandSeparately(const std::string& program, const std::string& arguments);

}  // namespace attendant::testing
