// What an enrollment keeps of one user: the captured biometric samples, in
// the form the modalities train on. Plain data.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/dress/dress_colour_features.h"

namespace attendant::recognition {

struct EnrollmentSamples {
  std::string name;
  bool consent = false;                  // the person agreed to biometric storage
  std::int64_t created_ns = 0;           // when enrolled, ns (the backend clock)
  std::vector<cv::Mat> faces;            // prepared face patches (CV_8UC1, crop size)
  std::vector<msg::Skeleton> skeletons;  // accepted skeleton frames, in time order
  DressSignature dress;                  // Z(0): per-joint mean of the captured signatures
};

// Validation of a trained user model on held-out data, per modality:
// genuine = held-out samples of the user, impostor = held-out background.
// The scores are kept only by a fresh training (a stored model's report
// has the counts and rates alone).
struct ModalityValidation {
  int genuine = 0;
  int impostor = 0;
  double far = 0.0;  // FP / (FP + TN)
  double frr = 0.0;  // FN / (FN + TP)
  // The scores the rates were counted from, in scoring order, and the
  // threshold they were decided at. Face: normalised distance, accepted at
  // or below; body: similarity, accepted at or above. Both in [0, 1].
  std::vector<double> genuine_scores;
  std::vector<double> impostor_scores;
  double threshold = 0.0;
  bool accept_below = false;
};

struct EnrollmentReport {
  std::string name;
  int face_samples = 0;
  int skeleton_samples = 0;
  int dress_joints = 0;  // joints valid in Z(0)
  int frames_seen = 0;
  int frames_rejected = 0;  // failed every quality check
  ModalityValidation face;
  ModalityValidation body;  // upper-body windows
  double train_ms = 0.0;
};

}  // namespace attendant::recognition
