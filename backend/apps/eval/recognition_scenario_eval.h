// attendant-eval recognition: the thesis' online test of multimodal user
// recognition (4.3.1, tables 4-2..4-6) on a simulated scenario.
//
//   attendant-eval recognition --scenario FILE [--seed N] [--duration S] [--json]
//                              [--config FILE] [--set key=value] [--trace FILE.csv]
//
// Runs the same Backend as `attendant-backend --scenario FILE --rate max`
// (simulator, people tracking, recognition with the scenario's user enrolled
// at start, behaviour) and scores every person-frame the recognition stage
// published against /ground_truth (recognition/eval/online_recognition_scorer.h):
// confusion matrix, accuracy, FAR and FRR of the face, body-size and
// dress-colour modalities at their accept thresholds and of the fused
// decision, the person-frames each modality was missing, EER per modality,
// the same by distance band, and per person. Text, or JSON with --json;
// --trace writes every person-frame's scores and decision as CSV.
// Exit codes: 0 ok, 1 internal error, 2 usage error, missing or malformed
// scenario or config, or a scenario without the following robot.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace attendant {

class RecognitionScenarioCommand {
 public:
  // Adds the `recognition` subcommand to `app`; the options bind to this
  // object, which must outlive the parse.
  explicit RecognitionScenarioCommand(CLI::App& app);
  RecognitionScenarioCommand(const RecognitionScenarioCommand&) = delete;
  RecognitionScenarioCommand& operator=(const RecognitionScenarioCommand&) = delete;

  // After parsing: whether the command line chose this subcommand.
  bool chosen() const;
  // Runs the scenario and prints the report; returns the exit code.
  int run() const;

 private:
  struct Options {
    std::string scenario;
    std::optional<std::uint64_t> seed;
    std::optional<double> duration;  // s, simulated
    bool json = false;
    std::vector<std::string> config_files;
    std::vector<std::string> assignments;
    std::string trace;  // CSV path, empty: none
  };

  CLI::App* command_ = nullptr;
  Options options_;
};

}  // namespace attendant
