#include "safepath/survey/lawnmower.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "safepath/io/error.hpp"
#include "safepath/io/hash.hpp"
#include "safepath/scenario/noise.hpp"

namespace safepath::survey {

namespace {

void check_positive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) throw io::InputError("survey settings", name, "a positive number");
}

const SurveyConfig& validated(const SurveyConfig& config) {
  check_positive(config.lane_spacing_m, "lane_spacing_m");
  check_positive(config.max_range_m, "max_range_m");
  check_positive(config.ping_spacing_m, "ping_spacing_m");
  check_positive(config.sample_spacing_m, "sample_spacing_m");
  if (!(config.bin_size_m >= 0) || !std::isfinite(config.bin_size_m))
    throw io::InputError("survey settings", "bin_size_m", "a positive number, or 0 for every sample unbinned");
  if (!(config.min_range_m >= 0) || config.min_range_m > config.max_range_m)
    throw io::InputError("survey settings", "min_range_m", "a number in [0, max_range_m]");
  if (!(config.noise_fraction >= 0)) throw io::InputError("survey settings", "noise_fraction", "a number >= 0");
  return config;
}

}  // namespace

std::string settings_key(const SurveyConfig& c) {
  // The spelling the studies' keys have always had, so existing units stay valid.
  std::ostringstream k;
  k << "lane=" << c.lane_spacing_m << " first=" << c.first_leg_offset_m << " range=" << c.min_range_m << ":"
    << c.max_range_m << " ping=" << c.ping_spacing_m << " across=" << c.sample_spacing_m
    << " noise=" << c.noise_fraction << " bin=" << c.bin_size_m;
  return k.str();
}

LawnmowerSurvey::LawnmowerSurvey(const field::Field& truth, const SurveyConfig& config)
    : truth_(truth), config_(validated(config)),
      coverage_(truth.cols(), truth.rows(), truth.cell_size(), truth.x0(), truth.y0(), 0.0) {
  x_first_ = truth.x0() + config.first_leg_offset_m;
  num_legs_ = 0;
  while (leg_x(num_legs_) < truth.x0() + truth.width()) ++num_legs_;
  noise_amplitude_ = config.noise_fraction * truth.max_value();
  if (config_.bin_size_m > 0) bins_.emplace(truth, config_.bin_size_m);
}

Observations LawnmowerSurvey::observations() const {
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

bool LawnmowerSurvey::advance() {
  if (finished()) return false;
  const int leg = turns_done_;
  const double xt = leg_x(leg);
  const double y_lo = truth_.y0(), y_hi = truth_.y0() + truth_.height();
  const int pings = static_cast<int>(std::floor((y_hi - y_lo) / config_.ping_spacing_m + 1e-9));
  const int across = static_cast<int>(std::floor((config_.max_range_m - config_.min_range_m) /
                                                 config_.sample_spacing_m + 1e-9)) + 1;
  // Noise is a function of (seed, leg) only, so a survey advanced in any
  // order of calls sees the same values.
  scenario::FeatureRng rng(io::splitmix64(config_.seed) ^ io::splitmix64(static_cast<std::uint64_t>(leg) + 17));
  for (int p = 0; p < pings; ++p) {
    // Pings in the direction of travel, the first half a spacing in.
    const int k = leg_northbound(leg) ? p : pings - 1 - p;
    const double y = y_lo + (k + 0.5) * config_.ping_spacing_m;
    for (int side : {-1, +1})  // port then starboard
      for (int a = 0; a < across; ++a) {
        const double x = xt + side * (config_.min_range_m + a * config_.sample_spacing_m);
        const double noise = noise_amplitude_ * (2 * rng.uniform() - 1);
        if (!truth_.contains(x, y) || x == truth_.x0() + truth_.width()) continue;
        const double value = truth_.sample(x, y) + noise;
        samples_.push_back({x, y, value, leg});
        if (bins_) bins_->add(x, y, value);
        coverage_.at(coverage_.col_of(x), coverage_.row_of(y)) = 1.0;
      }
  }
  ++turns_done_;
  return true;
}

void LawnmowerSurvey::advance_to(int turn) {
  while (turns_done_ < turn && advance()) {
  }
}

int last_turn(int turns, int num_legs, const std::string& scenario) {
  if (turns > num_legs)
    throw io::InputError("--turns", std::to_string(turns),
                         "at most " + std::to_string(num_legs) + ", the legs of the survey over scenario " + scenario +
                             " (0 = the whole survey)");
  return turns > 0 ? turns : num_legs;
}

}  // namespace safepath::survey
