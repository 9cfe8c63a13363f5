// The people a user model is trained against: real faces (ORL subjects) and
// real skeleton takes (UTKinect subjects) from ../shared/data, chosen by a
// subject list in config. The list must not contain the enrolled person
// (in the simulator: the ORL face and UTKinect body the user is made of),
// or the user would be trained as somebody else.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "backend/core/config/config.h"
#include "backend/core/status.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/face/face_detector.h"
#include "backend/recognition/face/face_recognizer.h"

namespace attendant::recognition {

// "31-40", "2,4,6-8": subject numbers, ascending, unique. invalidArgument
// naming `field` for anything else.
Result<std::vector<int>> parseSubjectList(const std::string& text, const std::string& field);

struct BackgroundFaces {
  std::vector<cv::Mat> faces;      // prepared patches
  std::vector<int> labels;         // ORL subject number
  std::vector<int> image_numbers;  // K of K.pgm
};

struct BackgroundBodies {
  // One entry per take: subject, take (1 = e01) and frames.
  struct Take {
    int subject = 0;
    int take = 1;
    std::vector<msg::Skeleton> frames;
  };
  std::vector<Take> takes;
};

// ORL images faces/orl/sN/K.pgm: the face found by the detector in the
// image (the same cascade crops the rendered faces, so both are cut alike),
// the whole image when it finds none. notFound when the folder is missing.
Result<BackgroundFaces> loadBackgroundFaces(const std::string& data_dir,
                                            const std::vector<int>& subjects,
                                            const FaceRecognizerOptions& options,
                                            FaceDetector& detector);

// UTKinect takes skeletons/utkinect/joints_sNN_eMM.txt for each subject and
// each of `takes`.
Result<BackgroundBodies> loadBackgroundBodies(const std::string& data_dir,
                                              const std::vector<int>& subjects,
                                              const std::vector<int>& takes);

struct BackgroundSet {
  BackgroundFaces faces;
  BackgroundBodies bodies;
};

// The configured background people (enrollment.face_background, the ORL
// subjects; enrollment.body_background, takes e01 and e02 of the UTKinect
// subjects) from sharedDataDirectory(). invalidArgument for a malformed
// subject list, notFound when the data is absent.
Result<BackgroundSet> loadConfiguredBackground(const Config& config,
                                               const FaceRecognizerOptions& options,
                                               FaceDetector& detector);

}  // namespace attendant::recognition
