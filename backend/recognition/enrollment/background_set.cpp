#include "backend/recognition/enrollment/background_set.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "backend/core/data_paths.h"
#include "backend/recognition/body/utkinect_reader.h"

namespace attendant::recognition {

Result<std::vector<int>> parseSubjectList(const std::string& text, const std::string& field) {
  std::vector<int> out;
  std::stringstream stream(text);
  std::string item;
  const auto bad = [&](const std::string& why) {
    return invalidArgument(field + ": '" + text + "' " + why +
                           " (allowed: numbers and ranges separated by commas, e.g. 31-40,2)");
  };
  while (std::getline(stream, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    int first = 0;
    int last = 0;
    char dash = 0;
    char extra = 0;
    const int n = std::sscanf(item.c_str(), "%d%c%d%c", &first, &dash, &last, &extra);
    if (n == 1) {
      last = first;
    } else if (!(n == 3 && dash == '-')) {
      return bad("has a malformed item '" + item + "'");
    }
    if (first < 1 || last < first) return bad("has an empty or negative range '" + item + "'");
    for (int s = first; s <= last; ++s) out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty()) return bad("names no subject");
  return out;
}

Result<BackgroundFaces> loadBackgroundFaces(const std::string& data_dir,
                                            const std::vector<int>& subjects,
                                            const FaceRecognizerOptions& options,
                                            FaceDetector& detector) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(data_dir) / "faces" / "orl";
  if (data_dir.empty() || !fs::is_directory(root)) {
    return notFound("background faces: folder '" + root.string() + "' not found");
  }
  BackgroundFaces out;
  for (int subject : subjects) {
    for (int k = 1; k <= 10; ++k) {
      const fs::path file = root / ("s" + std::to_string(subject)) / (std::to_string(k) + ".pgm");
      const cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
      if (image.empty()) continue;
      const std::vector<cv::Rect> found = detector.detectFullFrame(image);
      const cv::Rect face = found.empty() ? cv::Rect() : found.front();
      cv::Mat prepared = options.prepare(image, face);
      if (prepared.empty()) continue;
      out.faces.push_back(std::move(prepared));
      out.labels.push_back(subject);
      out.image_numbers.push_back(k);
    }
  }
  if (out.faces.empty())
    return notFound("background faces: no image under '" + root.string() + "'");
  return out;
}

Result<BackgroundBodies> loadBackgroundBodies(const std::string& data_dir,
                                              const std::vector<int>& subjects,
                                              const std::vector<int>& takes) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(data_dir) / "skeletons" / "utkinect";
  if (data_dir.empty() || !fs::is_directory(root)) {
    return notFound("background bodies: folder '" + root.string() + "' not found");
  }
  BackgroundBodies out;
  for (int subject : subjects) {
    for (int take : takes) {
      char name[64];
      std::snprintf(name, sizeof(name), "joints_s%02d_e%02d.txt", subject, take);
      const fs::path file = root / name;
      if (!fs::exists(file)) continue;
      auto read = readUtKinectTake(file.string());
      if (!read.isOk()) return read.status();
      out.takes.push_back({subject, take, std::move(read.value().frames)});
    }
  }
  if (out.takes.empty())
    return notFound("background bodies: no take under '" + root.string() + "'");
  return out;
}

Result<BackgroundSet> loadConfiguredBackground(const Config& config,
                                               const FaceRecognizerOptions& options,
                                               FaceDetector& detector) {
  auto face_subjects = parseSubjectList(config.getString("enrollment.face_background"),
                                        "enrollment.face_background");
  if (!face_subjects.isOk()) return face_subjects.status();
  auto body_subjects = parseSubjectList(config.getString("enrollment.body_background"),
                                        "enrollment.body_background");
  if (!body_subjects.isOk()) return body_subjects.status();
  const std::string data_dir = sharedDataDirectory();
  auto faces = loadBackgroundFaces(data_dir, face_subjects.value(), options, detector);
  if (!faces.isOk()) return faces.status();
  auto bodies = loadBackgroundBodies(data_dir, body_subjects.value(), {1, 2});
  if (!bodies.isOk()) return bodies.status();
  return BackgroundSet{std::move(faces.value()), std::move(bodies.value())};
}

}  // namespace attendant::recognition
