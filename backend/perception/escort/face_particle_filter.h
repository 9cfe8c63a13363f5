// Face of a wheelchair user looking back (seed 000, section V.A): a particle
// filter on the 3D face position x = (x, y, z) in the base frame with
//   p_pos   = exp(-alpha |x_pred - x_prev|) inside X_min..X_max, Z_min..Z_max
//             (and Y_min..Y_max) and on the measured surface (the depth
//             image at the particle's pixel within depth_tolerance), else 0;
//   p_color = exp(-alpha_c (B_H^2 + B_S^2 + B_V^2)), B the Bhattacharyya
//             distances between HSV histograms of a small square around the
//             projected particle and the reference face histogram (the
//             skin colour model from config, or an enrollment's histogram);
// "face found" when the summed unnormalised weight passes a threshold.
//
// Thread-safety: not thread-safe; all randomness from the injected Rng.
#pragma once

#include <array>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/perception/escort/rgbd_geometry.h"

namespace attendant::perception {

inline constexpr int kFaceHistogramBins = 16;

// Normalised H, S and V histograms (OpenCV ranges H 0..180, S, V 0..256).
struct HsvHistogram {
  std::array<std::array<float, kFaceHistogramBins>, 3> channels{};
};

// The paper's "knowledge-based face colour histogram": human skin as
// Gaussians in HSV (hue circular), discretised into the histogram's bins.
// The defaults cover faces of all skin tones under indoor light and do not
// depend on any one person: hue 0-50 deg and saturation 0.23-0.68, the skin
// ranges of Sobottka and Pitas (1998), as +-2 sigma (hue) and +-1.5 sigma
// (saturation, whose light and dark ends are both common); brightness from
// a face in shadow to a lit one.
struct SkinColorModel {
  double hue_deg = 25.0;           // deg, HSV hue 0..360 (red 0)
  double hue_sigma_deg = 12.5;     // deg
  double saturation = 0.455;       // 0..1
  double saturation_sigma = 0.15;  // 0..1
  double value = 0.45;             // 0..1
  double value_sigma = 0.25;       // 0..1
};

struct FaceParticleFilterOptions {
  int particles = 300;
  double alpha = 5.0;                  // 1/m, position likelihood rate
  double alpha_color = 5.0;            // colour likelihood rate
  double motion = 0.03;                // m, per update
  double x_min = 0.6, x_max = 1.3;     // m, base frame box where a face may be
  double y_min = -0.45, y_max = 0.45;  // m
  double z_min = 1.05, z_max = 1.45;   // m (z_min: above a seated user's collar)
  double patch_size = 0.08;            // m, side of the square whose histogram is compared
  // A particle is a 3D face position: the depth measured at its pixel must
  // lie within this of the particle's own depth (invalid depth passes), so
  // skin seen through the box (hands, arms below it) does not count.
  double depth_tolerance = 0.08;  // m
  double respawn_fraction = 0.1;  // share of particles redrawn in the box each update
  double found_weight_sum = 0.6;  // summed unnormalised weight for "face found"
  SkinColorModel skin;            // the reference unless setReference() replaces it

  static FaceParticleFilterOptions fromConfig(const Config& config);
};

struct FaceEstimate {
  Eigen::Vector3f position{0, 0, 0};  // base frame, m
  double weight_sum = 0.0;            // unnormalised
  bool found = false;
};

class FaceParticleFilter {
 public:
  FaceParticleFilter(const FaceParticleFilterOptions& options, Rng rng);

  // The reference histogram of a skin colour model.
  static HsvHistogram skinHistogram(const SkinColorModel& model);
  // The histogram of an RGB image region (enrollment). Precondition: rect inside.
  static HsvHistogram histogramOf(const cv::Mat& rgb, const cv::Rect& rect);
  // Bhattacharyya distance sqrt(1 - sum sqrt(h1 h2)) of one channel.
  static double bhattacharyya(const std::array<float, kFaceHistogramBins>& a,
                              const std::array<float, kFaceHistogramBins>& b);

  // Replaces the skin model by another reference (e.g. an enrollment's face
  // histogram). alpha_color and found_weight_sum are calibrated for the
  // skin model; a person's own histogram matches far more closely and needs
  // a sharper alpha_color and a higher threshold.
  void setReference(const HsvHistogram& reference) { reference_ = reference; }
  // Spreads the particles uniformly over the box.
  void reset();
  FaceEstimate update(const RgbdImages& images, const RgbdGeometry& geometry);

  const std::vector<Eigen::Vector3f>& particles() const { return particles_; }
  const FaceEstimate& estimate() const { return estimate_; }

 private:
  Eigen::Vector3f drawInBox();
  bool inBox(const Eigen::Vector3f& p) const;
  double colorLikelihood(const Eigen::Vector3f& p, const RgbdImages& images,
                         const RgbdGeometry& geometry) const;

  FaceParticleFilterOptions options_;
  Rng rng_;
  HsvHistogram reference_;
  std::vector<Eigen::Vector3f> particles_;
  std::vector<Eigen::Vector3f> scratch_;
  std::vector<double> weights_;
  cv::Mat hsv_;  // of the region the particles project into
  cv::Rect hsv_rect_;
  FaceEstimate estimate_;
};

}  // namespace attendant::perception
