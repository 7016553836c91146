// gp_fit: one GP regression from CSV files, exact or Vecchia, for checking
// the GP against other implementations and for timing. Reads training data (x, y, value), a kernel
// and its log hyperparameters (or estimates them), writes the NLML, its
// gradient and the hyperparameters (fit.csv) and predictions at query points
// (predictions.csv), each atomically.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/inference.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"

using namespace safepath;

namespace {

Eigen::MatrixXd to_matrix(const io::NumericTable& t, std::size_t cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < cols; ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = t.rows[r][c];
  return m;
}

io::NumericTable read_table(const std::string& path, std::size_t width, const std::string& layout) {
  io::NumericTable t = io::read_numeric_csv(path, io::Header::Auto, width);
  if (t.rows.empty()) throw core::InputError(path, "rows", "at least one data row (" + layout + ")");
  if (t.width() != width)
    throw core::InputError(path, "columns", std::to_string(width) + " (" + layout + "), found " + std::to_string(t.width()));
  return t;
}

Eigen::VectorXd parse_hyper(const std::string& text, const gp::Regression& gp) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v))
      throw core::InputError("--hyp", "value '" + cell + "'", "a finite number (log scale)");
    values.push_back(v);
  }
  std::string names;
  for (const auto& n : gp.hyper_names()) names += (names.empty() ? "" : ", ") + n;
  if (static_cast<int>(values.size()) != gp.num_hyper())
    throw core::InputError("--hyp", "count", std::to_string(gp.num_hyper()) + " values for kernel '" + gp.kernel().name() +
                                               "' (" + names + "), found " + std::to_string(values.size()));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

int main(int argc, char** argv) {
  return app::guarded_main("gp_fit", [&]() -> int {
    std::string train_path, query_path, kernel_name = study::paper::kAdditiveKernel, hyp_text, out_dir = "out/gp_fit";
    app::InferenceFlags inference_flags;
    bool optimize = false, list_kernels = false;
    double max_factor = 0.0;
    int local_k = 0, threads = 0, time_repeats = 0;
    std::string known;
    for (const auto& n : gp::kernel_names()) known += (known.empty() ? "" : ", ") + n;

    CLI::App app{"GP regression, exact or Vecchia (GPML conventions: zero mean, Gaussian noise, log hyperparameters), "
                 "on a CSV of observations. Writes <out>/fit.csv (key,value: hyperparameters, nlml, its gradient) and "
                 "<out>/predictions.csv (x_m, y_m, mean, var_latent, var_noisy)."};
    app.add_option("--train", train_path, "training CSV with columns x, y, value (metres; header line optional); required");
    app.add_option("--kernel", kernel_name,
                   "kernel: one of " + known + ", or an expression of them, e.g. sum(scale(matern3),scale(matern5)) "
                   "or prod(scale(se),matern1) (README, Add a kernel)")
        ->capture_default_str();
    app.add_flag("--list-kernels", list_kernels,
                 "print the registered kernels (or with --kernel, that one) as CSV: name, label, local_k, stationary, "
                 "structure, hyperparameters; then exit");
    app.add_option("--hyp", hyp_text,
                   "comma-separated log hyperparameters, the kernel's in GPML order then log sn "
                   "(default: ell = 10 m, sf = 1, sn = 0.1)");
    app.add_flag("--optimize", optimize, "estimate the hyperparameters by L-BFGS-B on all training data, from --hyp");
    app.add_option("--max-factor", max_factor,
                   "with --optimize: box new in [old/F, F*old] per hyperparameter (3 in docs/design.md §4.3); 0 = no box")
        ->capture_default_str()
        ->check(app::non_negative());
    inference_flags.add_to(app);
    app.add_option("--query", query_path, "query points CSV with columns x, y (header optional); none = no predictions");
    app.add_option("--local-k", local_k,
                   "with --inference exact: predict each query from its k nearest observations only; 0 = all")
        ->capture_default_str()
        ->check(app::whole_in(0, app::kMaxNeighbours));
    app.add_option("--out", out_dir, "output folder")->capture_default_str();
    app.add_option("--threads", threads, "threads for the GP (0 = all cores)")->capture_default_str()->check(app::jobs(0));
    app.add_option("--time-repeats", time_repeats,
                   "time N evaluations of NLML + gradient at the final hyperparameters; the fastest is written as "
                   "nlml_grad_seconds and printed")
        ->capture_default_str()
        ->check(app::whole_in(0, app::kMaxRepeats));
    SAFEPATH_CLI_PARSE(app, argc, argv);
    const gp::KernelInfo kernel = gp::kernel_info(kernel_name, "--kernel");
    if (list_kernels) {
      std::cout << gp::kernels_csv(app.count("--kernel") ? std::vector<gp::KernelInfo>{kernel} : gp::registered_kernels());
      return 0;
    }
    if (train_path.empty()) throw core::InputError("--train", "required", "a training CSV with columns x, y, value");
    gp::InferenceOptions inference = inference_flags.options();
    if (inference.method == gp::InferenceMethod::Vecchia && local_k > 0)
      throw core::InputError("--local-k", "value", "0 with --inference vecchia (it predicts from --neighbours)");
    inference.local_neighbours = local_k;
    gp::set_threads(threads);
    const app::OutputLock lock(out_dir, "gp_fit");

    const io::NumericTable train = read_table(train_path, 3, "x, y, value");
    const Eigen::MatrixXd data = to_matrix(train, 3);
    const Eigen::MatrixXd X = data.leftCols(2);
    const Eigen::VectorXd y = data.col(2);
    Eigen::MatrixXd Xs;
    if (!query_path.empty()) Xs = to_matrix(read_table(query_path, 2, "x, y"), 2);

    const std::unique_ptr<gp::Regression> made = gp::make_regression(gp::make_kernel(kernel_name, "--kernel"), std::log(0.1), inference);
    gp::Regression& model = *made;
    if (!hyp_text.empty()) model.set_hyper(parse_hyper(hyp_text, model));

    // No NaN or Inf leaves gp_fit as a result (issue 32): a stage whose number
    // is not finite (data whose squares overflow, say) is one error line naming
    // the stage and the input, exit 2, and no fit.csv or predictions.csv.
    const std::string run = "kernel " + kernel.name + (optimize ? ", --optimize" : "");
    const auto finite = [&](const std::string& stage, const std::string& what, double v) {
      if (!std::isfinite(v))
        throw core::InputError(train_path, stage + ": " + what + " " + io::format_number(v),
                             "a finite number (" + run + "; values this large or this alike overflow the GP)");
      return v;
    };
    io::CsvWriter fit(out_dir + "/fit.csv", {"key", "value"});
    fit.row("kernel", kernel.name);  // the file-safe spelling: an expression's commas would split the cell
    fit.row("n", static_cast<long>(X.rows()));
    std::string method = model.inference();
    std::replace(method.begin(), method.end(), ',', ';');  // keep the CSV two columns wide
    fit.row("inference", method);
    if (optimize) {
      gp::FitOptions options;
      options.max_factor = max_factor;
      const auto t_fit = std::chrono::steady_clock::now();
      const gp::FitResult r = gp::fit_hyperparameters(model, X, y, options);
      const double fit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_fit).count();
      model.set_hyper(r.hyper);
      finite("estimation", "start_nlml", r.start_nlml);
      for (Eigen::Index i = 0; i < r.hyper.size(); ++i) finite("estimation", "hyperparameter", r.hyper[i]);
      fit.row("start_nlml", r.start_nlml);
      fit.row("evaluations", r.evaluations);
      fit.row("fit_seconds", fit_seconds);  // wall time of the estimation alone (scripts/compare_sklearn.py)
      std::string stop = r.stop;
      std::replace(stop.begin(), stop.end(), ',', ';');  // keep the CSV two columns wide
      fit.row("stop", stop);
    }
    model.fit(X, y);
    const Eigen::VectorXd h = model.hyper();
    const Eigen::VectorXd g = model.nlml_gradient();
    const auto names = model.hyper_names();
    for (std::size_t i = 0; i < names.size(); ++i) fit.row(names[i], finite("fit", names[i], h[static_cast<Eigen::Index>(i)]));
    fit.row("nlml", finite("fit", "nlml", model.nlml()));
    for (std::size_t i = 0; i < names.size(); ++i)
      fit.row("dnlml_" + names[i], finite("fit", "dnlml_" + names[i], g[static_cast<Eigen::Index>(i)]));
    fit.row("jitter", finite("fit", "jitter", model.jitter()));
    if (time_repeats > 0) {
      // One evaluation as an optimiser step runs it. The exact GP starts
      // unfitted, so that fit() factorises afresh (given the same data it
      // would only re-solve), as scikit-learn's evaluation does; Vecchia keeps
      // its ordering and neighbour sets, which do not depend on the
      // hyperparameters, and set_hyper evaluates NLML and gradient in one pass.
      double best = kInf;
      const std::unique_ptr<gp::Regression> timed = model.clone();
      const Eigen::VectorXd at = timed->hyper();
      for (int r = 0; r < time_repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        if (inference.method == gp::InferenceMethod::Exact) {
          timed->forget_data();
          timed->fit(X, y);
          if (dynamic_cast<const gp::GaussianProcess&>(*timed).last_fit_extended())
            throw std::logic_error("timed fit did not factorise");
        } else {
          timed->set_hyper(at);
        }
        const Eigen::VectorXd gr = timed->nlml_gradient();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        for (Eigen::Index i = 0; i < gr.size(); ++i) finite("timing", "dnlml", gr[i]);
      }
      fit.row("nlml_grad_seconds", best);
      std::cout << "nlml_grad_seconds " << io::format_number(best) << '\n';
    }

    if (Xs.rows() > 0) {
      const gp::Prediction p = model.predict(Xs);
      io::CsvWriter pred(out_dir + "/predictions.csv", {"x_m", "y_m", "mean", "var_latent", "var_noisy"});
      for (Eigen::Index i = 0; i < Xs.rows(); ++i)
        pred.row(Xs(i, 0), Xs(i, 1), finite("prediction", "mean", p.mean[i]), finite("prediction", "var_latent", p.var_latent[i]),
                 finite("prediction", "var_noisy", p.var_noisy[i]));
      pred.commit();
    }
    fit.commit();
    return 0;
  });
}
