#include "backend/recognition/face/face_recognizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/face.hpp>

#include "backend/recognition/body/model_codec.h"
#include "backend/recognition/face/face_preprocessor.h"

namespace attendant::recognition {

FaceRecognizerOptions FaceRecognizerOptions::fromConfig(const Config& config) {
  FaceRecognizerOptions o;
  o.crop_width = static_cast<int>(config.getInt("recognition.face.crop_width"));
  o.crop_height = static_cast<int>(config.getInt("recognition.face.crop_height"));
  o.blur_sigma = config.getDouble("recognition.face.blur_sigma");
  o.accept_distance = config.getDouble("recognition.face.accept_distance");
  o.raw_distance_threshold = config.getDouble("recognition.face.raw_distance_threshold");
  return o;
}

cv::Mat FaceRecognizerOptions::prepare(const cv::Mat& image, const cv::Rect& face) const {
  return prepareFace(image, face, cropSize(), blur_sigma);
}

FaceRecognizer::FaceRecognizer(FaceRecognizerOptions options) : options_(options) {}
FaceRecognizer::~FaceRecognizer() = default;
FaceRecognizer::FaceRecognizer(FaceRecognizer&&) noexcept = default;
FaceRecognizer& FaceRecognizer::operator=(FaceRecognizer&&) noexcept = default;

Status FaceRecognizer::train(const std::vector<cv::Mat>& faces, const std::vector<int>& labels) {
  if (faces.size() != labels.size() || faces.empty()) {
    return invalidArgument("face training needs one label per face and at least one face");
  }
  const cv::Size size = options_.cropSize();
  std::vector<cv::Mat> images;
  std::vector<int> image_labels;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (faces[i].size() != size || faces[i].type() != CV_8UC1) {
      return invalidArgument("training face " + std::to_string(i) + " is not a prepared " +
                             std::to_string(size.width) + "x" + std::to_string(size.height) +
                             " grey face");
    }
    images.push_back(faces[i]);
    image_labels.push_back(labels[i]);
  }
  std::vector<int> distinct(labels);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 2) {
    return invalidArgument("Fisherfaces needs faces of at least two people");
  }
  auto model = cv::face::FisherFaceRecognizer::create();
  try {
    model->train(images, image_labels);
  } catch (const cv::Exception& e) {
    return internalError(std::string("Fisherfaces training failed: ") + e.what());
  }
  model_ = model;
  labels_ = std::move(distinct);
  return Status::ok();
}

Result<FaceScore> FaceRecognizer::score(const cv::Mat& prepared_face, int target_label) const {
  if (!model_) return failedPrecondition("face recogniser is not trained");
  if (!std::binary_search(labels_.begin(), labels_.end(), target_label)) {
    return notFound("face label " + std::to_string(target_label) + " was not enrolled");
  }
  if (prepared_face.size() != options_.cropSize() || prepared_face.type() != CV_8UC1) {
    return invalidArgument("query face is not a prepared grey face of the trained size");
  }
  auto collector = cv::face::StandardCollector::create(std::numeric_limits<double>::max());
  model_->predict(prepared_face, collector);
  const double inf = std::numeric_limits<double>::infinity();
  FaceScore s;
  s.distance = inf;
  s.other_distance = inf;
  double nearest = inf;
  for (const std::pair<int, double>& r : collector->getResults(false)) {
    if (r.first == target_label) {
      s.distance = std::min(s.distance, r.second);
    } else {
      s.other_distance = std::min(s.other_distance, r.second);
    }
    if (r.second < nearest) {
      nearest = r.second;
      s.nearest_label = r.first;
    }
  }
  const double sum = s.distance + s.other_distance;
  s.normalised = sum > 0.0 ? s.distance / sum : 0.5;
  s.accepted = s.normalised <= options_.accept_distance;
  s.thesis_accepted =
      s.nearest_label == target_label && s.distance < options_.raw_distance_threshold;
  return s;
}

namespace {

constexpr std::uint32_t kFaceEncoding = 1;
constexpr std::size_t kMaxValues = std::size_t{1} << 26;  // 512 MB of doubles

void writeMatrix(ModelWriter& out, const cv::Mat& m) {
  const cv::Mat d = m.isContinuous() ? m : m.clone();
  out.i32(d.rows);
  out.i32(d.cols);
  out.doubles(std::vector<double>(d.begin<double>(), d.end<double>()));
}

bool readMatrix(ModelReader& in, cv::Mat* m) {
  std::int32_t rows = 0;
  std::int32_t cols = 0;
  std::vector<double> values;
  if (!in.i32(&rows) || !in.i32(&cols) || !in.doubles(&values, kMaxValues)) return false;
  if (rows < 1 || cols < 1 || values.size() != static_cast<std::size_t>(rows) * cols) return false;
  *m = cv::Mat(rows, cols, CV_64F);
  std::copy(values.begin(), values.end(), m->begin<double>());
  return true;
}

}  // namespace

void FaceRecognizer::write(ModelWriter& out) const {
  out.u32(kFaceEncoding);
  out.f64(model_->getThreshold());
  out.i32(model_->getNumComponents());
  writeMatrix(out, model_->getMean());
  writeMatrix(out, model_->getEigenValues());
  writeMatrix(out, model_->getEigenVectors());
  const std::vector<cv::Mat> projections = model_->getProjections();
  out.u64(projections.size());
  for (const cv::Mat& p : projections) writeMatrix(out, p);
  const cv::Mat labels = model_->getLabels();
  for (auto it = labels.begin<int>(); it != labels.end<int>(); ++it) out.i32(*it);
}

Status FaceRecognizer::read(ModelReader& in) {
  const auto corrupt = [](const std::string& why) {
    return dataLoss("stored Fisherfaces model is corrupt (" + why + ")");
  };
  std::uint32_t encoding = 0;
  if (!in.u32(&encoding) || encoding != kFaceEncoding) return corrupt("encoding");
  double threshold = 0.0;
  std::int32_t components = 0;
  cv::Mat mean;
  cv::Mat eigenvalues;
  cv::Mat eigenvectors;
  if (!in.f64(&threshold) || !in.i32(&components) || !readMatrix(in, &mean) ||
      !readMatrix(in, &eigenvalues) || !readMatrix(in, &eigenvectors)) {
    return corrupt("matrices");
  }
  const int pixels = options_.crop_width * options_.crop_height;
  if (mean.rows != 1 || mean.cols != pixels) {
    return corrupt("mean is not a " + std::to_string(options_.crop_width) + "x" +
                   std::to_string(options_.crop_height) + " face");
  }
  const int k = eigenvectors.cols;
  if (eigenvectors.rows != pixels || eigenvalues.rows != 1 || eigenvalues.cols != k ||
      components < 0 || components > k || std::isnan(threshold)) {
    return corrupt("eigenvectors do not match the face size");
  }
  std::uint64_t count = 0;
  if (!in.u64(&count) || count < 2 || count > kMaxValues / static_cast<std::uint64_t>(k)) {
    return corrupt("projection count");
  }
  std::vector<cv::Mat> projections(static_cast<std::size_t>(count));
  for (cv::Mat& p : projections) {
    if (!readMatrix(in, &p) || p.rows != 1 || p.cols != k) {
      return corrupt("a projection has the wrong size");
    }
  }
  cv::Mat labels(1, static_cast<int>(count), CV_32S);
  for (auto it = labels.begin<int>(); it != labels.end<int>(); ++it) {
    if (!in.i32(&*it)) return corrupt("labels");
  }
  std::vector<int> distinct(labels.begin<int>(), labels.end<int>());
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 2) return corrupt("fewer than two people");

  // BasicFaceRecognizer::read takes a FileNode only: written here by
  // OpenCV from the checked values, with the keys its write() uses; base64
  // keeps the doubles exact.
  auto model = cv::face::FisherFaceRecognizer::create();
  try {
    cv::FileStorage out(".yml",
                        cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64);
    out << "threshold" << threshold << "num_components" << components << "mean" << mean
        << "eigenvalues" << eigenvalues << "eigenvectors" << eigenvectors;
    out << "projections"
        << "[";
    for (const cv::Mat& p : projections) out << p;
    out << "]";
    out << "labels" << labels << "labelsInfo"
        << "["
        << "]";
    cv::FileStorage fs(out.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    model->read(fs.root());
  } catch (const cv::Exception& e) {
    return corrupt(e.what());
  }
  if (model->getProjections().size() != projections.size() ||
      model->getEigenVectors().size() != eigenvectors.size()) {
    return corrupt("OpenCV did not read it back");
  }
  model_ = model;
  labels_ = std::move(distinct);
  return Status::ok();
}

}  // namespace attendant::recognition
