#include "safepath/field/resolution.hpp"

#include <cmath>
#include <vector>

#include "safepath/core/error.hpp"

namespace safepath::field {

double sub_bin_variance_share(const Field& f, double bin_m) {
  const int per_bin = static_cast<int>(std::lround(bin_m / f.cell_size()));
  if (!(bin_m > 0) || per_bin < 1 || std::abs(per_bin * f.cell_size() - bin_m) > 1e-9 * bin_m)
    throw core::InputError("sub_bin_variance_share", "bin " + std::to_string(bin_m) + " m",
                         "a whole multiple of the cell size " + std::to_string(f.cell_size()) + " m");
  const int bins_x = f.cols() / per_bin, bins_y = f.rows() / per_bin;
  if (bins_x < 1 || bins_y < 1) throw core::InputError("sub_bin_variance_share", "bin", "a bin no larger than the field");
  double sum = 0, sum_sq = 0, residual_sq = 0;
  long n = 0;
  for (int by = 0; by < bins_y; ++by)
    for (int bx = 0; bx < bins_x; ++bx) {
      double bin_sum = 0;
      for (int r = by * per_bin; r < (by + 1) * per_bin; ++r)
        for (int c = bx * per_bin; c < (bx + 1) * per_bin; ++c) bin_sum += f.at(c, r);
      const double bin_mean = bin_sum / (per_bin * per_bin);
      for (int r = by * per_bin; r < (by + 1) * per_bin; ++r)
        for (int c = bx * per_bin; c < (bx + 1) * per_bin; ++c) {
          const double v = f.at(c, r);
          sum += v, sum_sq += v * v, residual_sq += (v - bin_mean) * (v - bin_mean), ++n;
        }
    }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  return variance > 1e-15 ? residual_sq / n / variance : 0.0;
}

}  // namespace safepath::field
