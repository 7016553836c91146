#pragma once
// Summaries of the regret study (study/run/kernel_regret.hpp): does a kernel with
// a lower RMSE give a safer path, and after how much survey is the path good
// enough? Read from kernel_regret.csv.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"

namespace safepath::study {

// One row of kernel_regret.csv (read by column name; kernel_regret.hpp says
// what each score is).
struct RegretRow {
  std::string scenario, kernel, planner, phase, status;
  std::string safety;  // "safe", "margin", "unsafe", "unsolved", "no_oracle"
  std::uint64_t seed = 0;
  int turn = 0;
  double alpha = 0, rmse = kNaN, cost = kNaN, regret = kNaN, relative_regret = kNaN, unsafe_m = kNaN,
         margin_m = kNaN, relative_regret_undilated = kNaN;
};
std::vector<RegretRow> read_regret_rows(const std::string& csv);

// How a plan ranks among the kernels' plans for the same scenario, seed and
// checkpoint, safety first: safe plans by relative regret, then plans that
// enter the dilated truth's obstacles (by metres), then plans through a truth
// obstacle (by metres), then no plan: a kernel that fails to deliver a plan
// ranks last, never above one that delivers. Lower is better; equal outcomes tie.
enum class Tier { Safe, Margin, Unsafe, Unsolved };
// Where no plan ranks: last (the headline), or above unsafe plans (a reading
// that counts declining to plan as the safer failure; verdict robustness).
enum class NoPlanRank { Last, AboveUnsafe };
inline constexpr NoPlanRank kNoPlanRank = NoPlanRank::Last;
struct Outcome {
  Tier tier = Tier::Safe;
  int order = 0;       // the tier's place under the NoPlanRank used (lower is better)
  double value = 0.0;  // relative regret, margin metres, unsafe metres, 0
};
// nullopt for a row with nothing to rank (no_oracle).
std::optional<Outcome> outcome_of(const RegretRow& row, NoPlanRank no_plan = kNoPlanRank);
bool same_outcome(const Outcome& a, const Outcome& b);
bool better_outcome(const Outcome& a, const Outcome& b);

// R1's counts over scenario x checkpoint x seed cells where the kernels'
// outcomes differ: the lowest-RMSE kernel's outcome is the best alone (hit),
// shared with another kernel (tie) or not the best (miss).
struct R1Counts {
  std::size_t hits = 0, ties = 0, misses = 0, undecided = 0;  // undecided: every kernel's outcome the same
  double mean_rho = kNaN;  // mean over cells of Spearman's rho(RMSE, outcome rank)
  std::size_t rho_cells = 0;
};
// How R1 counts a tie for the best outcome (the headline counts it as half a
// hit: what a fair coin deciding the tie would give).
enum class TieRule { Half, Miss, Hit, LeftOut };
inline constexpr TieRule kR1TieRule = TieRule::Half;
std::string to_string(TieRule rule);
// The fraction R1 compares with 1/2 under `rule`; NaN without a decided cell.
double r1_fraction(const R1Counts& c, TieRule rule);
// R1's readings: how ties count and where no plan ranks.
struct R1Reading {
  TieRule ties = kR1TieRule;
  NoPlanRank no_plan = kNoPlanRank;
};
std::string to_string(const R1Reading& reading);

// The first checkpoint from which every later value stays below `limit`
// (turns ascending, values aligned); -1 if none.
int first_turn_staying_below(const std::vector<int>& turns, const std::vector<double>& values, double limit);

// R1, "the lowest-RMSE kernel gives the lowest regret", judged on the means
// over seeds and on every seed (study/analysis/claims.hpp), for one alpha, planner and
// phase, over every scenario x checkpoint.
// Cells pool every seed for the headline; each seed's cells give its column.
ClaimCheck check_lowest_rmse_lowest_regret(const std::vector<RegretRow>& rows, double alpha,
                                           const std::string& planner, const std::string& phase,
                                           const R1Reading& reading = {});
// The counts behind it, over the rows of one seed (or every seed: seed 0).
R1Counts count_r1(const std::vector<RegretRow>& rows, double alpha, const std::string& planner,
                  const std::string& phase, std::uint64_t seed = 0, NoPlanRank no_plan = kNoPlanRank);

// R1's rule in every field (study/analysis/field_verdicts.hpp): the score over the
// field's checkpoints (a family's realisation: its seed's; a fixed field: all
// its seeds') above 1/2, ties as half a hit.
std::vector<FieldOutcome> regret_field_outcomes(const std::vector<RegretRow>& rows, double alpha,
                                                const std::string& planner, const std::string& phase,
                                                scenario::FieldMode fields = scenario::FieldMode::Realisations,
                                                const R1Reading& reading = {});
// R1's readings (how ties count, where no plan ranks), the headline first:
// the verdict robustness table's and the verdicts over fields'.
std::vector<R1Reading> r1_readings();

}  // namespace safepath::study
