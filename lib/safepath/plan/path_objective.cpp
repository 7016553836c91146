#include "safepath/plan/path_objective.hpp"

#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"

namespace safepath::plan {

void check_alpha(double alpha, const std::string& name) {
  if (!std::isfinite(alpha) || alpha < 0)
    throw core::InputError(name, "alpha = " + core::format_number(alpha), "a finite weight >= 0");
}

PolylineIntegral PathObjective::polyline(const std::vector<field::Point>& path, const field::Field& field,
                                         double spacing_m) {
  PolylineIntegral m;
  if (path.empty()) return m;
  m.max_c = field.sample(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const field::Point a = path[i - 1], b = path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0) continue;
    const long steps = segment_steps(len, spacing_m);
    double prev = field.sample(a);
    double integral = 0;
    for (long k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const double v = field.sample(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
      integral += 0.5 * (prev + v);
      m.max_c = std::max(m.max_c, v);
      prev = v;
    }
    m.length_m += len;
    m.chi += integral * (len / steps);
  }
  return m;
}

}  // namespace safepath::plan
