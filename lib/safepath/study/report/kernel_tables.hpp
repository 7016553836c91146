#pragma once
// The kernel study's tables: the RMSE summary and ranking with the kernel
// claims (kernel_ranking.hpp), and the paired comparison of a candidate kernel
// with the baselines (kernel_paired.hpp).
#include <string>
#include <vector>

#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"

namespace safepath::study {

// scenario,kernel,turn,n_seeds,rmse_mean,rmse_min,rmse_max (for the figures).
void write_kernel_summary(const std::string& rmse_csv, const std::string& summary_csv);

// kernel_ranking.{md,csv}, kernel_claims.{md,csv}, kernel_fields{.md,.csv,_outcomes.csv}
// and kernel_robustness.csv into `tables_dir`.
void write_kernel_tables(const std::string& rmse_csv, const std::string& tables_dir,
                         scenario::FieldMode fields = scenario::FieldMode::Realisations);

// tables_dir/kernel_paired.csv (one row per baseline and quantity) and
// data_dir/kernel_paired_fields.csv (the differences against each
// quantity's best baseline, scripts/plot_paired.gp's input); returns the
// section of kernel_compare.md. `regret` are the rows of `regret_csv`
// (kernel_regret.csv); the RMSE comes from the kernel_rmse.csv beside it,
// and without that file the section compares outcomes only and says so.
// With one kernel the section says there is no baseline and the CSVs hold
// their headers only.
std::string write_paired_comparison(const std::string& regret_csv, const std::vector<RegretRow>& regret,
                                    const PlanSetting& setting, const std::string& data_dir,
                                    const std::string& tables_dir, FieldMode fields = FieldMode::Realisations);

}  // namespace safepath::study
