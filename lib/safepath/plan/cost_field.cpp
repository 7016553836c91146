#include "safepath/plan/cost_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"

namespace safepath::plan {

namespace {

// Running max over windows [i - w, i + w] of a row (van Herk / Gil-Werman):
// prefix and suffix maxima per block of 2w+1 give every window in O(1), so the
// cost does not grow with the radius. Outside the row counts as -inf.
void running_max(const double* in, int n, int w, double* out, std::vector<double>& g, std::vector<double>& h) {
  if (w == 0) {
    std::copy(in, in + n, out);
    return;
  }
  const int W = 2 * w + 1;
  const int len = ((n + 2 * w + W - 1) / W) * W;
  g.assign(len, -kInf);
  h.assign(len, -kInf);
  for (int j = 0; j < n; ++j) g[j + w] = in[j];
  std::copy(g.begin(), g.end(), h.begin());
  for (int b = 0; b < len; b += W) {
    for (int j = b + 1; j < b + W; ++j) g[j] = std::max(g[j], g[j - 1]);
    for (int j = b + W - 2; j >= b; --j) h[j] = std::max(h[j], h[j + 1]);
  }
  // Window over padded indices [i, i + 2w].
  for (int i = 0; i < n; ++i) out[i] = std::max(h[i], g[i + 2 * w]);
}

}  // namespace

field::Field dilate_disc(const field::Field& in, double radius_m) {
  const int cols = in.cols();
  const int rows = in.rows();
  const double rc = radius_m / in.cell_size();  // radius in cells
  const int k = static_cast<int>(std::floor(rc + 1e-9));
  // Half-width of the disc on row offset dy: centres with dx^2 + dy^2 <= rc^2
  // (a tiny tolerance so a radius of exactly 5 cells includes (3, 4)).
  std::vector<int> half(k + 1);
  for (int dy = 0; dy <= k; ++dy)
    half[dy] = static_cast<int>(std::floor(std::sqrt(std::max(0.0, rc * rc - double(dy) * dy)) + 1e-9));

  // Row-wise running maxima for each distinct half-width.
  std::vector<int> widths(half.begin(), half.end());
  std::sort(widths.begin(), widths.end());
  widths.erase(std::unique(widths.begin(), widths.end()), widths.end());
  std::vector<std::vector<double>> hmax(widths.size(), std::vector<double>(in.size()));
  std::vector<double> g, h;
  for (std::size_t wi = 0; wi < widths.size(); ++wi)
    for (int r = 0; r < rows; ++r)
      running_max(in.values().data() + in.index(0, r), cols, widths[wi], hmax[wi].data() + in.index(0, r), g, h);
  std::vector<std::size_t> slot(k + 1);
  for (int dy = 0; dy <= k; ++dy)
    slot[dy] = static_cast<std::size_t>(std::lower_bound(widths.begin(), widths.end(), half[dy]) - widths.begin());

  field::Field out(cols, rows, in.cell_size(), in.x0(), in.y0(), 0.0);
  for (int r = 0; r < rows; ++r) {
    double* o = out.values().data() + out.index(0, r);
    std::fill(o, o + cols, -kInf);
    for (int dy = -k; dy <= k; ++dy) {
      const int rr = r + dy;
      if (rr < 0 || rr >= rows) continue;
      const double* src = hmax[slot[std::abs(dy)]].data() + in.index(0, rr);
      for (int c = 0; c < cols; ++c) o[c] = std::max(o[c], src[c]);
    }
  }
  return out;
}

CostField::CostField(const field::Field& complexity, double dilation_radius_m, double obstacle_threshold)
    : radius_(dilation_radius_m), threshold_(obstacle_threshold) {
  if (!std::isfinite(dilation_radius_m) || dilation_radius_m < 0)
    throw core::InputError("cost field", "dilation radius " + core::format_number(dilation_radius_m),
                         "a finite radius >= 0 metres");
  if (!(obstacle_threshold >= 0 && obstacle_threshold <= 1))
    throw core::InputError("cost field", "obstacle threshold " + core::format_number(obstacle_threshold),
                         "a value in [0,1]");
  if (complexity.size() == 0) throw core::InputError("cost field", "complexity field", "a non-empty grid");
  for (int r = 0; r < complexity.rows(); ++r)
    for (int c = 0; c < complexity.cols(); ++c) {
      const double v = complexity.at(c, r);
      if (!(v >= 0 && v <= 1))
        throw core::InputError("cost field",
                             "complexity at column " + std::to_string(c) + " row " + std::to_string(r) + " = " +
                                 core::format_number(v),
                             "a value in [0,1]");
    }
  dilated_ = dilate_disc(complexity, dilation_radius_m);
  obstacle_.resize(dilated_.size());
  for (std::size_t i = 0; i < obstacle_.size(); ++i) obstacle_[i] = dilated_.values()[i] > threshold_ ? 1 : 0;
}

bool CostField::is_blocked(double x, double y) const {
  if (!(dilated_.contains(x, y))) return true;
  return is_obstacle(dilated_.col_of(x), dilated_.row_of(y));
}

}  // namespace safepath::plan
