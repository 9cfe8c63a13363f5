// attendant-eval's laser subcommands, kept apart from eval_app.cpp:
//
//   attendant-eval legs --bag FILE [--scan-topic T] [--truth-topic T]
//                       [--match-radius M] [--json]          (legs_evaluation.h)
//   attendant-eval slam --carmen FILE [--odom-noise-trans X] [--odom-noise-rot Y]
//                       [--seed N] [--max-scans N] [--map-out PATH_PREFIX] [--json]
//                                                            (slam_evaluation.h)
// Both also take --config FILE and --set key=value (people.* / slammot.*).
#pragma once

#include "backend/apps/eval/legs_evaluation.h"
#include "backend/apps/eval/slam_evaluation.h"

namespace CLI {
class App;
}

namespace attendant {

// Holds the options of "legs" and "slam" (CLI11 writes into them while
// parsing, hence neither copyable nor movable). Exit codes as eval_app's:
// 0 ok, 1 internal error, 2 usage or input error (the message on stderr
// names the option, file or topic and what is allowed).
class LaserEvalCommands {
 public:
  // Adds the `legs` and `slam` subcommands to `app`; the options bind to
  // this object, which must outlive the parse.
  explicit LaserEvalCommands(CLI::App& app);
  LaserEvalCommands(const LaserEvalCommands&) = delete;
  LaserEvalCommands& operator=(const LaserEvalCommands&) = delete;

  // After parsing: whether the command line chose one of them.
  bool chosen() const;
  // Runs the chosen one and prints its result; returns the exit code.
  int run() const;

 private:
  CLI::App* legs_ = nullptr;
  CLI::App* slam_ = nullptr;
  LegsEvalOptions legs_options_;
  SlamEvalOptions slam_options_;
  bool json_ = false;
};

}  // namespace attendant
