#pragma once
// The risk-aware planners' field (beyond the paper; docs/design.md §4.4,
// Risk-aware plans). Every planner searches a complexity field; handed
// c_kappa = clamp(mu + kappa * sigma, 0, 1), an upper quantile of the GP's
// posterior, instead of the mean mu, a cell becomes an obstacle where
// mu + kappa * sigma exceeds the threshold: where its marginal probability of
// exceeding the threshold is above 1 - Phi(kappa), a per-cell chance
// constraint. kappa = 0 is the paper's plan on the mean.
#include <cstddef>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"

namespace safepath::plan {

// Phi^-1(0.95): a cell is avoided once the GP gives it a 5 % chance of
// exceeding the threshold (the stopping rule's default epsilon).
inline constexpr double kRiskKappa = 1.6448536269514722;

// clamp(mean + kappa * sd, 0, 1) cell by cell. Throws core::InputError
// (naming "kappa") unless both grids have the same shape and kappa is
// finite and >= 0.
field::Field upper_quantile(const field::Field& mean, const field::Field& sd, double kappa);

// Throws core::InputError naming `flag` unless kappa is finite and >= 0.
void check_kappa(double kappa, const std::string& flag);
// A list of them: each checked, and at most kMaxKappas (each one is another
// plan per query and checkpoint: the list bounds the work it sets).
inline constexpr std::size_t kMaxKappas = 8;
void check_kappas(const std::vector<double>& kappas, const std::string& flag);

// kappa as the tables print it: to 3 decimals, trailing zeros dropped ("1.645", "3").
std::string kappa_label(double kappa);

// 0 (the plan on the mean) and each of `kappas`, ascending, each once: the
// plans a study writes side by side.
std::vector<double> kappas_with_mean(std::vector<double> kappas);

}  // namespace safepath::plan
