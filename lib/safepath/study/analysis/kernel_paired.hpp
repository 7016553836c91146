#pragma once
// A candidate kernel against each baseline, paired over fields
// (docs/design.md §4.8, "Paired over fields"). Does the new kernel beat a
// baseline on field after field, or only on average? Each field (a family
// realisation "a#3", or a fixed field with its seeds averaged:
// scenario/family.hpp) gives one value per kernel for each of two
// quantities, both lower-is-better, so a negative difference candidate −
// baseline favours the candidate:
//
//   final RMSE: the RMSE at the last recorded turn, the model the finished
//     survey hands the planner (a fixed field: the mean over its seeds);
//   outcome: the safety-first outcome of the plans (regret_summary.hpp:
//     safe by relative regret < margin < unsafe < no plan) compared in each
//     cell (scenario × seed × checkpoint) between the two kernels alone: the
//     candidate's rank in the pair minus the baseline's, −1 if the
//     candidate's plan is the better, 0 if the outcomes are equal, +1 if
//     worse, averaged over the field's cells (every checkpoint, and every
//     seed of a fixed field). Ranked in the pair rather than among all the
//     run's kernels, so the difference does not depend on which other
//     kernels ran.
//
// The candidate is the first kernel (the first of --kernels: the studies'
// CSVs list kernels in that order); every other kernel is a baseline. For each
// baseline and quantity: the Wilcoxon signed-rank test over fields
// (study/analysis/stats.hpp) and the fields where the candidate is better, equal or
// worse. Every kernel is also ranked within each field and the ranks averaged
// over fields (for the outcome, on its mean outcome rank among all kernels).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "safepath/study/analysis/stats.hpp"
#include "safepath/study/paper.hpp"

namespace safepath::study {

enum class PairedQuantity { FinalRmse, Outcome };
std::string to_string(PairedQuantity q);  // "final_rmse", "outcome" (the CSVs' spelling)

// The plans the outcome is read from (the comparison page's: A*, α = 0.75, planned).
struct PlanSetting {
  double alpha = paper::kHeadlineAlpha;
  std::string planner = paper::kAStar, phase = "planned";
};

// One field's value of a quantity for each kernel that has one there.
struct FieldValues {
  std::string field, scenario;  // field: scenario::field_label(scenario, seed)
  std::size_t seeds = 0;        // seeds behind the values (1 for a family realisation)
  std::map<std::string, double> by_kernel;
};

// `fields` says what a field is (scenario/family.hpp): under
// FieldMode::Fixed every seed of a family is on its committed grid, so a
// family is one field like any fixed field.
using scenario::FieldMode;

// The RMSE at the last recorded turn of every scenario × seed × kernel,
// averaged per field over its seeds; fields in the order they first appear.
std::vector<FieldValues> final_rmse_by_field(const std::vector<RmseRecord>& rows,
                                             FieldMode fields = FieldMode::Realisations);

// Per field, each kernel's mean outcome rank among every kernel of the cell
// (1 = best; equal outcomes share their mean rank) over the field's cells.
std::vector<FieldValues> outcome_rank_by_field(const std::vector<RegretRow>& rows, const PlanSetting& setting,
                                               FieldMode fields = FieldMode::Realisations);

// One field of a paired comparison.
struct FieldDifference {
  std::string field, scenario;
  std::size_t seeds = 0;
  double candidate = 0, baseline = 0, difference = 0;  // difference = candidate − baseline
};

// The fields where both kernels have a finite final RMSE.
std::vector<FieldDifference> rmse_differences(const std::vector<FieldValues>& rmse, const std::string& candidate,
                                              const std::string& baseline);
// Per field over the cells where both kernels have an outcome: each kernel's
// mean rank in the pair (1 = better, 1.5 = equal, 2 = worse).
std::vector<FieldDifference> outcome_differences(const std::vector<RegretRow>& rows, const PlanSetting& setting,
                                                 const std::string& candidate, const std::string& baseline,
                                                 FieldMode fields = FieldMode::Realisations);

struct PairedTest {
  PairedQuantity quantity = PairedQuantity::FinalRmse;
  std::string baseline;
  std::size_t fields = 0;                        // pairs: fields where both kernels have a value
  std::size_t better = 0, equal = 0, worse = 0;  // fields where the candidate's value is lower, equal, higher
  Interval better_share;                         // Clopper–Pearson 95 % of better / (better + worse)
  WilcoxonResult wilcoxon;                       // on the differences candidate − baseline
  // Fields of one family are not independent: the same test on each
  // cluster's mean difference (a family's fields, or a real raster's: scenario::cluster_of).
  std::size_t clusters = 0;
  WilcoxonResult by_cluster;
};
PairedTest paired_test(PairedQuantity quantity, const std::string& baseline,
                       const std::vector<FieldDifference>& differences);

struct KernelStanding {
  std::string kernel;
  // Means over fields of the kernel's rank within each field (1 = best;
  // ties share their mean rank) and of the field's value itself.
  double rmse_rank = kNaN, rmse = kNaN, outcome_rank = kNaN, outcome = kNaN;
  std::size_t rmse_fields = 0, outcome_fields = 0;
};

struct PairedComparison {
  std::string candidate;               // empty without any kernel
  std::vector<std::string> baselines;  // in the run's order
  std::vector<PairedTest> tests;       // per baseline: final RMSE, then outcome
  std::vector<KernelStanding> standings;  // every kernel, candidate first
  // The baseline with the lowest mean over fields of each quantity (empty
  // without baselines), and the candidate's differences against it.
  std::string best_rmse_baseline, best_outcome_baseline;
  std::vector<FieldDifference> rmse_vs_best, outcome_vs_best;
};

// Kernels in the order they first appear in `rmse`, then in `regret`.
PairedComparison compare_paired(const std::vector<RmseRecord>& rmse, const std::vector<RegretRow>& regret,
                                const PlanSetting& setting, FieldMode fields = FieldMode::Realisations);

}  // namespace safepath::study
