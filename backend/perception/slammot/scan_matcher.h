// Scan-to-map matching as a MAP estimate: the scan's likelihood-field score
// plus the Gaussian log-density of the odometry prior. A multi-resolution
// correlative search (Olson 2009, branch and bound on a max-pooled field) over
// a window of a few prior sigmas finds the basin, then Gauss-Newton on the
// distance field (IRLS with the field's Gaussian as a Welsch kernel) refines
// it below the cell size. Without the prior's weight the score is flat within
// a cell or two and the pose wanders by that much every scan; without the
// refinement it is quantised to the search grid.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/perception/slammot/likelihood_field.h"

namespace attendant::perception {

// Standard deviations of the prior pose (the odometry prediction).
struct PriorSigma {
  double xy = 0.5 / 3.0;    // m, on x and on y
  double yaw = 0.35 / 3.0;  // rad
};

struct SearchWindow {
  double linear = 0.0;   // m, on x and on y
  double angular = 0.0;  // rad
};

struct ScanMatcherOptions {
  double linear_window = 0.5;    // m, largest half-width of the x and y search
  double angular_window = 0.35;  // rad, largest half-width of the yaw search
  double window_sigmas = 3.0;    // half-widths: this many prior sigmas, up to the above
  double angular_step = 0.005;   // rad
  double point_spacing = 0.05;   // m; consecutive scan points closer than this are dropped
  // Weight of each point's field value in [0, 1] against the prior's
  // log-density: with w, a point d from a wall costs w d^2 / (2 sigma^2) near
  // it, as if its error had the standard deviation field_sigma / sqrt(w).
  double point_weight = 1.0;
  int gauss_newton_iterations = 10;
  bool use_correlative = true;   // false: Gauss-Newton from the prior only
  bool use_gauss_newton = true;  // false: correlative result only
  double min_score = 0.3;        // mean field value below which the match is rejected
};

struct MatchResult {
  Pose2D pose;                     // map frame
  double score = 0.0;              // mean field value of the scan points at pose, [0, 1]
  double correlative_score = 0.0;  // best objective of the grid search
  int candidates_evaluated = 0;    // fine (x, y, yaw) cells scored by the search
  bool prior_kept = false;         // the prior itself scored better than the match
  bool accepted = false;           // score >= min_score
};

// Stateless apart from options and scratch buffers: not thread-safe (use one per thread).
class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options = {}) : options_(options) {}
  const ScanMatcherOptions& options() const { return options_; }

  // points: scan returns in the base frame (m). prior: predicted base pose
  // (map frame) with its standard deviations.
  MatchResult match(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                    const Pose2D& prior, const PriorSigma& sigma);
  // With the prior sigmas that make the search windows the configured maxima.
  MatchResult match(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                    const Pose2D& prior);

  // Half-widths (m, rad) of the correlative search for a prior with these
  // sigmas on a field of this resolution.
  SearchWindow window(const PriorSigma& sigma, double resolution) const;

  // Mean field value of `points` placed at `pose`.
  static double score(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                      const Pose2D& pose);
  // Drops points closer than `spacing` to the previously kept one.
  static std::vector<Eigen::Vector2d> thin(const std::vector<Eigen::Vector2d>& points,
                                           double spacing);

 private:
  struct Prior;
  Pose2D correlativeSearch(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& pts,
                           const Prior& prior, MatchResult* result);
  Pose2D gaussNewton(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& pts,
                     const Prior& prior, const Pose2D& start) const;
  // The cost Gauss-Newton minimises (the negated objective, up to a constant).
  double cost(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& pts,
              const Prior& prior, const Pose2D& pose) const;

  ScanMatcherOptions options_;
  std::vector<Eigen::Vector2i> projected_;  // per yaw, per point: fine cell at zero offset
};

}  // namespace attendant::perception
