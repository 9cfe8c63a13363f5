#include "backend/perception/escort/face_particle_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace attendant::perception {

FaceParticleFilterOptions FaceParticleFilterOptions::fromConfig(const Config& c) {
  FaceParticleFilterOptions o;
  o.particles = static_cast<int>(c.getInt("escort.face_particles"));
  o.alpha = c.getDouble("escort.face_alpha");
  o.alpha_color = c.getDouble("escort.face_alpha_color");
  o.motion = c.getDouble("escort.face_motion");
  o.x_min = c.getDouble("escort.face_x_min");
  o.x_max = c.getDouble("escort.face_x_max");
  o.y_min = c.getDouble("escort.face_y_min");
  o.y_max = c.getDouble("escort.face_y_max");
  o.z_min = c.getDouble("escort.face_z_min");
  o.z_max = c.getDouble("escort.face_z_max");
  o.patch_size = c.getDouble("escort.face_patch_size");
  o.depth_tolerance = c.getDouble("escort.face_depth_tolerance");
  o.respawn_fraction = c.getDouble("escort.face_respawn_fraction");
  o.found_weight_sum = c.getDouble("escort.face_found_weight_sum");
  o.skin.hue_deg = c.getDouble("escort.face_skin_hue_deg");
  o.skin.hue_sigma_deg = c.getDouble("escort.face_skin_hue_sigma_deg");
  o.skin.saturation = c.getDouble("escort.face_skin_saturation");
  o.skin.saturation_sigma = c.getDouble("escort.face_skin_saturation_sigma");
  o.skin.value = c.getDouble("escort.face_skin_value");
  o.skin.value_sigma = c.getDouble("escort.face_skin_value_sigma");
  return o;
}

FaceParticleFilter::FaceParticleFilter(const FaceParticleFilterOptions& options, Rng rng)
    : options_(options), rng_(std::move(rng)), reference_(skinHistogram(options.skin)) {
  reset();
}

HsvHistogram FaceParticleFilter::skinHistogram(const SkinColorModel& model) {
  // Each bin gets the Gaussian's mass over it; a circular channel (hue) also
  // collects the mass that wraps around.
  const auto fill = [](double centre, double sigma, double range, bool circular,
                       std::array<float, kFaceHistogramBins>* bins) {
    const double scale = std::sqrt(2.0) * std::max(sigma, 1e-6 * range);
    const double width = range / kFaceHistogramBins;
    const auto cdf = [&](double x) { return 0.5 * std::erf((x - centre) / scale); };
    for (int b = 0; b < kFaceHistogramBins; ++b) {
      double mass = 0.0;
      for (int wrap = circular ? -1 : 0; wrap <= (circular ? 1 : 0); ++wrap) {
        const double lo = b * width + wrap * range;
        mass += cdf(lo + width) - cdf(lo);
      }
      (*bins)[b] = static_cast<float>(mass);
    }
  };
  HsvHistogram h;
  fill(model.hue_deg, model.hue_sigma_deg, 360.0, true, &h.channels[0]);
  fill(model.saturation, model.saturation_sigma, 1.0, false, &h.channels[1]);
  fill(model.value, model.value_sigma, 1.0, false, &h.channels[2]);
  for (auto& channel : h.channels) {
    float sum = 0.0f;
    for (float v : channel) sum += v;
    if (sum <= 0.0f) {
      channel.fill(1.0f / kFaceHistogramBins);
      continue;
    }
    for (float& v : channel) v /= sum;
  }
  return h;
}

namespace {

void addPixel(const cv::Vec3b& hsv, HsvHistogram* h) {
  h->channels[0][std::min(kFaceHistogramBins - 1, hsv[0] * kFaceHistogramBins / 180)] += 1.0f;
  h->channels[1][hsv[1] * kFaceHistogramBins / 256] += 1.0f;
  h->channels[2][hsv[2] * kFaceHistogramBins / 256] += 1.0f;
}

void normalise(HsvHistogram* h) {
  for (auto& channel : h->channels) {
    float sum = 0.0f;
    for (float v : channel) sum += v;
    if (sum <= 0.0f) continue;
    for (float& v : channel) v /= sum;
  }
}

}  // namespace

HsvHistogram FaceParticleFilter::histogramOf(const cv::Mat& rgb, const cv::Rect& rect) {
  cv::Mat hsv;
  cv::cvtColor(rgb(rect), hsv, cv::COLOR_RGB2HSV);
  HsvHistogram h;
  for (int v = 0; v < hsv.rows; ++v) {
    for (int u = 0; u < hsv.cols; ++u) addPixel(hsv.at<cv::Vec3b>(v, u), &h);
  }
  normalise(&h);
  return h;
}

double FaceParticleFilter::bhattacharyya(const std::array<float, kFaceHistogramBins>& a,
                                         const std::array<float, kFaceHistogramBins>& b) {
  double coefficient = 0.0;
  for (int i = 0; i < kFaceHistogramBins; ++i) coefficient += std::sqrt(double(a[i]) * b[i]);
  return std::sqrt(std::max(0.0, 1.0 - coefficient));
}

Eigen::Vector3f FaceParticleFilter::drawInBox() {
  return {static_cast<float>(rng_.uniform(options_.x_min, options_.x_max)),
          static_cast<float>(rng_.uniform(options_.y_min, options_.y_max)),
          static_cast<float>(rng_.uniform(options_.z_min, options_.z_max))};
}

bool FaceParticleFilter::inBox(const Eigen::Vector3f& p) const {
  return p.x() > options_.x_min && p.x() < options_.x_max && p.y() > options_.y_min &&
         p.y() < options_.y_max && p.z() > options_.z_min && p.z() < options_.z_max;
}

void FaceParticleFilter::reset() {
  particles_.resize(static_cast<std::size_t>(std::max(1, options_.particles)));
  for (Eigen::Vector3f& p : particles_) p = drawInBox();
  estimate_ = {};
}

double FaceParticleFilter::colorLikelihood(const Eigen::Vector3f& p, const RgbdImages& images,
                                           const RgbdGeometry& geometry) const {
  Eigen::Vector2f px;
  if (!geometry.project(p, &px)) return 0.0;
  const float depth = geometry.toOptical(p).z();
  const int pu = static_cast<int>(px.x()), pv = static_cast<int>(px.y());
  if (pu < 0 || pv < 0 || pu >= images.depth_mm.cols || pv >= images.depth_mm.rows) return 0.0;
  const std::uint16_t measured_mm = images.depth_mm.at<std::uint16_t>(pv, pu);
  if (measured_mm > 0 && std::abs(1e-3 * measured_mm - depth) > options_.depth_tolerance) {
    return 0.0;
  }
  const int half =
      std::max(2, static_cast<int>(0.5 * options_.patch_size * geometry.intrinsics().fx / depth));
  const cv::Rect patch = cv::Rect(static_cast<int>(px.x()) - half, static_cast<int>(px.y()) - half,
                                  2 * half + 1, 2 * half + 1) &
                         hsv_rect_;
  if (patch.area() < 4) return 0.0;
  HsvHistogram h;
  // Every second pixel: the histogram of a smooth region changes little.
  for (int v = patch.y; v < patch.y + patch.height; v += 2) {
    const auto* row = hsv_.ptr<cv::Vec3b>(v - hsv_rect_.y);
    for (int u = patch.x; u < patch.x + patch.width; u += 2) addPixel(row[u - hsv_rect_.x], &h);
  }
  normalise(&h);
  double sum_b2 = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double b = bhattacharyya(h.channels[c], reference_.channels[c]);
    sum_b2 += b * b;
  }
  return std::exp(-options_.alpha_color * sum_b2);
}

FaceEstimate FaceParticleFilter::update(const RgbdImages& images, const RgbdGeometry& geometry) {
  hsv_rect_ = geometry.projectBox(
      Eigen::Vector3f(options_.x_min, options_.y_min, options_.z_min).cast<float>(),
      Eigen::Vector3f(options_.x_max, options_.y_max, options_.z_max).cast<float>(), 40);
  FaceEstimate out;
  if (hsv_rect_.area() <= 0) {
    estimate_ = out;
    return out;
  }
  cv::cvtColor(images.rgb(hsv_rect_), hsv_, cv::COLOR_RGB2HSV);
  const std::size_t n = particles_.size();
  const auto respawn = static_cast<std::size_t>(options_.respawn_fraction * static_cast<double>(n));
  weights_.resize(n);
  double total = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f& p = particles_[i];
    double step = 0.0;
    if (i < respawn) {
      // Fresh particles let a face that just appeared be found; their step is
      // taken as the typical motion.
      p = drawInBox();
      step = options_.motion;
    } else {
      const Eigen::Vector3f move(static_cast<float>(rng_.normal(0.0, options_.motion)),
                                 static_cast<float>(rng_.normal(0.0, options_.motion)),
                                 static_cast<float>(rng_.normal(0.0, options_.motion)));
      p += move;
      step = move.norm();
    }
    const double p_pos = inBox(p) ? std::exp(-options_.alpha * step) : 0.0;
    const double w = p_pos > 0.0 ? p_pos * colorLikelihood(p, images, geometry) : 0.0;
    weights_[i] = w;
    total += w;
    mean += w * p.cast<double>();
  }
  out.weight_sum = total;
  out.found = total >= options_.found_weight_sum;
  if (total > 0.0) out.position = (mean / total).cast<float>();
  estimate_ = out;
  if (total <= 0.0) {
    reset();
    estimate_ = out;
    return out;
  }
  // Systematic resampling.
  scratch_.resize(n);
  const double step = total / static_cast<double>(n);
  double pointer = rng_.uniform(0.0, step);
  double cumulative = weights_[0];
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (pointer > cumulative && i + 1 < n) cumulative += weights_[++i];
    scratch_[k] = particles_[i];
    pointer += step;
  }
  particles_.swap(scratch_);
  return out;
}

}  // namespace attendant::perception
