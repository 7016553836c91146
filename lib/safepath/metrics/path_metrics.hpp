#pragma once
// Scores a path on any complexity field (the GP prediction or the ground
// truth), so planned and executed paths are compared on equal terms.
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::metrics {

struct PathMetrics {
  double length_m = 0.0;               // l: sum of segment lengths
  double accumulated_complexity = 0.0; // chi = integral of c ds along the polyline
  double mean_complexity = 0.0;        // chi / l (0 for a zero-length path)
  double max_complexity = 0.0;         // max of c over the samples (vertices included)
  double cost = 0.0;                   // l + alpha * chi
};

// l, chi and cost are plan::PathObjective's polyline form (the planners' cost,
// path_objective.hpp): chi is the trapezoid rule on the bilinear field (field::Field::sample) at
// samples no more than `spacing_m` apart along each segment (segment split into
// plan::segment_steps(len, spacing_m) equal steps; vertices are samples). It is exact for a
// field that is linear along the path. Points outside the field are sampled
// with the edge value held (Field::sample), so an executed path that leaves
// the field slightly still gets a score.
// Throws core::InputError for alpha < 0, a non-finite point, or spacing <= 0.
// An empty path scores all zeros; a single point has length 0 and
// max_complexity = c at that point.
PathMetrics evaluate(const std::vector<field::Point>& path, const field::Field& complexity, double alpha,
                     double spacing_m = 0.25);

// Metres of the path inside cells whose value exceeds `threshold` (the cell
// containing each step's midpoint, steps at most `spacing_m` long; outside the
// grid counts as the nearest edge cell): e.g. the metres a vessel drove
// through ground-truth obstacles. Throws core::InputError as evaluate() does.
double length_above(const std::vector<field::Point>& path, const field::Field& values, double threshold,
                    double spacing_m = 0.25);

}  // namespace safepath::metrics
