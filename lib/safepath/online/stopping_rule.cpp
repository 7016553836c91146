#include "safepath/online/stopping_rule.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "safepath/core/error.hpp"

namespace safepath::online {

void check_rule(const StoppingRule& rule, const std::string& epsilon_flag, const std::string& delta_flag,
                const std::string& sensed_flag) {
  if (!(rule.epsilon > 0 && rule.epsilon <= 1))
    throw core::InputError(epsilon_flag, std::to_string(rule.epsilon), "a crossing probability in (0, 1]");
  if (!(rule.delta > 0) || !std::isfinite(rule.delta))
    throw core::InputError(delta_flag, std::to_string(rule.delta), "a relative cost spread > 0");
  if (!(rule.sensed >= 0 && rule.sensed <= 1))
    throw core::InputError(sensed_flag, std::to_string(rule.sensed), "a share of the corridor in [0, 1]");
}

double corridor_sensed(const plan::Path& path, const field::Field& coverage, double radius_m) {
  if (path.empty()) return 1.0;
  const int cols = coverage.cols(), rows = coverage.rows();
  std::vector<char> corridor(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  const int reach = static_cast<int>(std::ceil(radius_m / coverage.cell_size()));
  const auto mark = [&](const field::Point& p) {
    const int c0 = coverage.col_of(p.x), r0 = coverage.row_of(p.y);
    for (int r = std::max(0, r0 - reach); r <= std::min(rows - 1, r0 + reach); ++r)
      for (int c = std::max(0, c0 - reach); c <= std::min(cols - 1, c0 + reach); ++c) {
        const field::Point q = coverage.cell_center(c, r);
        if (std::hypot(q.x - p.x, q.y - p.y) <= radius_m) corridor[static_cast<std::size_t>(r) * cols + c] = 1;
      }
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    mark(path[i]);
    if (i + 1 == path.size()) break;
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const int steps = static_cast<int>(std::ceil(std::hypot(dx, dy) / coverage.cell_size()));
    for (int k = 1; k < steps; ++k)
      mark({path[i].x + dx * k / steps, path[i].y + dy * k / steps});
  }
  const auto sensed_near = [&](int c, int r) {
    for (int rr = std::max(0, r - 1); rr <= std::min(rows - 1, r + 1); ++rr)
      for (int cc = std::max(0, c - 1); cc <= std::min(cols - 1, c + 1); ++cc)
        if (coverage.at(cc, rr) > 0) return true;
    return false;
  };
  long in = 0, seen = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (corridor[static_cast<std::size_t>(r) * cols + c]) ++in, seen += sensed_near(c, r);
  return in ? static_cast<double>(seen) / static_cast<double>(in) : 1.0;
}

}  // namespace safepath::online
