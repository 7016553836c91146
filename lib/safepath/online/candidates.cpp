#include "safepath/online/candidates.hpp"

#include <algorithm>
#include <cmath>

#include "safepath/core/math.hpp"

namespace safepath::online {

std::vector<survey::Leg> candidate_legs(const field::Field& f, const CandidateOptions& o) {
  std::vector<survey::Leg> out;
  const double x1 = f.x0() + f.width(), y1 = f.y0() + f.height();
  const auto inside = [&](const field::Point& p) { return p.x >= f.x0() && p.x < x1 && p.y >= f.y0() && p.y < y1; };
  for (double cy = f.y0() + o.centre_spacing_m / 2; cy < y1; cy += o.centre_spacing_m)
    for (double cx = f.x0() + o.centre_spacing_m / 2; cx < x1; cx += o.centre_spacing_m)
      for (int h = 0; h < o.headings; ++h) {
        const double a = 2 * kPi * h / o.headings, ux = std::cos(a), uy = std::sin(a);
        for (double len : o.lengths_m) {
          const survey::Leg leg{{cx - ux * len / 2, cy - uy * len / 2}, {cx + ux * len / 2, cy + uy * len / 2}};
          if (inside(leg.from) && inside(leg.to)) out.push_back(leg);
        }
      }
  return out;
}

BinMap::BinMap(const field::Field& f, double bin)
    : x0_(f.x0()), y0_(f.y0()), size_(bin), x1_(f.x0() + f.width()), y1_(f.y0() + f.height()),
      cols_(static_cast<int>(std::ceil(f.width() / bin - 1e-9))), rows_(static_cast<int>(std::ceil(f.height() / bin - 1e-9))),
      values_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), 0.0) {}

Eigen::MatrixXd BinMap::centres() const {
  Eigen::MatrixXd c(size(), 2);
  for (int r = 0; r < rows_; ++r)
    for (int q = 0; q < cols_; ++q) {
      const double xa = x0_ + q * size_, ya = y0_ + r * size_;
      c(r * cols_ + q, 0) = (xa + std::min(xa + size_, x1_)) / 2;
      c(r * cols_ + q, 1) = (ya + std::min(ya + size_, y1_)) / 2;
    }
  return c;
}

int BinMap::bin_of(double x, double y) const {
  if (!(x >= x0_ && x < x1_ && y >= y0_ && y < y1_)) return -1;
  const int q = std::min(cols_ - 1, static_cast<int>((x - x0_) / size_));
  const int r = std::min(rows_ - 1, static_cast<int>((y - y0_) / size_));
  return r * cols_ + q;
}

std::vector<int> swath_bins(const BinMap& map, const survey::Leg& leg, const survey::SurveyConfig& c) {
  const double len = leg.length();
  std::vector<int> bins;
  if (!(len > 0)) return bins;
  const double ux = (leg.to.x - leg.from.x) / len, uy = (leg.to.y - leg.from.y) / len;
  const double step = map.bin_size() / 2;
  for (double s = step / 2; s < len; s += step)
    for (double r = c.min_range_m; r <= c.max_range_m + 1e-9; r += step)
      for (int side : {-1, 1}) {
        const int b = map.bin_of(leg.from.x + s * ux - side * r * uy, leg.from.y + s * uy + side * r * ux);
        if (b >= 0) bins.push_back(b);
      }
  std::sort(bins.begin(), bins.end());
  bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
  return bins;
}

CandidateSet::CandidateSet(const field::Field& extent, const survey::SurveyConfig& config, const CandidateOptions& options)
    : map(extent, config.bin_size_m > 0 ? config.bin_size_m : 5.0), legs(candidate_legs(extent, options)) {
  swaths.reserve(legs.size());
  for (const auto& leg : legs) swaths.push_back(swath_bins(map, leg, config));
}

std::optional<survey::Leg> CandidateSet::best_gain_per_metre(const std::vector<double>& values,
                                                             const field::Point& position) const {
  std::optional<survey::Leg> best;
  double best_rate = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    double gain = 0;
    for (int b : swaths[i]) gain += values[static_cast<std::size_t>(b)];
    const survey::Leg& leg = legs[i];
    const double rate = gain / (std::hypot(leg.from.x - position.x, leg.from.y - position.y) + leg.length());
    if (rate > best_rate) best_rate = rate, best = leg;  // strict: the first of equals, so deterministic
  }
  return best;
}

}  // namespace safepath::online
