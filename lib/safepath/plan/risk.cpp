#include "safepath/plan/risk.hpp"

#include <algorithm>
#include <cmath>

#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"

namespace safepath::plan {

void check_kappa(double kappa, const std::string& flag) {
  if (!(kappa >= 0) || !std::isfinite(kappa))
    throw core::InputError(flag, std::to_string(kappa), "a quantile factor kappa >= 0 (0: plan on the mean)");
}

void check_kappas(const std::vector<double>& kappas, const std::string& flag) {
  if (kappas.size() > kMaxKappas)
    throw core::InputError(flag, std::to_string(kappas.size()) + " values",
                           "at most " + std::to_string(kMaxKappas) + " quantile factors");
  for (double k : kappas) check_kappa(k, flag);
}

std::string kappa_label(double kappa) { return core::format_number(std::round(kappa * 1000) / 1000); }

std::vector<double> kappas_with_mean(std::vector<double> kappas) {
  kappas.push_back(0.0);
  std::sort(kappas.begin(), kappas.end());
  kappas.erase(std::unique(kappas.begin(), kappas.end()), kappas.end());
  return kappas;
}

field::Field upper_quantile(const field::Field& mean, const field::Field& sd, double kappa) {
  check_kappa(kappa, "kappa");
  if (sd.cols() != mean.cols() || sd.rows() != mean.rows())
    throw core::InputError("kappa", "an sd grid of " + std::to_string(sd.cols()) + "x" + std::to_string(sd.rows()),
                           "the mean's grid, " + std::to_string(mean.cols()) + "x" + std::to_string(mean.rows()));
  field::Field out = mean;
  for (std::size_t i = 0; i < out.size(); ++i)
    out.values()[i] = std::clamp(mean.values()[i] + kappa * sd.values()[i], 0.0, 1.0);
  return out;
}

}  // namespace safepath::plan
