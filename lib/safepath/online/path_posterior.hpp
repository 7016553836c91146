#pragma once
// What the GP says about a planned path (docs/design.md §4.11): joint
// posterior draws of the field along it give the probability that the path
// crosses an obstacle and the spread of its cost. The online survey's
// stopping rule reads both; `path_aware` steers by the points' risk.
//
// "Crossing" is read as the planners read an obstacle: a draw crosses if it
// exceeds the obstacle threshold anywhere within the dilation radius of the
// path (the corridor), the measure the safety-first scoring holds a plan to
// (a plan through the dilated truth's obstacles is a failure). The crossing
// of the centre line alone is kept beside it as a sensitivity.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "safepath/core/settings.hpp"
#include "safepath/field/field.hpp"
#include "safepath/gp/regression.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/survey/binning.hpp"

namespace safepath::online {

// How the posterior of a plan is estimated. What it is the posterior of (the
// cost's alpha, the obstacle threshold a draw crosses, the dilation radius that
// is the corridor's half-width) is the planner's plan::CostSettings.
struct PosteriorOptions {
  double spacing_m = 2.5;  // points along the path at most this far apart, ends included
  int draws = 256;         // joint posterior draws
  // The draws condition on the observations within this distance of a
  // corridor point (0: on all): a covariance of a few hundred points instead
  // of the survey's thousands, exact to round-off wherever the kernel has
  // decayed at that distance (tested against the whole data).
  double reach_m = 20.0;
  std::uint64_t seed = 1;
};

template <class V, class S>
core::if_settings<S, PosteriorOptions> describe(V& v, S& c) {
  v.setting("spacing_m", c.spacing_m, "points along the path at most this far apart, m");
  v.setting("draws", c.draws, "joint posterior draws");
  v.setting("reach_m", c.reach_m, "draws condition on observations this near a corridor point, m (0: all)");
  v.unit("seed", c.seed, "derived per leg from the run's");
}

// The path resampled: points (m x 2) at most spacing_m apart along each
// segment, ends included, and each point's share of the path's length (the
// trapezoid weights, summing to the length), so chi ~ sum_i weight_i c_i.
struct PathPoints {
  Eigen::MatrixXd xy;
  Eigen::VectorXd weight;
  double length = 0.0;
};
PathPoints path_points(const plan::Path& path, double spacing_m);

struct PathPosterior {
  PathPoints points;           // the centre line
  Eigen::MatrixXd corridor;    // the other corridor points inside the field (k x 2)
  Eigen::VectorXd mean, sd;    // marginal posterior at points then corridor rows
  double crossing_probability = 1.0;       // share of draws exceeding the threshold in the corridor
  double path_crossing_probability = 1.0;  // ... on the centre line
  double cost_mean = 0.0, cost_sd = 0.0;   // of l + alpha * sum_i weight_i clamp(f_i, 0, 1) on the centre line
  double relative_spread() const { return cost_mean > 0 ? cost_sd / cost_mean : 0.0; }
};

// The path's points and corridor (mean and sd left empty).
PathPosterior corridor_of(const plan::Path& path, const field::Field& extent, const plan::CostSettings& planning,
                          const PosteriorOptions& options);
// Fills the statistics of `p` from draws of its points (centre line, then
// corridor) with mean p.mean and covariance `cov`; sets p.sd.
void draw_statistics(PathPosterior& p, const Eigen::MatrixXd& cov, const plan::CostSettings& planning,
                     const PosteriorOptions& options);

// Draws of f along `path` from the posterior of `gp` (fitted to `data`; its
// kernel and hyperparameters) given the observations within reach, for the
// cost and obstacles of `planning`. The
// draws come from `options.seed` only: the same model and path give the
// same numbers. Corridor points outside `extent` are left out.
PathPosterior path_posterior(const gp::Regression& gp, const survey::Observations& data, const field::Field& extent,
                             const plan::Path& path, const plan::CostSettings& planning,
                             const PosteriorOptions& options);

// Standard normal draws, deterministic in `seed` (Box–Muller on splitmix64),
// so results do not depend on the standard library's distributions.
Eigen::MatrixXd standard_normal(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed);

}  // namespace safepath::online
