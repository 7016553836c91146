#include "safepath/metrics/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::metrics {

namespace {

void check_path(const std::vector<field::Point>& path, double spacing_m) {
  if (!std::isfinite(spacing_m) || spacing_m <= 0)
    throw core::InputError("path metrics", "sample spacing " + core::format_number(spacing_m), "a spacing > 0 metres");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y))
      throw core::InputError("path metrics", "waypoint " + std::to_string(i), "finite coordinates");
}

}  // namespace

double length_above(const std::vector<field::Point>& path, const field::Field& values, double threshold,
                    double spacing_m) {
  check_path(path, spacing_m);
  double metres = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const field::Point a = path[i - 1], b = path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0) continue;
    const long steps = plan::segment_steps(len, spacing_m);
    for (long k = 0; k < steps; ++k) {
      const double t = (static_cast<double>(k) + 0.5) / steps;
      const int col = values.col_of(a.x + t * (b.x - a.x));  // clamped to the grid
      const int row = values.row_of(a.y + t * (b.y - a.y));
      if (values.at(col, row) > threshold) metres += len / steps;
    }
  }
  return metres;
}

PathMetrics evaluate(const std::vector<field::Point>& path, const field::Field& complexity, double alpha,
                     double spacing_m) {
  const plan::PathObjective objective(alpha, "path metrics");
  check_path(path, spacing_m);
  const plan::PolylineIntegral p = plan::PathObjective::polyline(path, complexity, spacing_m);
  PathMetrics m;
  m.length_m = p.length_m;
  m.accumulated_complexity = p.chi;
  m.max_complexity = p.max_c;
  m.mean_complexity = m.length_m > 0 ? m.accumulated_complexity / m.length_m : 0.0;
  m.cost = objective.cost(m.length_m, m.accumulated_complexity);
  return m;
}

}  // namespace safepath::metrics
