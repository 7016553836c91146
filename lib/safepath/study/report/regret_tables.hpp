#pragma once
// The regret study's tables (regret_summary.hpp): each kernel's plans scored on
// the truth at the checkpoints, claim R1 and its readings.
#include <string>
#include <vector>

#include "safepath/study/analysis/regret_summary.hpp"

namespace safepath::study {

// data_dir: kernel_regret_summary.csv (per scenario, kernel, alpha, turn,
// planner and phase over seeds: safe plans' relative regret mean/min/max, the
// unsafe and unsolved rates, unsafe metres; the figures' input); tables_dir:
// kernel_regret.md (rankings safety first beside RMSE per checkpoint with the
// rank correlation, R1, how much survey is enough), regret_claims.{md,csv},
// regret_robustness.csv (R1 under every tie rule) and kernel_compare.md (the
// kernels ranked on safety, then regret, beside RMSE, with seed spreads; then
// the first kernel paired with each other over fields, study/analysis/kernel_paired.hpp,
// which also writes tables_dir/kernel_paired.csv and data_dir/kernel_paired_fields.csv).
void write_regret_tables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir,
                         scenario::FieldMode fields = scenario::FieldMode::Realisations);

}  // namespace safepath::study
