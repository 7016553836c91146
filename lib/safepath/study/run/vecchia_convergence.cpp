#include "safepath/study/run/vecchia_convergence.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"

namespace safepath::study {
namespace {

// One evaluation as an optimiser runs it, timed.
double time_evaluation(gp::Regression& model) {
  const Eigen::VectorXd h = model.hyper();
  const auto t0 = std::chrono::steady_clock::now();
  model.set_hyper(h);
  const Eigen::VectorXd g = model.nlml_gradient();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!g.allFinite()) throw std::runtime_error("non-finite NLML gradient");
  return s;
}

}  // namespace

std::vector<ConvergenceRow> vecchia_convergence(const field::Field& truth, const ConvergenceConfig& cfg) {
  survey::SurveyConfig sc = cfg.survey;
  sc.seed = cfg.seed;
  survey::LawnmowerSurvey sv(truth, sc);
  sv.advance_to(sv.num_legs());
  const survey::Observations obs = sv.observations();
  const gp::GridGeometry grid = gp::grid_of(truth);
  const Eigen::MatrixXd centres = grid.centers();
  const auto half = gp::random_half(obs.X.rows(), cfg.seed);
  std::vector<ConvergenceRow> rows;
  for (const auto& k : cfg.kernels) {
    const std::string name = gp::kernel_info(k, "--kernels").name;
    gp::GaussianProcess exact(gp::make_kernel(k), std::log(0.1));
    const gp::FitResult fit = gp::fit_hyperparameters(exact, gp::select_rows(obs.X, half), gp::select_rows(obs.y, half));
    exact.set_hyper(fit.hyper);
    exact.fit(obs.X, obs.y);
    ConvergenceRow e;
    e.kernel = name;
    e.n = static_cast<long>(obs.X.rows());
    e.nlml = exact.nlml();
    e.jitter = exact.jitter();
    e.rmse = gp::field_rmse(exact.predict(centres, false).mean, truth);
    e.nlml_grad_s = time_evaluation(exact);
    rows.push_back(e);
    for (const int m : cfg.neighbours) {
      gp::VecchiaOptions o;
      o.neighbours = m;
      o.ordering = cfg.ordering;
      o.seed = cfg.seed;
      gp::VecchiaGp v(gp::make_kernel(k), std::log(0.1), o);
      v.set_hyper(fit.hyper);
      v.fit(obs.X, obs.y);
      ConvergenceRow r = e;
      r.m = m;
      r.nlml = v.nlml();
      r.nlml_rel_err = std::abs(r.nlml - e.nlml) / std::abs(e.nlml);
      r.rmse = gp::field_rmse(v.predict(centres, false).mean, truth);
      r.rmse_rel_diff = (r.rmse - e.rmse) / e.rmse;
      r.nlml_grad_s = time_evaluation(v);
      rows.push_back(r);
    }
  }
  return rows;
}

void write_convergence(const std::vector<ConvergenceRow>& rows, const std::string& csv_path, const std::string& md_path) {
  io::CsvWriter csv(csv_path,
                    {"kernel", "n", "m", "nlml", "nlml_rel_err", "rmse", "rmse_rel_diff", "nlml_grad_s", "exact_jitter"});
  std::ostringstream md;
  md << "| kernel | n | m | NLML | NLML error | RMSE | RMSE vs exact | NLML + gradient | exact GP's jitter |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  char buf[256];
  for (const auto& r : rows) {
    csv.row(r.kernel, r.n, r.m, r.nlml, r.nlml_rel_err, r.rmse, r.rmse_rel_diff, r.nlml_grad_s, r.jitter);
    if (r.m == 0)
      std::snprintf(buf, sizeof buf, "| %s | %ld | exact | %.2f | | %.5f | | %.1f ms | %.3g |\n", r.kernel.c_str(), r.n,
                    r.nlml, r.rmse, 1e3 * r.nlml_grad_s, r.jitter);
    else
      std::snprintf(buf, sizeof buf, "| %s | %ld | %d | %.2f | %.3f %% | %.5f | %+.2f %% | %.1f ms | |\n", r.kernel.c_str(),
                    r.n, r.m, r.nlml, 100 * r.nlml_rel_err, r.rmse, 100 * r.rmse_rel_diff, 1e3 * r.nlml_grad_s);
    md << buf;
  }
  csv.commit();
  core::write_file_atomically(md_path, md.str());
}

}  // namespace safepath::study
