#pragma once
// Claim K3 ("NN is worst in every scenario but b and d") under sensitivity
// variants of the paper's nn method (docs/design.md §4.3, nn; §4.7 item 8): a
// variant is a kernel study of `nn` alone with other settings (say
// --input-frame centred, --refit-box none). Its nn rows replace the main
// run's, the other kernels stay the main run's, and K3 is judged on that by
// check_kernel_claims (kernel_ranking.hpp), the very function the kernel
// tables use.
#include <string>
#include <vector>

#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/scenario/family.hpp"

namespace safepath::study {

struct NnVariant {
  std::string name;      // "centred", a word without commas
  std::string rmse_csv;  // that run's kernel_rmse.csv
};

// main's rows with every nn row replaced by variant's nn rows. The variant
// must hold nn rows for exactly the (scenario, seed, turn)s nn has in main
// (the same turns, or K3 would compare means over other turns), and main
// must hold nn; core::InputError naming `variant_csv` (or "main") otherwise.
std::vector<RmseRecord> with_nn_rows_of(const std::vector<RmseRecord>& main, const std::vector<RmseRecord>& variant,
                                        const std::string& variant_csv);

struct NnSensitivityRow {
  std::string variant;  // "paper" for the main run itself
  ClaimCheck k3;
  // Per scenario in the main run's order: nn's mean RMSE over recorded turns
  // (mean over seeds) and how many kernels have a higher one (0: nn is worst).
  std::vector<std::string> scenarios;
  std::vector<double> nn_mean_rmse;
  std::vector<int> kernels_above_nn;
};

// The main run ("paper") first, then each variant in order.
std::vector<NnSensitivityRow> nn_sensitivity(const std::string& main_csv, const std::vector<NnVariant>& variants);

// K3 over fields (field_verdicts.hpp) under each variant: reading "nn paper"
// (the headline), then "nn <name>" for each variant, in order.
std::vector<ReadingVerdict> nn_field_readings(const std::string& main_csv, const std::vector<NnVariant>& variants,
                                              scenario::FieldMode fields = scenario::FieldMode::Realisations);

// nn_sensitivity.{md,csv} into tables_dir:
// variant,k3_verdict,k3_found,seeds_holding,margin_mean,margin_sd, then
// nn_mean_rmse_<s> and kernels_above_nn_<s> for every scenario s (margin_*
// are nan when no seed was tested, seeds_holding "0 of 0"; margin_sd when
// one was); and
// nn_fields_readings.{md,csv} (nn_field_readings, write_field_readings).
void write_nn_sensitivity(const std::string& main_csv, const std::vector<NnVariant>& variants,
                          const std::string& tables_dir,
                          scenario::FieldMode fields = scenario::FieldMode::Realisations);

}  // namespace safepath::study
