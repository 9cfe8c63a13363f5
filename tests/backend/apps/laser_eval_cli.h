// Running attendant-eval's laser subcommands (legs, slam) as a user would,
// for the CLI tests and the evaluations on the shared laser data.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace attendant::testing {

inline CommandOutcome runEval(const std::string& arguments) {
  return runCommand(ATTENDANT_EVAL_BIN, arguments);
}

// Runs a subcommand with --json and parses what it printed (stdout and
// stderr come together; a successful run prints only the JSON document).
inline nlohmann::json runEvalJson(const std::string& arguments) {
  const CommandOutcome outcome = runEval(arguments + " --json");
  EXPECT_EQ(outcome.exit_code, 0) << arguments << "\n" << outcome.output;
  const nlohmann::json parsed = nlohmann::json::parse(outcome.output, nullptr, false);
  EXPECT_FALSE(parsed.is_discarded()) << arguments << "\n" << outcome.output;
  return parsed.is_discarded() ? nlohmann::json::object() : parsed;
}

}  // namespace attendant::testing
