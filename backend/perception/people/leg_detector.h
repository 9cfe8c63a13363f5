// Leg detection in one scan: clustering, features, random-forest scores.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/perception/people/leg_classifier.h"
#include "backend/perception/people/leg_features.h"
#include "backend/perception/people/scan_clusterer.h"

namespace attendant {
class Config;
}

namespace attendant::perception {

struct LegDetection {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, scan sensor frame (cluster centroid)
  double probability = 0.0;                            // forest vote fraction
  int cluster = -1;                                    // index into LegDetector::clusters()
};

struct LegDetectorOptions {
  ClusteringOptions clustering;
  double min_probability = 0.4;  // vote fraction for a cluster to count as a leg
  // Vote fraction from which a cluster below min_probability is a weak leg:
  // it may keep a confirmed track alive but never starts one.
  double maintain_probability = 0.1;
  double max_leg_width = 0.6;  // m, wider clusters are not scored (walls, furniture)
  // Path of a model file; empty: the model built into the binary from
  // resources/models/leg_classifier.yml.gz.
  std::string model_path;

  // Keys under people.clustering and people.detector.
  static LegDetectorOptions fromConfig(const Config& config);
};

// The classifier of resources/models/leg_classifier.yml.gz compiled into the
// binary; or the file at `path` when it is not empty.
Result<LegClassifier> loadLegClassifier(const std::string& path = "");

// Not thread-safe (buffers); one instance per laser path.
class LegDetector {
 public:
  LegDetector(const LegDetectorOptions& options, LegClassifier classifier);
  // Loads the classifier named by options.model_path (or the built-in one).
  static Result<LegDetector> create(const LegDetectorOptions& options);

  // Legs of `scan`, ordered by cluster. Every cluster's score is kept in
  // scores() (0 for clusters not scored). `weak_legs`, when given, receives
  // the clusters scored in [maintain_probability, min_probability).
  void detect(const msg::LaserScan& scan, std::vector<LegDetection>* legs,
              std::vector<LegDetection>* weak_legs = nullptr);

  const std::vector<LaserCluster>& clusters() const { return clusters_; }
  const std::vector<double>& scores() const { return scores_; }
  const LegDetectorOptions& options() const { return options_; }
  const LegClassifier& classifier() const { return classifier_; }

 private:
  LegDetectorOptions options_;
  LegClassifier classifier_;
  ScanClusterer clusterer_;
  std::vector<LaserCluster> clusters_;
  std::vector<LegFeatures> features_;
  std::vector<int> feature_cluster_;
  std::vector<double> feature_scores_;
  std::vector<double> scores_;
};

}  // namespace attendant::perception
