// attendant-eval legs: the laser leg detector (clustering + random forest,
// backend/perception/people) run over every scan of a ROS 1 bag and scored
// against the bag's geometry_msgs/PoseArray annotation, one to one within a
// match radius (Hungarian matching, people_evaluation.h).
//
// leg_tracker's annotated bags (/training_scan + /leg_cluster_positions)
// annotate only the walking person's legs: legs of anyone else count as false
// positives, so the precision is a lower bound. Without an annotation topic
// the recording is taken to have no people: every detection is false.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/perception/people/people_evaluation.h"

namespace attendant {

struct LegsEvalOptions {
  std::string bag;
  // Default: /training_scan when the bag has it, else /scan.
  std::optional<std::string> scan_topic;
  // Default: /leg_cluster_positions when the bag has it, else no truth.
  // Given explicitly, the bag must have it.
  std::optional<std::string> truth_topic;
  double match_radius = 0.15;             // m, detection to annotation, > 0
  std::vector<std::string> config_files;  // people.* overrides
  std::vector<std::string> assignments;   // "key=value"
};

struct LegsEvalResult {
  std::string bag;
  std::string scan_topic;
  std::optional<std::string> truth_topic;  // nullopt: no truth, every detection false
  double match_radius = 0.0;               // m
  double min_probability = 0.0;            // the detector's threshold in force
  std::size_t scans = 0;
  perception::MatchCounts counts;

  std::size_t detections() const { return counts.true_positives + counts.false_positives; }
  std::size_t truth() const { return counts.true_positives + counts.false_negatives; }
  double falsePositivesPerScan() const;
};

// Input errors (missing or foreign bag, unknown topic, bad radius or config)
// come back as kNotFound / kInvalidArgument / kDataLoss naming what was
// wrong and what is allowed.
Result<LegsEvalResult> evaluateLegs(const LegsEvalOptions& options);

// {"bag", "scan_topic", "truth_topic" (null without truth), "match_radius_m",
//  "min_probability", "scans", "detections", "truth", "true_positives",
//  "false_positives", "false_negatives", "precision", "recall", "fp_per_scan"}.
// precision is 0 without detections, recall 0 without truth.
nlohmann::json legsToJson(const LegsEvalResult& result);
std::string legsToText(const LegsEvalResult& result);

}  // namespace attendant
