#pragma once
// The kernel study (paper §II-C/D, docs/design.md §4.2–4.3): for each scenario × kernel
// × seed, run the lawnmower survey turn by turn, update the GP (re-estimating
// hyperparameters on the schedule), predict the whole field and record the
// RMSE against the ground truth. Units of work are resumable and independent,
// so they run on several threads and an interrupted run picks up where it
// stopped; the assembled CSV does not depend on either.
#include <cstdint>
#include <string>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/field/field.hpp"
#include "safepath/gp/inference.hpp"
#include "safepath/core/sweep.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/study/run/kernel_regret.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/run/study_options.hpp"

namespace safepath::study {

// The GP's input coordinates (docs/design.md §4.3, "nn sensitivity"). Raw: the
// field's metre coordinates, as they are (the paper's, via GPML covNNone).
// Centred: centred on the field and divided by half its longer side, so the
// field spans [-1, 1] along it; length hyperparameters start at 10 m in that
// unit (gp::SurveyModelOptions::length_unit_m), so a stationary kernel fits the
// same model either way and only a non-stationary one (nn) changes.
enum class InputFrame { Raw, Centred };
inline const char* to_string(InputFrame f) { return f == InputFrame::Raw ? "raw" : "centred"; }

// The frame's map x' = (x - centre) / unit for a field.
struct FrameMap {
  double cx = 0.0, cy = 0.0, unit = 1.0;
};
FrameMap frame_map(InputFrame frame, const field::Field& f);

// The flags' texts: "raw"/"centred" and a box factor > 1 or "none" (0).
// Anything else: core::InputError naming `flag`, the value and what was expected.
InputFrame parse_input_frame(const std::string& text, const std::string& flag);
double parse_refit_box(const std::string& text, const std::string& flag);

struct KernelStudyConfig {
  std::vector<std::string> scenarios = paper::names(paper::kScenarios);
  std::string scenario_dir = scenario::default_scenario_dir();  // where the ids a-h resolve
  std::vector<std::string> kernels = paper::names(paper::kKernels);
  std::vector<std::uint64_t> seeds{1};
  // Realisations: study seed k runs on realisation k of each family
  // (scenario/family.hpp); Fixed: every seed on the committed grid.
  scenario::FieldMode fields = scenario::FieldMode::Realisations;
  int turns = 0;       // 0 = the whole survey
  int eval_every = 1;  // record a row every N turns (turn 1 and the last always)
  survey::SurveyConfig survey;  // bin_size_m = 0: every sonar sample (with Vecchia inference)
  // The paper's exact GP, or Vecchia (gp/vecchia/vecchia.hpp) with these settings.
  gp::InferenceMethod inference = gp::InferenceMethod::Exact;
  gp::VecchiaOptions vecchia;
  // Re-estimations on at most this many points of their random half (0: the
  // whole half, the paper's method); gp::SurveyModelOptions::max_estimation_points.
  long max_estimation_points = 0;
  // Sensitivity variants of the paper's method (docs/design.md §4.3, nn): the
  // input frame, the refit box (the factor of gp::FitOptions::max_factor; 3 =
  // the paper's +-200 %, 0 = no box) and the exact GP's prediction for every
  // kernel (false: each kernel's own, the local GP of `nn`). The defaults are
  // the paper's and leave every output and the unit store's key as they were.
  InputFrame input_frame = InputFrame::Raw;
  double refit_box = 3.0;
  bool exact_prediction = false;
  int snapshot_turn = 36;  // predicted fields saved after this turn (the paper's Fig. 3) ...
  // The default turn stands for "the last" on a shorter run (--turns 12); a
  // turn given beyond the run is an error, never clamped (issue 32).
  bool snapshot_turn_given = false;
  std::vector<std::string> snapshot_kernels{paper::kAdditiveKernel, "se"};  // ... for these kernels
  // The regret study (study/run/kernel_regret.hpp) at these checkpoints, off
  // with regret_enabled = false.
  bool regret_enabled = true;
  RegretConfig regret;
  std::string out_dir = "reports/data";
  int jobs = 1;
  // OpenBLAS threads per unit (0 = cores / jobs). Results are byte-identical
  // only at equal thread counts (a threaded Cholesky rounds differently), so a
  // sweep fixes it for every unit.
  int gp_threads = 0;
  bool verbose = false;  // a progress line per turn, not only per unit
  core::Sweep sweep;       // every unit, one shard, or a merge of saved units (core/sweep.hpp)
};

// Each field once (core/settings.hpp): the unit key, the manifest.
template <class V, class S>
core::if_settings<S, KernelStudyConfig> describe(V& v, S& c) {
  describe_study_common(v, c);
  v.unit("kernels", c.kernels, "kernel names or expressions");
  v.setting("turns", c.turns, "survey turns (0: all)");
  v.setting("eval_every", c.eval_every, "a row every N turns");
  v.group("survey", c.survey);
  v.setting("inference", c.inference, "exact or vecchia");
  v.group("vecchia", c.vecchia);
  v.setting("max_estimation_points", c.max_estimation_points, "re-estimation subsample (0: the whole half)");
  v.setting("input_frame", c.input_frame, "raw or centred inputs");
  v.setting("refit_box", c.refit_box, "refit box factor (<= 1: none)");
  v.setting("exact_prediction", c.exact_prediction, "every kernel predicts with the exact GP");
  v.setting("snapshot_turn", c.snapshot_turn, "turn of the saved predicted fields");
  v.setting("snapshot_turn_given", c.snapshot_turn_given, "the snapshot turn was asked for");
  v.setting("snapshot_kernels", c.snapshot_kernels, "kernels whose fields are saved");
  v.setting("regret_enabled", c.regret_enabled, "the regret study runs");
  v.group("regret", c.regret);
  v.place("verbose", c.verbose, "a progress line per turn");
}

// Writes into out_dir: kernel_rmse.csv (one row per scenario, kernel, seed and
// recorded turn), kernel_rmse_timing.csv (fit_s, predict_s and a refit's NLML + gradient
// evaluations, fit_evaluations, of the same rows),
// kernel_rmse_summary.csv (mean, min and max over seeds), kernel_regret.csv
// (RegretScorer's rows at the regret checkpoints), kernel_labels.csv (each
// kernel's label for figures), fields/ (snapshots), units/ (resume state).
// Kernels may be any spec (gp/registry.hpp); outputs name them by their
// file-safe spelling ("sum-scale-matern3-scale-matern5"). Returns the number of units computed (not resumed).
// A shard (config.sweep) computes its units only and writes none of these
// CSVs; a merge computes nothing and fails, naming the unit, unless every unit
// is saved under these settings.
int run_kernel_study(const KernelStudyConfig& config);

// The units' keys in the study's fixed order (shard i/N runs every N-th from i).
std::vector<std::string> kernel_study_units(const KernelStudyConfig& config);

// The turns at which a row is recorded: 1, every eval_every-th, and the last.
std::vector<int> recorded_turns(int last_turn, int eval_every);

}  // namespace safepath::study
