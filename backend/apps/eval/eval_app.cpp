#include "backend/apps/eval/eval_app.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <optional>

#include "backend/apps/eval/eval_json.h"
#include "backend/apps/eval/eval_status.h"
#include "backend/apps/eval/laser_eval_commands.h"
#include "backend/apps/eval/recognition_scenario_eval.h"
#include "backend/core/config/config.h"
#include "backend/recognition/eval/body_evaluation.h"
#include "backend/recognition/eval/body_grid_search.h"
#include "backend/recognition/eval/face_evaluation.h"
#include "backend/recognition/eval/list_file.h"
#include "backend/recognition/fusion/fuzzy_fusion.h"

namespace attendant {
namespace {

using namespace recognition;

constexpr int kExitOk = kEvalExitOk;
constexpr int kExitInternal = kEvalExitInternal;
constexpr int kExitUsage = kEvalExitUsage;

struct CommonOptions {
  bool json = false;
  std::vector<std::string> config_files;
  std::vector<std::string> assignments;
  std::uint64_t seed = 1;
};

struct ListOptions {
  std::string train;
  std::string test;
  std::optional<std::string> target;
};

int fail(const Status& status) { return evalFailure(status); }

Result<Config> buildConfig(const CommonOptions& options) {
  Config config;
  for (const std::string& file : options.config_files) {
    if (Status s = config.loadFile(file); !s.isOk()) return s;
  }
  for (const std::string& a : options.assignments) {
    if (Status s = config.applyAssignment(a); !s.isOk()) return s;
  }
  return config;
}

int printReport(const CommonOptions& common, const EvaluationReport& report) {
  if (common.json) {
    std::cout << reportToJson(report).dump(2) << "\n";
  } else {
    std::cout << reportToText(report);
  }
  return kExitOk;
}

int runFace(const CommonOptions& common, const ListOptions& lists, bool crops,
            const std::vector<std::string>& held_out) {
  Result<Config> config = buildConfig(common);
  if (!config.isOk()) return fail(config.status());
  Result<std::vector<ListEntry>> train = readListFile(lists.train, ListKind::kPathLabel);
  if (!train.isOk()) return fail(train.status());
  Result<std::vector<ListEntry>> test = readListFile(lists.test, ListKind::kPathLabel);
  if (!test.isOk()) return fail(test.status());
  FaceEvalConfig eval;
  eval.recognizer = FaceRecognizerOptions::fromConfig(config.value());
  eval.detector = FaceDetectorOptions::fromConfig(config.value());
  eval.crops = crops;
  eval.target = lists.target;
  eval.held_out_labels = held_out;
  Result<EvaluationReport> report = evaluateFace(train.value(), test.value(), eval);
  if (!report.isOk()) return fail(report.status());
  return printReport(common, report.value());
}

int runBody(const CommonOptions& common, const ListOptions& lists, int window,
            const std::optional<std::string>& method) {
  Result<Config> config = buildConfig(common);
  if (!config.isOk()) return fail(config.status());
  BodyEvalConfig eval;
  eval.recognizer = BodyRecognizerOptions::fromConfig(config.value());
  if (method) {
    Result<BodyMethod> m = parseBodyMethod(*method);
    if (!m.isOk()) return fail(m.status());
    eval.recognizer.method = m.value();
  }
  Result<std::vector<ListEntry>> train = readListFile(lists.train, ListKind::kPathLabelFrameRange);
  if (!train.isOk()) return fail(train.status());
  Result<std::vector<ListEntry>> test = readListFile(lists.test, ListKind::kPathLabelFrameRange);
  if (!test.isOk()) return fail(test.status());
  eval.target = lists.target;
  eval.windows = {window};
  eval.seed = common.seed;
  Result<std::vector<EvaluationReport>> report = evaluateBody(train.value(), test.value(), eval);
  if (!report.isOk()) return fail(report.status());
  return printReport(common, report->front());
}

int runBodyGrid(const CommonOptions& common, const std::string& train_path,
                const std::optional<std::string>& method, int folds) {
  Result<Config> config = buildConfig(common);
  if (!config.isOk()) return fail(config.status());
  BodyGridConfig grid;
  grid.recognizer = BodyRecognizerOptions::fromConfig(config.value());
  if (method) {
    Result<BodyMethod> m = parseBodyMethod(*method);
    if (!m.isOk()) return fail(m.status());
    grid.recognizer.method = m.value();
  }
  grid.folds = folds;
  grid.seed = common.seed;
  Result<std::vector<ListEntry>> train = readListFile(train_path, ListKind::kPathLabelFrameRange);
  if (!train.isOk()) return fail(train.status());
  Result<GridSearchResult> result = searchBodySvmGrid(train.value(), grid);
  if (!result.isOk()) return fail(result.status());
  if (common.json) {
    std::cout << gridToJson(result.value(), bodyMethodName(grid.recognizer.method)).dump(2) << "\n";
  } else {
    std::cout << "best C " << result->best.c << ", gamma " << result->best.gamma
              << ", cross-validated 1 - EER " << result->best.score << "\n";
  }
  return kExitOk;
}

// "none" -> nullopt; a number in [0, 1] -> the number.
Result<std::optional<double>> parseScore(const std::string& name, const std::string& text) {
  if (text == "none") return std::optional<double>();
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v) && v >= 0.0 && v <= 1.0) {
      return std::optional<double>(v);
    }
  } catch (const std::exception&) {
  }
  return invalidArgument(name + " '" + text + "': allowed: a number in [0, 1] or none");
}

int runFuse(const CommonOptions& common, const std::string& face, const std::string& body,
            const std::string& dress) {
  Result<Config> config = buildConfig(common);
  if (!config.isOk()) return fail(config.status());
  Result<std::optional<double>> f = parseScore("--face-distance", face);
  Result<std::optional<double>> b = parseScore("--body", body);
  Result<std::optional<double>> d = parseScore("--dress", dress);
  for (const Status* s : {&f.status(), &b.status(), &d.status()}) {
    if (!s->isOk()) return fail(*s);
  }
  Result<std::unique_ptr<FuzzyFusion>> fusion =
      FuzzyFusion::load(FuzzyFusionOptions::fromConfig(config.value()));
  if (!fusion.isOk()) return fail(fusion.status());
  Result<FusionResult> result = fusion.value()->fuse({f.value(), b.value(), d.value()});
  if (!result.isOk()) return fail(result.status());
  if (common.json) {
    std::cout << fusionToJson(result.value()).dump(2) << "\n";
  } else {
    std::cout << fusionToText(result.value());
  }
  return kExitOk;
}

int runConfusion(const CommonOptions& common, const ConfusionCounts& counts) {
  if (counts.tp < 0 || counts.fp < 0 || counts.fn < 0 || counts.tn < 0) {
    return fail(invalidArgument("confusion counts must be >= 0"));
  }
  const ErrorRates rates = ratesFromConfusion(counts);
  if (common.json) {
    std::cout << confusionToJson(counts, rates).dump(2) << "\n";
  } else {
    std::cout << "accuracy " << rates.accuracy << ", FAR " << rates.far << ", FRR " << rates.frr
              << "\n";
  }
  return kExitOk;
}

void addCommon(CLI::App* app, CommonOptions* common) {
  app->add_flag("--json", common->json, "Print the result as JSON on stdout");
  app->add_option("--config", common->config_files,
                  "Config YAML overriding the defaults; may repeat");
  app->add_option("--set", common->assignments, "Override one parameter: key=value; may repeat");
  app->add_option("--seed", common->seed, "Seed of every random draw (SVM probability folds)");
}

void addLists(CLI::App* app, ListOptions* lists, const char* line_format) {
  app->add_option("--train", lists->train, std::string("Training list, lines ") + line_format)
      ->required();
  app->add_option("--test", lists->test, std::string("Test list, lines ") + line_format)
      ->required();
  app->add_option("--target", lists->target,
                  "Only this label as the target (default: every test label in turn)");
}

}  // namespace

int runEvalApp(int argc, char** argv) {
  CLI::App app{"attendant-eval: offline evaluation of face, body-size and fused user recognition"};
  app.require_subcommand(1);
  CommonOptions common;

  ListOptions face_lists;
  bool crops = false;
  std::vector<std::string> held_out;
  CLI::App* face = app.add_subcommand("face", "Fisherfaces verification on image lists");
  addLists(face, &face_lists, "'path;label'");
  face->add_flag("--crops", crops, "Images are face crops already: skip detection");
  face->add_option("--held-out", held_out,
                   "Labels left out of training except their own enrollment (comma separated)")
      ->delimiter(',');
  addCommon(face, &common);

  ListOptions body_lists;
  int window = 1;
  std::optional<std::string> method;
  CLI::App* body = app.add_subcommand("body", "Body-size verification on UTKinect skeleton takes");
  addLists(body, &body_lists, "'path;label[;first;last]'");
  body->add_option("--window", window, "Frames per scored sample (1 = per frame)")
      ->check(CLI::Range(1, 100000));
  body->add_option("--method", method, "baseline (thesis) or improved (default from config)");
  addCommon(body, &common);

  std::string grid_train;
  std::optional<std::string> grid_method;
  int grid_folds = 4;
  CLI::App* grid = app.add_subcommand(
      "body-grid", "Cross-validated (C, gamma) grid search of the body SVM on training takes");
  grid->add_option("--train", grid_train, "Training list, lines 'path;label[;first;last]'")
      ->required();
  grid->add_option("--method", grid_method, "baseline or improved (default from config)");
  grid->add_option("--folds", grid_folds, "Contiguous-block folds per take")
      ->check(CLI::Range(2, 20));
  addCommon(grid, &common);

  std::string face_distance, body_score, dress_score;
  CLI::App* fuse = app.add_subcommand("fuse", "Fuse modality scores with the fuzzy rule base");
  fuse->add_option("--face-distance", face_distance, "Normalised face distance or none")
      ->required();
  fuse->add_option("--body", body_score, "Body similarity or none")->required();
  fuse->add_option("--dress", dress_score, "Dress similarity or none")->required();
  addCommon(fuse, &common);

  ConfusionCounts counts;
  CLI::App* confusion = app.add_subcommand("confusion", "Accuracy, FAR and FRR from counts");
  confusion->add_option("--tp", counts.tp, "True positives")->required();
  confusion->add_option("--fp", counts.fp, "False positives")->required();
  confusion->add_option("--fn", counts.fn, "False negatives")->required();
  confusion->add_option("--tn", counts.tn, "True negatives")->required();
  addCommon(confusion, &common);
  LaserEvalCommands laser_commands(app);
  RecognitionScenarioCommand recognition_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "attendant-eval: " << e.what() << "\nRun with --help for the options.\n";
    return kExitUsage;
  }
  try {
    if (*face) return runFace(common, face_lists, crops, held_out);
    if (*body) return runBody(common, body_lists, window, method);
    if (*grid) return runBodyGrid(common, grid_train, grid_method, grid_folds);
    if (*fuse) return runFuse(common, face_distance, body_score, dress_score);
    if (laser_commands.chosen()) return laser_commands.run();
    if (recognition_command.chosen()) return recognition_command.run();
    return runConfusion(common, counts);
  } catch (const std::exception& error) {
    std::cerr << "attendant-eval: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace attendant
