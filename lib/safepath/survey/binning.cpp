#include "safepath/survey/binning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safepath::survey {

BinGrid::BinGrid(const field::Field& extent, double bin_size)
    : x0_(extent.x0()), y0_(extent.y0()), size_(bin_size), x1_(extent.x0() + extent.width()),
      y1_(extent.y0() + extent.height()) {
  if (!(bin_size > 0) || !std::isfinite(bin_size)) throw std::invalid_argument("bin size must be > 0");
  // At least one bin: a bin wider than the field by 1e9 would round to none
  // and every sample then indexes outside the grid (found by scripts/cli_fuzz.py).
  cols_ = std::max(1, static_cast<int>(std::ceil(extent.width() / bin_size - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(extent.height() / bin_size - 1e-9)));
  sum_.assign(static_cast<std::size_t>(cols_) * rows_, 0.0);
  count_.assign(sum_.size(), 0);
}

void BinGrid::add(double x, double y, double value) {
  const int c = std::clamp(static_cast<int>(std::floor((x - x0_) / size_)), 0, cols_ - 1);
  const int r = std::clamp(static_cast<int>(std::floor((y - y0_) / size_)), 0, rows_ - 1);
  const std::size_t i = static_cast<std::size_t>(r) * cols_ + c;
  sum_[i] += value;
  ++count_[i];
}

Observations BinGrid::observations() const {
  const auto n = std::count_if(count_.begin(), count_.end(), [](int c) { return c > 0; });
  Observations obs;
  obs.X.resize(n, 2);
  obs.y.resize(n);
  obs.count.reserve(n);
  Eigen::Index k = 0;
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols_ + c;
      if (count_[i] == 0) continue;
      const double xa = x0_ + c * size_, ya = y0_ + r * size_;
      obs.X(k, 0) = 0.5 * (xa + std::min(xa + size_, x1_));
      obs.X(k, 1) = 0.5 * (ya + std::min(ya + size_, y1_));
      obs.y(k) = sum_[i] / count_[i];
      obs.count.push_back(count_[i]);
      ++k;
    }
  return obs;
}

}  // namespace safepath::survey
