// Wheelchair (grip-bar) recognition of seed 000 (section IV.B): a particle
// filter on x = (x, y, yaw) of the bar model relative to the robot base,
// likelihood p = p_point * p_edge (both exponents negative, DESIGN.md errata):
//   p_point = exp(-mean_P D^2 / (2 sigma_shape^2)), D the distance of a 3D
//             point to the model's surface (truncated), P the depth points in
//             a box around the predicted model;
//   p_edge  = exp(-D_edge^2 / (2 sigma_edge^2)), D_edge the mean image
//             distance (pixels, truncated) from the projected model edges to
//             the straight edges found by Canny + HoughLinesP in a region
//             around the predicted bar.
//
// Frames: base frame (x forward, y left, z up), m, rad.
// Thread-safety: not thread-safe; all randomness from the injected Rng.
#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/geometry.h"
#include "backend/core/rng.h"
#include "backend/perception/escort/rgbd_geometry.h"
#include "backend/perception/escort/wheelchair_model.h"

namespace attendant::perception {

struct BarParticleFilterOptions {
  int particles = 500;
  double sigma_shape = 0.02;           // m
  double sigma_edge = 4.0;             // pixels
  double edge_truncation = 20.0;       // pixels, largest edge distance counted
  double motion_xy = 0.01;             // m, per update
  double motion_yaw = 0.01;            // rad, per update
  double roi_margin = 0.15;            // m, around the predicted model for points and edges
  int point_stride = 5;                // pixels between depth samples
  double canny_low = 40.0;             // grey levels
  double canny_high = 120.0;           // grey levels
  int hough_threshold = 20;            // votes
  double hough_min_length = 20.0;      // pixels
  double hough_max_gap = 4.0;          // pixels
  double converged_xy = 0.025;         // m, weighted spread
  double converged_yaw = 0.045;        // rad, weighted spread
  double converged_likelihood = 0.02;  // smallest best likelihood to trust

  static BarParticleFilterOptions fromConfig(const Config& config);
};

struct BarParticle {
  Pose2D pose;  // the model frame in the base frame
  double weight = 0.0;
};

struct BarEstimate {
  Pose2D pose;
  double spread_xy = 0.0;   // m, weighted standard deviation of position
  double spread_yaw = 0.0;  // rad
  double best_likelihood = 0.0;
  bool converged = false;
  int points = 0;  // depth points used
  int lines = 0;   // straight edges found
};

class BarParticleFilter {
 public:
  BarParticleFilter(const BarParticleFilterOptions& options, WheelchairModel model, Rng rng);

  // Spreads the particles around a prior guess (std devs in m and rad).
  void reset(const Pose2D& guess, double sigma_xy, double sigma_yaw);
  // One predict-weight-resample step on a frame. Precondition: reset() was called.
  BarEstimate update(const RgbdImages& images, const RgbdGeometry& geometry);

  const std::vector<BarParticle>& particles() const { return particles_; }
  const BarEstimate& estimate() const { return estimate_; }
  // The straight edges of the last update's frame (x0, y0, x1, y1), pixels
  // of the full colour image (HoughLinesP's endpoints, shifted out of the
  // region of interest); estimate().lines of them.
  const std::vector<cv::Vec4i>& lines() const { return lines_; }
  const WheelchairModel& model() const { return model_; }
  // The likelihood of one pose on the cues of the last update (for tests).
  double likelihood(const Pose2D& pose, const RgbdGeometry& geometry) const;

 private:
  void extractCues(const RgbdImages& images, const RgbdGeometry& geometry);
  void resample();

  BarParticleFilterOptions options_;
  WheelchairModel model_;
  Rng rng_;
  std::vector<BarParticle> particles_;
  std::vector<BarParticle> scratch_;
  std::vector<Eigen::Vector3f> edge_samples_;  // model frame
  BarEstimate estimate_;
  // Cues of the current frame.
  std::vector<PixelPoint> grid_;
  std::vector<Eigen::Vector3f> points_;  // base frame
  cv::Rect roi_;
  cv::Mat grey_, edges_, line_mask_, edge_distance_;
  std::vector<cv::Vec4i> lines_;  // full-image pixels
};

}  // namespace attendant::perception
