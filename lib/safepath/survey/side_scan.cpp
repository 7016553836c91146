#include "safepath/survey/side_scan.hpp"

#include <cmath>
#include <sstream>

#include "safepath/core/error.hpp"
#include "safepath/core/seeds.hpp"
#include "safepath/core/random.hpp"

namespace safepath::survey {

namespace {

void check_positive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) throw core::InputError("survey settings", name, "a positive number");
}

}  // namespace

const SurveyConfig& validated(const SurveyConfig& config) {
  check_positive(config.lane_spacing_m, "lane_spacing_m");
  check_positive(config.max_range_m, "max_range_m");
  check_positive(config.ping_spacing_m, "ping_spacing_m");
  check_positive(config.sample_spacing_m, "sample_spacing_m");
  if (!(config.bin_size_m >= 0) || !std::isfinite(config.bin_size_m))
    throw core::InputError("survey settings", "bin_size_m", "a positive number, or 0 for every sample unbinned");
  if (!(config.min_range_m >= 0) || config.min_range_m > config.max_range_m)
    throw core::InputError("survey settings", "min_range_m", "a number in [0, max_range_m]");
  if (!(config.noise_fraction >= 0)) throw core::InputError("survey settings", "noise_fraction", "a number >= 0");
  return config;
}

double Leg::length() const { return std::hypot(to.x - from.x, to.y - from.y); }

SonarRecord::SonarRecord(const field::Field& truth, const SurveyConfig& config)
    : truth_(truth), config_(validated(config)),
      coverage_(truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0(), 0.0) {
  noise_amplitude_ = config.noise_fraction * truth.max_value();
  if (config_.bin_size_m > 0) bins_.emplace(truth, config_.bin_size_m);
}

Observations SonarRecord::observations() const {
  if (bins_) return bins_->observations();
  Observations o;
  o.X.resize(static_cast<Eigen::Index>(samples_.size()), 2);
  o.y.resize(static_cast<Eigen::Index>(samples_.size()));
  o.count.assign(samples_.size(), 1);
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    o.X(r, 0) = samples_[i].x;
    o.X(r, 1) = samples_[i].y;
    o.y[r] = samples_[i].value;
  }
  return o;
}

void SonarRecord::sense(const Leg& leg, int leg_index) {
  // The anchor (pings' origin) is the end with the smaller northing, then easting.
  const bool from_is_anchor = leg.from.y < leg.to.y || (leg.from.y == leg.to.y && leg.from.x <= leg.to.x);
  const field::Point anchor = from_is_anchor ? leg.from : leg.to, other = from_is_anchor ? leg.to : leg.from;
  const double length = leg.length();
  if (!(length > 0)) return;
  const double ux = (other.x - anchor.x) / length, uy = (other.y - anchor.y) / length;
  // Across track: the unit normal pointing east (north for an east-west leg).
  double nx = uy, ny = -ux;
  if (nx < 0 || (nx == 0 && ny < 0)) nx = -nx, ny = -ny;
  const int pings = static_cast<int>(std::floor(length / config_.ping_spacing_m + 1e-9));
  const int across =
      static_cast<int>(std::floor((config_.max_range_m - config_.min_range_m) / config_.sample_spacing_m + 1e-9)) + 1;
  const double x_east = truth_.x0() + truth_.width(), y_north = truth_.y0() + truth_.height();
  core::SplitMixRng rng(seeds::sonar_leg(config_.seed, leg_index));
  for (int p = 0; p < pings; ++p) {
    // Pings in the direction of travel, the first half a spacing in.
    const int k = from_is_anchor ? p : pings - 1 - p;
    const double along = (k + 0.5) * config_.ping_spacing_m;
    const double px = anchor.x + along * ux, py = anchor.y + along * uy;
    for (int side : {-1, +1})
      for (int a = 0; a < across; ++a) {
        const double r = side * (config_.min_range_m + a * config_.sample_spacing_m);
        const double x = px + r * nx, y = py + r * ny;
        const double noise = noise_amplitude_ * (2 * rng.uniform() - 1);
        if (!truth_.contains(x, y) || x == x_east || y == y_north) continue;
        const double value = truth_.sample(x, y) + noise;
        samples_.push_back({x, y, value, leg_index});
        if (bins_) bins_->add(x, y, value);
        coverage_.at(coverage_.col_of(x), coverage_.row_of(y)) = 1.0;
      }
  }
}

}  // namespace safepath::survey
