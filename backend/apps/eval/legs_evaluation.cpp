#include "backend/apps/eval/legs_evaluation.h"

#include <cmath>
#include <cstdio>

#include "backend/apps/eval/eval_paths.h"
#include "backend/core/config/config_sources.h"
#include "backend/io/importers/annotated_scans.h"
#include "backend/io/importers/ros1_bag_reader.h"
#include "backend/perception/people/leg_detector.h"

namespace attendant {
namespace {

using perception::LegDetection;
using perception::LegDetector;
using perception::LegDetectorOptions;
using perception::MatchCounts;

bool hasTopic(const io::Ros1BagReader& bag, const std::string& topic) {
  return bag.topic(topic).isOk();
}

// An absent topic named on the command line: the reader's message lists the
// bag's topics; this adds which option to change.
Status requireTopic(const io::Ros1BagReader& bag, const std::string& topic, const char* option) {
  Result<io::Ros1TopicInfo> info = bag.topic(topic);
  if (info.isOk()) return Status::ok();
  return notFound(info.status().message() + "; choose one with " + option);
}

// One scan sequence, each scan with its truth (empty without annotations).
struct ScoredScans {
  std::vector<msg::LaserScan> scans;
  std::vector<std::vector<Eigen::Vector2d>> truth;
};

Result<ScoredScans> readScans(const io::Ros1BagReader& bag, const std::string& scan_topic,
                              const std::optional<std::string>& truth_topic) {
  ScoredScans out;
  if (truth_topic) {
    Result<std::vector<io::AnnotatedScan>> annotated =
        io::readAnnotatedScans(bag, scan_topic, *truth_topic);
    if (!annotated.isOk()) return annotated.status();
    for (io::AnnotatedScan& a : annotated.value()) {
      out.scans.push_back(std::move(a.scan.scan));
      out.truth.push_back(std::move(a.annotations));
    }
    return out;
  }
  Result<std::vector<io::Ros1LaserScan>> scans = bag.readLaserScans(scan_topic);
  if (!scans.isOk()) return scans.status();
  for (io::Ros1LaserScan& s : scans.value()) out.scans.push_back(std::move(s.scan));
  out.truth.resize(out.scans.size());
  return out;
}

}  // namespace

double LegsEvalResult::falsePositivesPerScan() const {
  return scans == 0 ? 0.0 : static_cast<double>(counts.false_positives) / scans;
}

Result<LegsEvalResult> evaluateLegs(const LegsEvalOptions& options) {
  if (!(options.match_radius > 0.0) || !std::isfinite(options.match_radius)) {
    char text[64];
    std::snprintf(text, sizeof(text), "%g", options.match_radius);
    return invalidArgument(std::string("--match-radius ") + text +
                           ": allowed: a distance in m > 0 (default 0.15)");
  }
  Result<Config> config = configFromSources(options.config_files, options.assignments);
  if (!config.isOk()) return config.status();
  if (Status s = checkInputFile("--bag", options.bag, "a ROS 1 bag (format 2.0)"); !s.isOk()) {
    return s;
  }
  Result<io::Ros1BagReader> bag = io::Ros1BagReader::open(options.bag);
  if (!bag.isOk()) return bag.status();

  LegsEvalResult result;
  result.bag = options.bag;
  result.match_radius = options.match_radius;
  if (options.scan_topic) {
    result.scan_topic = *options.scan_topic;
  } else {
    result.scan_topic =
        hasTopic(bag.value(), io::kLegTrackerScanTopic) ? io::kLegTrackerScanTopic : "/scan";
  }
  if (Status s = requireTopic(bag.value(), result.scan_topic, "--scan-topic"); !s.isOk()) return s;
  if (options.truth_topic) {
    if (Status s = requireTopic(bag.value(), *options.truth_topic, "--truth-topic"); !s.isOk()) {
      return s;
    }
    result.truth_topic = options.truth_topic;
  } else if (hasTopic(bag.value(), io::kLegTrackerAnnotationTopic)) {
    result.truth_topic = io::kLegTrackerAnnotationTopic;
  }

  // The bag first: its errors are the user's and loading the model takes a while.
  Result<ScoredScans> scans = readScans(bag.value(), result.scan_topic, result.truth_topic);
  if (!scans.isOk()) return scans.status();
  const LegDetectorOptions detector_options = LegDetectorOptions::fromConfig(config.value());
  result.min_probability = detector_options.min_probability;
  Result<LegDetector> detector = LegDetector::create(detector_options);
  if (!detector.isOk()) return detector.status();

  std::vector<LegDetection> legs;
  std::vector<Eigen::Vector2d> positions;
  for (std::size_t k = 0; k < scans->scans.size(); ++k) {
    detector->detect(scans->scans[k], &legs);
    positions.clear();
    for (const LegDetection& leg : legs) positions.push_back(leg.position);
    result.counts += perception::matchPoints(positions, scans->truth[k], options.match_radius);
  }
  result.scans = scans->scans.size();
  return result;
}

nlohmann::json legsToJson(const LegsEvalResult& result) {
  nlohmann::json j;
  j["bag"] = result.bag;
  j["scan_topic"] = result.scan_topic;
  j["truth_topic"] = result.truth_topic ? nlohmann::json(*result.truth_topic) : nlohmann::json();
  j["match_radius_m"] = result.match_radius;
  j["min_probability"] = result.min_probability;
  j["scans"] = result.scans;
  j["detections"] = result.detections();
  j["truth"] = result.truth();
  j["true_positives"] = result.counts.true_positives;
  j["false_positives"] = result.counts.false_positives;
  j["false_negatives"] = result.counts.false_negatives;
  j["precision"] = result.counts.precision();
  j["recall"] = result.counts.recall();
  j["fp_per_scan"] = result.falsePositivesPerScan();
  return j;
}

std::string legsToText(const LegsEvalResult& result) {
  char figures[320];
  std::snprintf(figures, sizeof(figures),
                "match radius %.3f m, threshold %.2f\n"
                "  %zu detections, %zu true legs: precision %.3f recall %.3f "
                "(tp %zu fp %zu fn %zu), %.3f false positives per scan\n",
                result.match_radius, result.min_probability, result.detections(), result.truth(),
                result.counts.precision(), result.counts.recall(), result.counts.true_positives,
                result.counts.false_positives, result.counts.false_negatives,
                result.falsePositivesPerScan());
  const std::string truth =
      result.truth_topic ? "truth " + *result.truth_topic : std::string("no truth topic");
  return result.bag + ": " + std::to_string(result.scans) + " scans on " + result.scan_topic +
         ", " + truth + ", " + figures;
}

}  // namespace attendant
