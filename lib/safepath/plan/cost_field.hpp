#pragma once
// The field the planners search: complexity dilated by a disc (each cell takes
// the maximum complexity within `dilation_radius` metres of its centre, paper
// §A*: "consider the cost of points 5 m around the point"), and the obstacle
// mask where that dilated complexity exceeds the threshold.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/field/field.hpp"
#include "safepath/field/obstacles.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan {

// The planners' defaults, the paper's (field/obstacles.hpp): complexity
// dilated by 5 m, and dilated complexity above 0.9 is an obstacle. Every
// default in the library and the drivers that means "as the planners" is these.
using field::kDilationRadiusM;
using field::kObstacleThreshold;

// What a study that plans on a field hands its planner (§4.4): the weight of
// the cost l + alpha * chi, and which cells are obstacles. One struct, so a
// run that plans, scores its plans and judges their posterior (online/) takes
// all three from one place.
struct CostSettings {
  double alpha = kHeadlineAlpha;
  double dilation_m = kDilationRadiusM;
  double obstacle_threshold = kObstacleThreshold;
};

template <class V, class S>
core::if_settings<S, CostSettings> describe(V& v, S& c) {
  v.setting("alpha", c.alpha, "the cost's weight of complexity");
  v.setting("dilation_m", c.dilation_m, "the planners' dilation radius, m");
  v.setting("obstacle_threshold", c.obstacle_threshold, "dilated complexity above this is an obstacle");
}

class CostField {
 public:
  // Throws core::InputError for values outside [0,1] or NaN, a negative or
  // non-finite radius, or a threshold outside [0,1].
  CostField(const field::Field& complexity, double dilation_radius_m = kDilationRadiusM,
            double obstacle_threshold = kObstacleThreshold);

  // Dilated complexity, same grid as the input.
  const field::Field& dilated() const { return dilated_; }
  double dilation_radius() const { return radius_; }
  double obstacle_threshold() const { return threshold_; }

  int cols() const { return dilated_.cols(); }
  int rows() const { return dilated_.rows(); }
  bool is_obstacle(int col, int row) const { return obstacle_[dilated_.index(col, row)] != 0; }
  // A point is blocked if it lies outside the field or in an obstacle cell
  // (the cell containing it, so points and grid moves agree).
  bool is_blocked(double x, double y) const;
  const std::vector<std::uint8_t>& obstacle_mask() const { return obstacle_; }

 private:
  field::Field dilated_;
  std::vector<std::uint8_t> obstacle_;
  double radius_;
  double threshold_;
};

// The API name the path study uses.
inline CostField cost_field(const field::Field& complexity, double dilation_radius_m = kDilationRadiusM,
                            double obstacle_threshold = kObstacleThreshold) {
  return CostField(complexity, dilation_radius_m, obstacle_threshold);
}

// The GP -> planner seam, one definition for every study: a GP's predicted
// mean as the planners take a field, a complexity clamped to [0, 1] (the
// mean can leave it, and A*'s heuristic needs c >= 0).
inline field::Field complexity_from_mean(field::Field mean) {
  for (double& v : mean.values()) v = std::clamp(v, 0.0, 1.0);
  return mean;
}
inline CostField cost_field_from_mean(const field::Field& mean, double dilation_radius_m = kDilationRadiusM,
                                      double obstacle_threshold = kObstacleThreshold) {
  return CostField(complexity_from_mean(mean), dilation_radius_m, obstacle_threshold);
}
inline CostField cost_field(const field::Field& complexity, const CostSettings& s) {
  return CostField(complexity, s.dilation_m, s.obstacle_threshold);
}
inline CostField cost_field_from_mean(const field::Field& mean, const CostSettings& s) {
  return cost_field_from_mean(mean, s.dilation_m, s.obstacle_threshold);
}

// Disc max filter: out(c, r) = max of in over cells whose centres lie within
// radius_m of (c, r)'s centre (cells outside the grid are ignored). Separable
// per disc row: one O(n) running max along rows per distinct half-width, then a
// max over the disc's rows.
field::Field dilate_disc(const field::Field& in, double radius_m);

}  // namespace safepath::plan
