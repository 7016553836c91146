#pragma once
// Summaries of a kernel study: mean/min/max RMSE over seeds per turn, the
// kernel ranking table, and the paper's kernel claims (docs/design.md §4.7 item 8, K1–K4)
// set beside what the run found.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"

namespace safepath::study {

struct RmseRecord {
  std::string scenario, kernel;
  std::uint64_t seed = 0;
  int turn = 0;
  double rmse = 0.0;
};

// Reads the rows of a kernel_rmse.csv (InputError naming the file otherwise).
std::vector<RmseRecord> read_kernel_rmse(const std::string& csv_path);

// The readings the suite chose where the paper's words leave room. Each sets
// its claim's headline reading (the claims table's); kernel_robustness()
// judges the claim again under the alternatives of docs/design.md §4.7.
//
// K2: which kernels "the Matérn kernels" are, and whether each of them must
// beat SE in a scenario or the best of them suffices.
struct MaternClass {
  bool with_additive = false;  // matern_add counts among them
  bool every = true;           // each member below SE (else: the lowest member)
  constexpr bool operator==(const MaternClass& o) const { return with_additive == o.with_additive && every == o.every; }
};
inline constexpr MaternClass kK2Reading{false, true};  // matern3 and matern5, both below SE
// K4: "early turns" are turns 1 to kK4EarlyTurn (the last recorded turn up to it).
inline constexpr int kK4EarlyTurn = 12;
inline constexpr int kToLastTurn = std::numeric_limits<int>::max();  // an early window to the last recorded turn

struct KernelScore {
  std::string scenario, kernel;
  double final_rmse = 0.0;  // at the last recorded turn, mean over seeds
  double mean_rmse = 0.0;   // over all recorded turns (the area under the curve / turns)
  double early_drop = 0.0;  // relative fall of the RMSE from turn 1 to the early turn (or the last before it)
  // Spread over seeds of each seed's own final and mean RMSE (sd with n − 1; NaN with one seed).
  int n_seeds = 0;
  double final_rmse_sd = kNaN, mean_rmse_sd = kNaN;
};

// One score per scenario × kernel, in the order they first appear in `records`;
// early_drop runs to the last recorded turn up to `early_turn`.
std::vector<KernelScore> score_kernels(const std::vector<RmseRecord>& records, int early_turn = kK4EarlyTurn);

// Each scenario's scores, best mean RMSE first (ties in the scores' order),
// scenarios in the order they first appear.
struct ScenarioRanking {
  std::string scenario;
  std::vector<KernelScore> ranked;
};
std::vector<ScenarioRanking> rank_by_scenario(const std::vector<KernelScore>& scores);

// The scores' kernels in the order they first appear.
std::vector<std::string> kernels_of(const std::vector<KernelScore>& scores);

// K1–K4, each judged on the means over seeds and on every seed alone.
std::vector<ClaimCheck> check_kernel_claims(const std::vector<RmseRecord>& records);

// K1–K4's rules in every field (study/analysis/field_verdicts.hpp): a family's
// realisation per seed, a fixed field over its seeds' mean; K1 and K2 count d
// as their exception, K3 b and d, K4 leaves d out.
std::vector<FieldOutcome> kernel_field_outcomes(const std::vector<RmseRecord>& records,
                                               scenario::FieldMode fields = scenario::FieldMode::Realisations);

// K2 and K4 on the means over seeds under each of their readings, the headline
// reading among them (tables/kernel_robustness.csv).
std::vector<ReadingVerdict> kernel_robustness(const std::vector<RmseRecord>& records);
// The same readings of K2 and K4 applied to their verdicts over fields
// (kernel_field_outcomes; tables/kernel_fields_readings.csv).
std::vector<ReadingVerdict> kernel_field_readings(const std::vector<RmseRecord>& records,
                                                  scenario::FieldMode fields = scenario::FieldMode::Realisations);

}  // namespace safepath::study
