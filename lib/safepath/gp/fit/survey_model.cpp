#include "safepath/gp/fit/survey_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <map>
#include <utility>

#include "safepath/core/seeds.hpp"
#include "safepath/gp/registry.hpp"

namespace safepath::gp {

SurveyModel::SurveyModel(const std::string& kernel_name, SurveyModelOptions options) : options_(std::move(options)) {
  if (!options_.schedule) options_.schedule = std::make_shared<EveryFourthTurn>();
  InferenceOptions inference;
  inference.method = options_.inference;
  inference.vecchia = options_.vecchia;
  inference.local_neighbours =
      options_.local_neighbours < 0 ? kernel_info(kernel_name).local_neighbours : options_.local_neighbours;
  gp_ = make_regression(make_kernel(kernel_name), options_.initial_log_sn, inference);
  if (options_.length_unit_m != 1.0) {
    if (!(options_.length_unit_m > 0.0) || !std::isfinite(options_.length_unit_m))
      throw std::invalid_argument("SurveyModel: length_unit_m must be positive and finite");
    Eigen::VectorXd h = gp_->hyper();
    const std::vector<std::string> names = gp_->hyper_names();
    const std::string suffix = "log_ell";
    for (Eigen::Index i = 0; i < h.size(); ++i) {
      const std::string& n = names[static_cast<std::size_t>(i)];
      if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        h[i] -= std::log(options_.length_unit_m);
    }
    gp_->set_hyper(h);
  }
}

TurnUpdate SurveyModel::update(int turn, const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const auto t0 = std::chrono::steady_clock::now();
  TurnUpdate u;
  u.turn = turn;
  std::string remember_as;  // a computed fit's memo key: written after the timing
  if (options_.schedule->should_refit(turn) && X.rows() >= 2) {
    // A different, reproducible half at every refit.
    const std::uint64_t seed = seeds::refit_subsample(options_.seed, turn);
    const Eigen::Index cap = options_.max_estimation_points;
    if (cap < 0) throw std::invalid_argument("SurveyModel: max_estimation_points must be >= 0");
    const Eigen::Index half_size = std::max<Eigen::Index>(1, X.rows() / 2);
    const auto half = cap > 0 && half_size > cap ? random_subset(X.rows(), cap, seed) : random_half(X.rows(), seed);
    u.fit = fit_on_half(select_rows(X, half), select_rows(y, half), remember_as);
    // New hyperparameters: the next fit factorises afresh, in the survey's order.
    gp_->forget_data();
    order_.clear();
    gp_->set_hyper(u.fit.hyper);
    u.refitted = true;
  }
  if (options_.inference == InferenceMethod::Vecchia) {
    gp_->fit(X, y);  // orders the data itself
  } else {
    if (!options_.incremental) {
      gp_->forget_data();
      order_.clear();
    }
    // Earlier observations first, in the order the GP holds them, so that it
    // extends its factor by this turn's new bins instead of refactorising.
    const std::vector<Eigen::Index> rows = conditioning_order(X);
    gp_->fit(select_rows(X, rows), select_rows(y, rows));
  }
  u.nlml = gp_->nlml();
  u.hyper = gp_->hyper();
  u.fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!remember_as.empty()) options_.refit_memo.memo->remember(remember_as, u.fit);
  return u;
}

FitResult SurveyModel::fit_on_half(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, std::string& remember_as) const {
  const RefitMemoUse& m = options_.refit_memo;
  if (!m.memo || options_.inference != InferenceMethod::Exact) return fit_hyperparameters(*gp_, X, y, options_.fit);
  const std::string key = refit_key(*gp_, X, y, options_.fit);
  if (m.read) {
    auto hit = m.memo->find(key);
    // A hit starts where this fit would (a cheap guard against a misplaced file).
    const Eigen::VectorXd start = gp_->hyper();
    if (hit && hit->start.size() == start.size() && hit->start == start) return *hit;
  }
  remember_as = key;
  return fit_hyperparameters(*gp_, X, y, options_.fit);
}

std::vector<Eigen::Index> SurveyModel::conditioning_order(const Eigen::MatrixXd& X) {
  std::map<std::pair<double, double>, Eigen::Index> row_of;
  for (Eigen::Index i = 0; i < X.rows(); ++i) row_of.emplace(std::make_pair(X(i, 0), X(i, 1)), i);
  std::vector<Eigen::Index> rows;
  rows.reserve(static_cast<std::size_t>(X.rows()));
  std::vector<bool> placed(static_cast<std::size_t>(X.rows()), false);
  for (const auto& p : order_) {
    const auto it = row_of.find(p);
    if (it == row_of.end() || placed[static_cast<std::size_t>(it->second)]) {
      // An observation went away (not a growing survey): start a new order.
      rows.clear();
      std::fill(placed.begin(), placed.end(), false);
      break;
    }
    rows.push_back(it->second);
    placed[static_cast<std::size_t>(it->second)] = true;
  }
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (!placed[static_cast<std::size_t>(i)]) rows.push_back(i);
  order_.clear();
  for (const Eigen::Index i : rows) order_.emplace_back(X(i, 0), X(i, 1));
  return rows;
}

}  // namespace safepath::gp
