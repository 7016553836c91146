#pragma once
// The survey-time GP model of docs/design.md §4.3, as the kernel study drives it: after
// each survey turn, re-estimate the hyperparameters if the schedule says so
// (on a seeded random half of the data, within the +-200 % box), then
// condition on all data with the current hyperparameters; predict the field.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/inference.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/gp/fit/refit_schedule.hpp"

namespace safepath::gp {

struct SurveyModelOptions {
  double initial_log_sn = -2.302585092994045684;  // log 0.1 (kernel's own initial ell = 10, sf = 1)
  // The inputs' length unit in metres (1 = metres). A study that feeds the GP
  // scaled coordinates (say the field's half-extent as the unit) keeps the
  // start of 10 m: every length hyperparameter (a name ending in "log_ell")
  // starts at log(10 m / unit). For a stationary kernel the fit is then the
  // metre fit expressed in the new unit; for `nn` the unit changes the model.
  double length_unit_m = 1.0;
  // The paper's exact GP, or the Vecchia approximation with these settings.
  InferenceMethod inference = InferenceMethod::Exact;
  VecchiaOptions vecchia;
  // Exact inference's neighbours for local prediction: -1 = the kernel's own
  // (kernels.def's local_k, 10 for `nn`; gp::KernelInfo), 0 = exact, k > 0 =
  // k nearest. (Vecchia predicts from its m nearest.)
  int local_neighbours = -1;
  FitOptions fit;                            // max_factor 3 = the 200 % box
  std::uint64_t seed = 1;                    // random halves: seed and turn together
  // At most this many points of the random half go into a re-estimation
  // (0: the whole half, the paper's method). Every point is still conditioned
  // on. A random subset of a random half is a random subset of the data, so
  // the estimate is of the same model, from fewer points; the Vecchia study
  // caps it to bound the cost of a survey of every sonar sample
  // (docs/design.md §4.10).
  Eigen::Index max_estimation_points = 0;
  std::shared_ptr<const RefitSchedule> schedule;  // null = EveryFourthTurn
  // Exact inference, between refits: extend the Cholesky factor by each
  // turn's new bins (O(n^2 k)); false refactorises every turn (O(n^3)), the
  // reference the tests hold the incremental path to.
  bool incremental = true;
  // Exact inference: re-estimations remembered across studies (refit_memo.hpp); none by default.
  RefitMemoUse refit_memo;
};

template <class V, class S>
core::if_settings<S, SurveyModelOptions> describe(V& v, S& c) {
  v.setting("initial_log_sn", c.initial_log_sn, "the noise's start, log");
  v.setting("length_unit_m", c.length_unit_m, "the inputs' length unit, m");
  v.setting("inference", c.inference, "exact or vecchia");
  v.group("vecchia", c.vecchia);
  v.setting("local_neighbours", c.local_neighbours, "-1: the kernel's own, 0: exact, k: k nearest");
  v.group("fit", c.fit);
  v.unit("seed", c.seed, "random halves (the unit's seed)");
  v.setting("max_estimation_points", c.max_estimation_points, "re-estimation subsample (0: the whole half)");
  // The studies set the schedule and the memo; a memo's hit is the fit it remembers.
  v.place("schedule", c.schedule, "null: every fourth turn");
  v.setting("incremental", c.incremental, "extend the Cholesky factor between refits");
  v.place("refit_memo", c.refit_memo, "re-estimations remembered across studies");
}

struct TurnUpdate {
  int turn = 0;
  bool refitted = false;
  FitResult fit;         // meaningful when refitted
  double nlml = 0.0;     // NLML of all data at the current hyperparameters
  Eigen::VectorXd hyper; // [kernel..., log sn] now in use
  double fit_seconds = 0.0;  // hyperparameter estimation + conditioning
};

class SurveyModel {
 public:
  // kernel_name: any kernel spec (gp/registry.hpp), an expression too.
  explicit SurveyModel(const std::string& kernel_name, SurveyModelOptions options = {});

  // After survey turn `turn` with all (binned) observations so far.
  TurnUpdate update(int turn, const Eigen::MatrixXd& X, const Eigen::VectorXd& y);
  // Mean (and, if asked, variances) at the rows of Xs, e.g. Field::cell_centers().
  Prediction predict(const Eigen::MatrixXd& Xs, bool with_variance = false) const { return gp_->predict(Xs, with_variance); }

  // Mean at every cell centre of a grid (fast path for binned survey data).
  Eigen::VectorXd predict_grid_mean(const GridGeometry& grid) const { return gp_->predict_grid_mean(grid); }

  const Regression& regression() const { return *gp_; }
  const RefitSchedule& schedule() const { return *options_.schedule; }
  std::string kernel_name() const { return gp_->kernel().name(); }
  std::vector<std::string> hyper_names() const { return gp_->hyper_names(); }

 private:
  // A refit on the random half, through the memo if there is one; a fit it
  // computed for the memo leaves its key in remember_as.
  FitResult fit_on_half(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, std::string& remember_as) const;
  // The rows of X in conditioning order: the observations the GP already
  // holds, in its order, then the new ones (a permutation of 0..n-1).
  std::vector<Eigen::Index> conditioning_order(const Eigen::MatrixXd& X);

  SurveyModelOptions options_;
  std::unique_ptr<Regression> gp_;
  std::vector<std::pair<double, double>> order_;  // observation positions as the GP holds them
};

}  // namespace safepath::gp
