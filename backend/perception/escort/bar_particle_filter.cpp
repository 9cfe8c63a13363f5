#include "backend/perception/escort/bar_particle_filter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace attendant::perception {

BarParticleFilterOptions BarParticleFilterOptions::fromConfig(const Config& c) {
  BarParticleFilterOptions o;
  o.particles = static_cast<int>(c.getInt("escort.bar_particles"));
  o.sigma_shape = c.getDouble("escort.bar_sigma_shape");
  o.sigma_edge = c.getDouble("escort.bar_sigma_edge");
  o.edge_truncation = c.getDouble("escort.bar_edge_truncation");
  o.motion_xy = c.getDouble("escort.bar_motion_xy");
  o.motion_yaw = c.getDouble("escort.bar_motion_yaw");
  o.roi_margin = c.getDouble("escort.bar_roi_margin");
  o.point_stride = static_cast<int>(c.getInt("escort.bar_point_stride"));
  o.canny_low = c.getDouble("escort.bar_canny_low");
  o.canny_high = c.getDouble("escort.bar_canny_high");
  o.hough_threshold = static_cast<int>(c.getInt("escort.bar_hough_threshold"));
  o.hough_min_length = c.getDouble("escort.bar_hough_min_length");
  o.hough_max_gap = c.getDouble("escort.bar_hough_max_gap");
  o.converged_xy = c.getDouble("escort.bar_converged_xy");
  o.converged_yaw = c.getDouble("escort.bar_converged_yaw");
  o.converged_likelihood = c.getDouble("escort.bar_converged_likelihood");
  return o;
}

BarParticleFilter::BarParticleFilter(const BarParticleFilterOptions& options, WheelchairModel model,
                                     Rng rng)
    : options_(options), model_(std::move(model)), rng_(std::move(rng)) {
  edge_samples_ = model_.edgeSamples(0.03f);
}

void BarParticleFilter::reset(const Pose2D& guess, double sigma_xy, double sigma_yaw) {
  particles_.resize(static_cast<std::size_t>(std::max(1, options_.particles)));
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (BarParticle& p : particles_) {
    p.pose = {guess.x + rng_.normal(0.0, sigma_xy), guess.y + rng_.normal(0.0, sigma_xy),
              normalizeAngle(guess.yaw + rng_.normal(0.0, sigma_yaw))};
    p.weight = w;
  }
  estimate_ = {};
  estimate_.pose = guess;
}

void BarParticleFilter::extractCues(const RgbdImages& images, const RgbdGeometry& geometry) {
  // Region: the model's bounds padded by the margin, around the current estimate.
  const float margin = static_cast<float>(options_.roi_margin);
  const Eigen::Vector3f lo = model_.boundsMin() - Eigen::Vector3f(margin, margin, 0.5f * margin);
  const Eigen::Vector3f hi = model_.boundsMax() + Eigen::Vector3f(margin, margin, 0.5f * margin);
  const Pose2D& e = estimate_.pose;
  const float c = static_cast<float>(std::cos(e.yaw)), s = static_cast<float>(std::sin(e.yaw));
  Eigen::Vector3f bmin = Eigen::Vector3f::Constant(1e9f), bmax = -bmin;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f m((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
    const Eigen::Vector3f b(static_cast<float>(e.x) + c * m.x() - s * m.y(),
                            static_cast<float>(e.y) + s * m.x() + c * m.y(), m.z());
    bmin = bmin.cwiseMin(b);
    bmax = bmax.cwiseMax(b);
  }
  roi_ = geometry.projectBox(bmin, bmax, 4);
  grid_.clear();
  points_.clear();
  lines_.clear();
  if (roi_.area() <= 0) return;
  geometry.backprojectGrid(images.depth_mm, roi_, options_.point_stride, &grid_);
  for (const PixelPoint& p : grid_) {
    const float dx = p.point.x() - static_cast<float>(e.x);
    const float dy = p.point.y() - static_cast<float>(e.y);
    const Eigen::Vector3f m(c * dx + s * dy, -s * dx + c * dy, p.point.z());
    if ((m.array() >= lo.array()).all() && (m.array() <= hi.array()).all()) {
      points_.push_back(p.point);
    }
  }
  // Straight edges in the region only.
  cv::cvtColor(images.rgb(roi_), grey_, cv::COLOR_RGB2GRAY);
  cv::Canny(grey_, edges_, options_.canny_low, options_.canny_high);
  cv::HoughLinesP(edges_, lines_, 1.0, CV_PI / 180.0, options_.hough_threshold,
                  options_.hough_min_length, options_.hough_max_gap);
  line_mask_.create(roi_.size(), CV_8UC1);
  line_mask_.setTo(255);
  for (const cv::Vec4i& l : lines_) {
    cv::line(line_mask_, {l[0], l[1]}, {l[2], l[3]}, cv::Scalar(0), 1);
  }
  cv::distanceTransform(line_mask_, edge_distance_, cv::DIST_L2, 3);
  // Out of the region's coordinates, for lines().
  const cv::Vec4i offset(roi_.x, roi_.y, roi_.x, roi_.y);
  for (cv::Vec4i& l : lines_) l += offset;
}

double BarParticleFilter::likelihood(const Pose2D& pose, const RgbdGeometry& geometry) const {
  const float c = static_cast<float>(std::cos(pose.yaw)),
              s = static_cast<float>(std::sin(pose.yaw));
  const float x = static_cast<float>(pose.x), y = static_cast<float>(pose.y);
  const float trunc = model_.truncation();
  double sum_d2 = 0.0;
  for (const Eigen::Vector3f& p : points_) {
    const float dx = p.x() - x, dy = p.y() - y;
    const float d = model_.distance(c * dx + s * dy, -s * dx + c * dy, p.z());
    sum_d2 += static_cast<double>(d) * d;
  }
  // No points at all: as bad as every point at the truncation distance.
  const double mean_d2 = points_.empty() ? static_cast<double>(trunc) * trunc
                                         : sum_d2 / static_cast<double>(points_.size());
  const double p_point = std::exp(-mean_d2 / (2.0 * options_.sigma_shape * options_.sigma_shape));

  double sum_edge = 0.0;
  const float edge_trunc = static_cast<float>(options_.edge_truncation);
  for (const Eigen::Vector3f& m : edge_samples_) {
    const Eigen::Vector3f b(x + c * m.x() - s * m.y(), y + s * m.x() + c * m.y(), m.z());
    Eigen::Vector2f px;
    float d = edge_trunc;
    if (!edge_distance_.empty() && geometry.project(b, &px)) {
      const int u = static_cast<int>(px.x() + 0.5f) - roi_.x;
      const int v = static_cast<int>(px.y() + 0.5f) - roi_.y;
      if (u >= 0 && v >= 0 && u < edge_distance_.cols && v < edge_distance_.rows) {
        d = std::min(edge_trunc, edge_distance_.at<float>(v, u));
      }
    }
    sum_edge += d;
  }
  const double d_edge =
      sum_edge / static_cast<double>(std::max<std::size_t>(1, edge_samples_.size()));
  const double p_edge =
      std::exp(-d_edge * d_edge / (2.0 * options_.sigma_edge * options_.sigma_edge));
  return p_point * p_edge;
}

BarEstimate BarParticleFilter::update(const RgbdImages& images, const RgbdGeometry& geometry) {
  if (particles_.empty()) return estimate_;
  extractCues(images, geometry);
  double total = 0.0, best = 0.0;
  for (BarParticle& p : particles_) {
    p.pose.x += rng_.normal(0.0, options_.motion_xy);
    p.pose.y += rng_.normal(0.0, options_.motion_xy);
    p.pose.yaw = normalizeAngle(p.pose.yaw + rng_.normal(0.0, options_.motion_yaw));
    p.weight = likelihood(p.pose, geometry);
    total += p.weight;
    best = std::max(best, p.weight);
  }
  const double n = static_cast<double>(particles_.size());
  for (BarParticle& p : particles_) p.weight = total > 0.0 ? p.weight / total : 1.0 / n;
  // Weighted mean (circular for yaw) and spread.
  double mx = 0.0, my = 0.0, sc = 0.0, ss = 0.0;
  for (const BarParticle& p : particles_) {
    mx += p.weight * p.pose.x;
    my += p.weight * p.pose.y;
    sc += p.weight * std::cos(p.pose.yaw);
    ss += p.weight * std::sin(p.pose.yaw);
  }
  BarEstimate out;
  out.pose = {mx, my, std::atan2(ss, sc)};
  double vxy = 0.0, vyaw = 0.0;
  for (const BarParticle& p : particles_) {
    vxy += p.weight * ((p.pose.x - mx) * (p.pose.x - mx) + (p.pose.y - my) * (p.pose.y - my));
    const double dyaw = normalizeAngle(p.pose.yaw - out.pose.yaw);
    vyaw += p.weight * dyaw * dyaw;
  }
  out.spread_xy = std::sqrt(vxy);
  out.spread_yaw = std::sqrt(vyaw);
  out.best_likelihood = best;
  out.points = static_cast<int>(points_.size());
  out.lines = static_cast<int>(lines_.size());
  out.converged = out.spread_xy < options_.converged_xy &&
                  out.spread_yaw < options_.converged_yaw && best >= options_.converged_likelihood;
  estimate_ = out;
  resample();
  return out;
}

void BarParticleFilter::resample() {
  // Systematic resampling: one uniform offset, evenly spaced pointers.
  const std::size_t n = particles_.size();
  scratch_.resize(n);
  const double step = 1.0 / static_cast<double>(n);
  double pointer = rng_.uniform(0.0, step);
  double cumulative = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (pointer > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
    scratch_[k] = particles_[i];
    scratch_[k].weight = step;
    pointer += step;
  }
  particles_.swap(scratch_);
}

}  // namespace attendant::perception
