#include "safepath/field/bin_variance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "safepath/io/error.hpp"

namespace safepath::field {

double sub_bin_variance_share(const Field& f, double bin_m) {
  if (!(bin_m > 0) || !std::isfinite(bin_m)) throw io::InputError("sub-bin variance", "bin", "a bin size > 0 m");
  // A constant field has no variance to share out (rounding would make one up).
  if (f.size() == 0 || f.min_value() == f.max_value()) return 0.0;
  const int bins_x = static_cast<int>(std::ceil(f.width() / bin_m - 1e-9));
  const int bins_y = static_cast<int>(std::ceil(f.height() / bin_m - 1e-9));
  auto bin_of = [&](int c, int r) {
    const int bx = std::min(static_cast<int>(std::floor((c + 0.5) * f.cell_size() / bin_m)), bins_x - 1);
    const int by = std::min(static_cast<int>(std::floor((r + 0.5) * f.cell_size() / bin_m)), bins_y - 1);
    return static_cast<std::size_t>(by) * bins_x + bx;
  };
  std::vector<double> sum(static_cast<std::size_t>(bins_x) * bins_y, 0.0);
  std::vector<int> count(sum.size(), 0);
  double mean = 0;
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      sum[bin_of(c, r)] += f.at(c, r);
      ++count[bin_of(c, r)];
      mean += f.at(c, r);
    }
  mean /= static_cast<double>(f.size());
  double total = 0, within = 0;
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const std::size_t b = bin_of(c, r);
      const double residual = f.at(c, r) - sum[b] / count[b];
      total += (f.at(c, r) - mean) * (f.at(c, r) - mean);
      within += residual * residual;
    }
  return total > 0 ? within / total : 0.0;
}

}  // namespace safepath::field
