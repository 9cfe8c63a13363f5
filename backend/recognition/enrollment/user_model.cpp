#include "backend/recognition/enrollment/user_model.h"

#include <algorithm>
#include <chrono>

#include "backend/recognition/body/model_codec.h"
#include "backend/recognition/body/skeleton_quality.h"

namespace attendant::recognition {
namespace {

constexpr int kHoldOutEvery = 4;  // every 4th block of user samples is validation data
constexpr std::uint32_t kBlobMagic = 0x4d555441;  // "ATUM" read little-endian

void writeValidation(ModelWriter& out, const ModalityValidation& v) {
  out.i32(v.genuine);
  out.i32(v.impostor);
  out.f64(v.far);
  out.f64(v.frr);
}

bool readValidation(ModelReader& in, ModalityValidation* v) {
  return in.i32(&v->genuine) && in.i32(&v->impostor) && in.finite(&v->far) && in.finite(&v->frr);
}

std::vector<const msg::Skeleton*> pointers(const std::vector<msg::Skeleton>& frames, int first,
                                           int count) {
  std::vector<const msg::Skeleton*> out;
  for (int k = first; k < first + count && k < static_cast<int>(frames.size()); ++k) {
    out.push_back(&frames[k]);
  }
  return out;
}

void rates(ModalityValidation* v, int false_accepts, int false_rejects) {
  v->far = v->impostor > 0 ? static_cast<double>(false_accepts) / v->impostor : 0.0;
  v->frr = v->genuine > 0 ? static_cast<double>(false_rejects) / v->genuine : 0.0;
}

}  // namespace

UserModelOptions UserModelOptions::fromConfig(const Config& config) {
  UserModelOptions options;
  options.face = FaceRecognizerOptions::fromConfig(config);
  options.body = BodyRecognizerOptions::fromConfig(config);
  options.dress = DressColourOptions::fromConfig(config);
  options.upper_body.svm = options.body.improved_svm;
  options.upper_body.window = options.body.window;
  options.upper_body.training_stride = options.body.training_stride;
  options.upper_body.max_asymmetry = options.body.quality.max_asymmetry;
  return options;
}

UserModel::UserModel(UserModelOptions options)
    : options_(options), face_(options.face), body_(options.body), upper_(options.upper_body) {}

Result<std::unique_ptr<UserModel>> UserModel::train(const EnrollmentSamples& samples,
                                                    const BackgroundFaces& faces,
                                                    const BackgroundBodies& bodies,
                                                    const UserModelOptions& options, Rng& rng,
                                                    EnrollmentReport* report) {
  const auto started = std::chrono::steady_clock::now();
  std::unique_ptr<UserModel> model(new UserModel(options));
  model->name_ = samples.name;
  model->dress_ = samples.dress;
  EnrollmentReport local;
  EnrollmentReport& out = report != nullptr ? *report : local;
  out.name = samples.name;
  out.face_samples = static_cast<int>(samples.faces.size());
  out.skeleton_samples = static_cast<int>(samples.skeletons.size());
  out.dress_joints = static_cast<int>(samples.dress.valid.count());

  // Faces: user crops (label 0) minus the held-out ones, background 1-8.
  std::vector<cv::Mat> train_faces;
  std::vector<int> train_labels;
  std::vector<cv::Mat> genuine_faces;
  for (std::size_t i = 0; i < samples.faces.size(); ++i) {
    if (samples.faces.size() >= 8 && i % kHoldOutEvery == kHoldOutEvery - 1) {
      genuine_faces.push_back(samples.faces[i]);
    } else {
      train_faces.push_back(samples.faces[i]);
      train_labels.push_back(kUserFaceLabel);
    }
  }
  std::vector<cv::Mat> impostor_faces;
  const bool have_user_faces = !train_faces.empty();
  for (std::size_t i = 0; i < faces.faces.size(); ++i) {
    if (faces.image_numbers[i] >= 9) {
      impostor_faces.push_back(faces.faces[i]);
    } else {
      train_faces.push_back(faces.faces[i]);
      train_labels.push_back(faces.labels[i]);
    }
  }
  if (have_user_faces) {
    if (Status s = model->face_.train(train_faces, train_labels); !s.isOk()) return s;
    int false_rejects = 0;
    int false_accepts = 0;
    out.face.threshold = options.face.accept_distance;
    out.face.accept_below = true;
    for (const cv::Mat& f : genuine_faces) {
      auto score = model->face_.score(f, kUserFaceLabel);
      if (!score.isOk()) continue;
      out.face.genuine_scores.push_back(score.value().normalised);
      if (!score.value().accepted) ++false_rejects;
    }
    for (const cv::Mat& f : impostor_faces) {
      auto score = model->face_.score(f, kUserFaceLabel);
      if (!score.isOk()) continue;
      out.face.impostor_scores.push_back(score.value().normalised);
      if (score.value().accepted) ++false_accepts;
    }
    out.face.genuine = static_cast<int>(genuine_faces.size());
    out.face.impostor = static_cast<int>(impostor_faces.size());
    rates(&out.face, false_accepts, false_rejects);
  }

  // Bodies: the user's frames cut into windows; every 4th window held out.
  const int window = std::max(1, options.upper_body.window);
  std::vector<msg::Skeleton> user_train;
  std::vector<std::vector<msg::Skeleton>> user_held_out;
  const int n = static_cast<int>(samples.skeletons.size());
  for (int b = 0; b * window < n; ++b) {
    std::vector<msg::Skeleton> block(samples.skeletons.begin() + b * window,
                                     samples.skeletons.begin() + std::min(n, (b + 1) * window));
    if (b % kHoldOutEvery == kHoldOutEvery - 1) {
      user_held_out.push_back(std::move(block));
    } else {
      user_train.insert(user_train.end(), block.begin(), block.end());
    }
  }
  std::vector<BodyTrainingSequence> sequences;
  sequences.push_back({user_train, true});
  std::vector<const BackgroundBodies::Take*> validation_takes;
  for (const auto& take : bodies.takes) {
    if (take.take == 1) {
      sequences.push_back({take.frames, false});
    } else {
      validation_takes.push_back(&take);
    }
  }
  if (Status s = model->upper_.train(sequences, rng); !s.isOk()) return s;
  // The full-body method only when the capture saw the legs often enough.
  if (model->body_.buildTrainingSet({sequences.front()}, 2).x.size() >= 3) {
    Rng body_rng = rng.fork("full_body");
    if (Status s = model->body_.train(sequences, body_rng); !s.isOk()) return s;
  }
  int false_rejects = 0;
  int false_accepts = 0;
  out.body.threshold = options.body.accept_similarity;
  out.body.accept_below = false;
  for (const auto& block : user_held_out) {
    auto score = model->upper_.scoreWindow(pointers(block, 0, window));
    if (!score) continue;
    ++out.body.genuine;
    out.body.genuine_scores.push_back(*score);
    if (*score < options.body.accept_similarity) ++false_rejects;
  }
  for (const auto* take : validation_takes) {
    for (int first = 0; first + window <= static_cast<int>(take->frames.size()); first += window) {
      auto score = model->upper_.scoreWindow(pointers(take->frames, first, window));
      if (!score) continue;
      ++out.body.impostor;
      out.body.impostor_scores.push_back(*score);
      if (*score >= options.body.accept_similarity) ++false_accepts;
    }
  }
  rates(&out.body, false_accepts, false_rejects);
  out.train_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return model;
}

std::optional<FaceScore> UserModel::scoreFace(const cv::Mat& prepared_face) const {
  if (!face_.trained() || prepared_face.empty()) return std::nullopt;
  auto score = face_.score(prepared_face, kUserFaceLabel);
  if (!score.isOk()) return std::nullopt;
  return score.value();
}

std::optional<BodyScore> UserModel::scoreBody(const std::vector<const msg::Skeleton*>& window,
                                              int min_usable) const {
  const auto usableFrames = [&](const auto& usable) {
    return static_cast<int>(std::count_if(
        window.begin(), window.end(), [&](const msg::Skeleton* frame) { return usable(*frame); }));
  };
  if (body_.trained()) {
    // The baseline method scores every frame; the improved one checks them.
    int usable = static_cast<int>(window.size());
    if (body_.options().method == BodyMethod::kImproved) {
      const SkeletonQualityOptions& quality = body_.options().quality;
      usable = usableFrames([&](const msg::Skeleton& f) { return isUsableFrame(f, quality); });
    }
    if (usable >= min_usable) {
      if (auto full = body_.scoreWindow(window)) return BodyScore{*full, true};
    }
  }
  if (usableFrames([&](const msg::Skeleton& f) { return upper_.usable(f); }) >= min_usable) {
    if (auto upper = upper_.scoreWindow(window)) return BodyScore{*upper, false};
  }
  return std::nullopt;
}

std::optional<double> UserModel::scoreDress(const DressSignature& signature) const {
  if (dress_.valid.none()) return std::nullopt;
  return dressSimilarity(signature, dress_);
}

std::string UserModel::serialize(const EnrollmentReport& report) const {
  ModelWriter payload;
  payload.i32(report.face_samples);
  payload.i32(report.skeleton_samples);
  payload.i32(report.dress_joints);
  payload.i32(report.frames_seen);
  payload.i32(report.frames_rejected);
  writeValidation(payload, report.face);
  writeValidation(payload, report.body);
  payload.f64(report.train_ms);
  payload.u8(face_.trained() ? 1 : 0);
  if (face_.trained()) face_.write(payload);
  upper_.write(payload);
  payload.u8(body_.trained() ? 1 : 0);
  if (body_.trained()) body_.write(payload);

  ModelWriter out;
  out.u32(kBlobMagic);
  out.u32(kUserModelFormatVersion);
  out.u64(payload.data().size());
  out.u64(fnv1a64(payload.data()));
  std::string blob = out.release();
  blob += payload.data();
  return blob;
}

Result<std::unique_ptr<UserModel>> UserModel::deserialize(const std::string& blob,
                                                          const EnrollmentSamples& samples,
                                                          const UserModelOptions& options,
                                                          EnrollmentReport* report) {
  const auto corrupt = [](const std::string& why) {
    return dataLoss("stored user model is corrupt (" + why + ")");
  };
  ModelReader header(blob);
  std::uint32_t magic = 0;
  std::uint32_t version = 0;
  std::uint64_t length = 0;
  std::uint64_t checksum = 0;
  if (!header.u32(&magic) || !header.u32(&version) || !header.u64(&length) ||
      !header.u64(&checksum)) {
    return corrupt("shorter than its header");
  }
  if (magic != kBlobMagic) return corrupt("not a user-model blob");
  if (version != static_cast<std::uint32_t>(kUserModelFormatVersion)) {
    return dataLoss("stored user model has format version " + std::to_string(version) +
                    ", this build reads " + std::to_string(kUserModelFormatVersion));
  }
  constexpr std::size_t kHeaderBytes = 24;
  if (blob.size() - kHeaderBytes != length) {
    return corrupt("payload of " + std::to_string(blob.size() - kHeaderBytes) +
                   " bytes, header says " + std::to_string(length));
  }
  const std::string_view payload(blob.data() + kHeaderBytes, blob.size() - kHeaderBytes);
  if (fnv1a64(payload) != checksum) return corrupt("checksum mismatch");

  std::unique_ptr<UserModel> model(new UserModel(options));
  model->name_ = samples.name;
  model->dress_ = samples.dress;
  ModelReader in(payload);
  EnrollmentReport r;
  r.name = samples.name;
  if (!in.i32(&r.face_samples) || !in.i32(&r.skeleton_samples) || !in.i32(&r.dress_joints) ||
      !in.i32(&r.frames_seen) || !in.i32(&r.frames_rejected) || !readValidation(in, &r.face) ||
      !readValidation(in, &r.body) || !in.finite(&r.train_ms)) {
    return corrupt("report");
  }
  std::uint8_t has_face = 0;
  if (!in.u8(&has_face) || has_face > 1) return corrupt("face flag");
  if (has_face == 1) {
    if (Status s = model->face_.read(in); !s.isOk()) return s;
  }
  if (Status s = model->upper_.read(in); !s.isOk()) return s;
  std::uint8_t has_body = 0;
  if (!in.u8(&has_body) || has_body > 1) return corrupt("full-body flag");
  if (has_body == 1) {
    if (Status s = model->body_.read(in); !s.isOk()) return s;
  }
  if (!in.atEnd()) return corrupt("trailing bytes");
  if (report != nullptr) *report = r;
  return model;
}

}  // namespace attendant::recognition
