#include "gp/gp_model.hpp"

#include <chrono>

#include "gp/registry.hpp"

namespace safepath::gp {

GpModel::GpModel(const std::string& kernel_name, GpModelOptions options)
    : options_(std::move(options)), gp_(make_kernel(kernel_name), options_.initial_log_sn) {
  if (!options_.schedule) options_.schedule = std::make_shared<EveryFourthTurn>();
  const int k = options_.local_neighbours < 0 ? (kernel_name == "nn" ? 10 : 0) : options_.local_neighbours;
  gp_.set_local_neighbours(k);
}

TurnUpdate GpModel::update(int turn, const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const auto t0 = std::chrono::steady_clock::now();
  TurnUpdate u;
  u.turn = turn;
  if (options_.schedule->should_refit(turn) && X.rows() >= 2) {
    // A different, reproducible half at every refit.
    const std::uint64_t seed = options_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(turn);
    const auto half = random_half(X.rows(), seed);
    u.fit = fit_hyperparameters(gp_, select_rows(X, half), select_rows(y, half), options_.fit);
    gp_.set_hyper(u.fit.hyper);
    u.refitted = true;
  }
  gp_.fit(X, y);
  u.nlml = gp_.nlml();
  u.hyper = gp_.hyper();
  u.fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return u;
}

}  // namespace safepath::gp
