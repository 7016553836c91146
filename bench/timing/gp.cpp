// GP timings (Google Benchmark): per kernel the covariance matrix, NLML +
// gradient (n = 250 ... 4000, with big-O fits), the Cholesky (LAPACK on
// OpenBLAS) beside Eigen's LLT and beside the machine's dense matrix-multiply
// rate (OpenBLAS dgemm: the limit), one hyperparameter re-estimation as the
// study runs it, and grid prediction (exact, local, the lattice fast path).
//
// Every case records "flop" (floating-point operations per iteration, where
// defined) and "n"; scripts/timing_table.py turns those into GFLOP/s from the
// real time. The mean + variance predictions at n >= 1000 take minutes and
// only run when SAFEPATH_TIMING_SLOW=1 is set. SAFEPATH_TIMING_KERNELS, a
// comma-separated list of kernel specs (expressions too, gp/registry.hpp),
// replaces the registered kernels for the per-kernel cases; the cases are
// named by the file-safe spelling ("gp/kernel_matrix/sum-scale-se-matern1/250").
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/linalg/lapack.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "safepath/survey/binning.hpp"
#include "timing_data.hpp"

namespace {

using namespace safepath;
using namespace safepath::gp;
using timing::Data;

GaussianProcess make_gp(const std::string& kernel) {
  GaussianProcess gp(make_kernel(kernel), std::log(0.1));
  gp.set_local_neighbours(kernel_info(kernel).local_neighbours);  // as in the study (docs/design.md §4.3)
  return gp;
}

Eigen::MatrixXd covariance(Eigen::Index n) {
  const Data d = timing::uniform_data(n);
  Eigen::MatrixXd Ky = make_kernel("matern5")->K(d.X);
  Ky.diagonal().array() += 0.01;
  return Ky;
}

void set_n(benchmark::State& state, double flop) {
  state.SetComplexityN(state.range(0));
  state.counters["n"] = static_cast<double>(state.range(0));
  if (flop > 0) state.counters["flop"] = flop;
}

double cube(benchmark::State& state) { return std::pow(static_cast<double>(state.range(0)), 3); }

void BM_KernelMatrix(benchmark::State& state, const std::string& kernel) {
  const Data d = timing::uniform_data(state.range(0));
  const auto k = make_kernel(kernel);
  for (auto _ : state) benchmark::DoNotOptimize(k->K(d.X).data());
  set_n(state, 0);
}

void BM_Cholesky(benchmark::State& state) {
  const Eigen::MatrixXd Ky = covariance(state.range(0));
  CholeskyFactor f;
  f.prepare(Ky.rows()) = Ky;  // first touch of the storage outside the timing
  for (auto _ : state) {
    f.prepare(Ky.rows()) = Ky;  // the GP's path: its kept storage, refilled
    benchmark::DoNotOptimize(f.factorize("benchmark"));
  }
  set_n(state, cube(state) / 3);
}

// Eigen's own (single-threaded) LLT, for comparison with LAPACK's.
void BM_CholeskyEigen(benchmark::State& state) {
  const Eigen::MatrixXd Ky = covariance(state.range(0));
  for (auto _ : state) {
    Eigen::LLT<Eigen::MatrixXd> llt(Ky);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
  }
  set_n(state, cube(state) / 3);
}

// Dense C = A B with Eigen's GEMM on one thread, and the same split by column
// panels over gp::threads() (Eigen is built without OpenMP here): the rate of
// this build's own code, not the machine's (that is BM_GemmBlas).
void BM_Gemm(benchmark::State& state, bool all_threads) {
  const Eigen::Index n = state.range(0);
  const Eigen::MatrixXd A = covariance(n), B = A.transpose() * 0.5;
  Eigen::MatrixXd C(n, n);
  const std::size_t panels = all_threads ? static_cast<std::size_t>(threads()) : 1;
  for (auto _ : state) {
    parallel_blocks(panels, [&](std::size_t p) {
      const Eigen::Index c0 = n * static_cast<Eigen::Index>(p) / static_cast<Eigen::Index>(panels);
      const Eigen::Index c1 = n * static_cast<Eigen::Index>(p + 1) / static_cast<Eigen::Index>(panels);
      C.middleCols(c0, c1 - c0).noalias() = A * B.middleCols(c0, c1 - c0);
    });
    benchmark::DoNotOptimize(C.data());
  }
  set_n(state, 2 * cube(state));
  state.counters["threads"] = static_cast<double>(panels);
}

// OpenBLAS's own dgemm on all GP threads: the machine's dense rate, the
// limit the GP's n^3 of linear algebra is measured against.
void BM_GemmBlas(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const Eigen::MatrixXd A = covariance(n), B = A.transpose() * 0.5;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);  // touched outside the timing
  for (auto _ : state) {
    lapack::multiply(A, B, C);
    benchmark::DoNotOptimize(C.data());
  }
  set_n(state, 2 * cube(state));
  state.counters["threads"] = static_cast<double>(lapack::blas_threads());
}

void BM_InverseFromFactor(benchmark::State& state) {
  CholeskyFactor f;
  f.compute(covariance(state.range(0)));
  Eigen::MatrixXd inv;
  inverse_from_factor_lower(f, inv);  // the GP's path reuses this matrix; first touch outside the timing
  for (auto _ : state) {
    inverse_from_factor_lower(f, inv);
    benchmark::DoNotOptimize(inv.data());
  }
  set_n(state, 2 * cube(state) / 3);
}

// The NLML gradient's elementwise contraction sum_ij W_ij dK_ij/dtheta alone.
void BM_GradContract(benchmark::State& state, const std::string& kernel) {
  const Data d = timing::uniform_data(state.range(0));
  const auto k = make_kernel(kernel);
  const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(d.X.rows(), d.X.rows(), 1e-3);
  for (auto _ : state) benchmark::DoNotOptimize(k->grad_contract(d.X, W).data());
  set_n(state, 0);
}

// One evaluation as the optimiser sees it: covariance, factorise, NLML,
// gradient. On scattered points, or on 5 m bins, where a stationary kernel's
// K and contraction go through the offset table (gp/exact/offset_covariance.hpp).
void BM_NlmlGradient(benchmark::State& state, const std::string& kernel, bool bins) {
  const Data d = bins ? timing::lattice_data(state.range(0)) : timing::uniform_data(state.range(0));
  GaussianProcess gp = make_gp(kernel);
  gp.fit(d.X, d.y);
  gp.nlml_gradient();  // first touch of its scratch matrix outside the timing
  const Eigen::VectorXd h = gp.hyper();
  for (auto _ : state) {
    // As an optimiser's evaluation: new hyperparameters refactorise (here the
    // same ones, so every iteration does the same work); a fit() with the same
    // data would only re-solve.
    gp.set_hyper(h);
    benchmark::DoNotOptimize(gp.nlml());
    benchmark::DoNotOptimize(gp.nlml_gradient().data());
  }
  set_n(state, 0);
}

// One re-estimation as the kernel study runs it (docs/design.md §4.3): L-BFGS-B from the
// initial hyperparameters inside the +-200 % box, on the seeded random half of
// the bins of the complete 5 m-binned survey of scenario b (n = 1352).
void BM_HyperFit(benchmark::State& state, const std::string& kernel) {
  const survey::Observations obs = timing::survey_after(100).observations();
  const auto half = random_half(obs.X.rows(), 1);
  const Eigen::MatrixXd X = select_rows(obs.X, half);
  const Eigen::VectorXd y = select_rows(obs.y, half);
  const GaussianProcess gp = make_gp(kernel);
  FitResult r;
  for (auto _ : state) r = fit_hyperparameters(gp, X, y);
  state.SetComplexityN(X.rows());
  state.counters["n"] = static_cast<double>(X.rows());
  state.counters["evaluations"] = r.evaluations;
  state.counters["start_nlml"] = r.start_nlml;
  state.counters["nlml"] = r.nlml;
}

enum class Predict { ExactMean, ExactMeanVar, LocalMean, LatticeMean };

// The 256 x 256 study grid from n observations on the 5 m lattice.
void BM_PredictGrid(benchmark::State& state, const std::string& kernel, Predict how) {
  const Data d = timing::lattice_data(state.range(0));
  const gp::GridGeometry grid = timing::study_grid();
  const Eigen::MatrixXd centres = grid.centers();
  GaussianProcess gp(make_kernel(kernel), std::log(0.1));
  if (how == Predict::LocalMean) gp.set_local_neighbours(10);
  gp.fit(d.X, d.y);
  for (auto _ : state) {
    if (how == Predict::LatticeMean)
      benchmark::DoNotOptimize(gp.predict_grid_mean(grid).data());
    else
      benchmark::DoNotOptimize(gp.predict(centres, how == Predict::ExactMeanVar).mean.data());
  }
  set_n(state, 0);
  state.counters["queries"] = static_cast<double>(centres.rows());
}

using B = benchmark::internal::Benchmark;
// 0.1 s of iterations a case (Google Benchmark sizes its runs up to it, and
// the slow cases run once anyway): enough for these millisecond-scale cases,
// and the table keeps the fastest of --repetitions.
void gp_case(B* b) { b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.1); }
void sizes(B* b) {
  for (int n : {250, 500, 1000, 2000, 4000}) b->Arg(n);
  gp_case(b);
}
// This build's own Eigen kernels, beside OpenBLAS for comparison: their rate
// is flat in n, so n = 4000 (7 s of one-thread GEMM) would repeat n = 2000.
void eigen_sizes(B* b) {
  for (int n : {250, 500, 1000, 2000}) b->Arg(n);
  gp_case(b);
}
void lattice_sizes(B* b) {
  for (int n : {250, 500, 1000, 2000}) b->Arg(n);
  gp_case(b);
}
// Where the offset table is used at all (at n = 250 the pairs are too few).
void bins_sizes(B* b) {
  for (int n : {500, 1000, 2000}) b->Arg(n);
  gp_case(b);
}

// The kernels of the per-kernel cases, by their file-safe names. Runs before
// main, so a bad list is reported here as any driver reports bad input.
std::vector<std::string> timed_kernels() {
  const char* env = std::getenv("SAFEPATH_TIMING_KERNELS");
  if (!env || !*env) return kernel_names();
  try {
    std::vector<std::string> names;
    for (const auto& info : parse_kernel_list(env, "SAFEPATH_TIMING_KERNELS")) names.push_back(info.name);
    return names;
  } catch (const core::InputError& e) {
    std::cerr << "timing: error: " << e.what() << '\n';
    std::exit(2);
  }
}

int register_all() {
  const bool slow = std::getenv("SAFEPATH_TIMING_SLOW") && std::string(std::getenv("SAFEPATH_TIMING_SLOW")) == "1";
  for (const auto& k : timed_kernels()) {
    const auto reg = [&](const std::string& what, auto&&... args) {
      return benchmark::RegisterBenchmark(("gp/" + what + "/" + k).c_str(), args...);
    };
    reg("kernel_matrix", BM_KernelMatrix, k)->Apply(sizes)->Complexity(benchmark::oNSquared);
    reg("grad_contract", BM_GradContract, k)->Apply(sizes)->Complexity(benchmark::oNSquared);
    reg("nlml_gradient", BM_NlmlGradient, k, false)->Apply(sizes)->Complexity(benchmark::oNCubed);
    if (make_kernel(k)->stationary())  // else the same as on scattered points
      reg("nlml_gradient_bins", BM_NlmlGradient, k, true)->Apply(bins_sizes)->Complexity(benchmark::oNCubed);
    reg("hyper_fit", BM_HyperFit, k)->Apply(gp_case);
    reg("predict_exact_mean", BM_PredictGrid, k, Predict::ExactMean)->Apply(lattice_sizes)->Complexity(benchmark::oN);
    if (make_kernel(k)->stationary())  // else predict_grid_mean is predict_exact_mean
      reg("predict_lattice_mean", BM_PredictGrid, k, Predict::LatticeMean)->Apply(lattice_sizes)->Complexity(benchmark::oN);
    auto* var = reg("predict_exact_mean_var", BM_PredictGrid, k, Predict::ExactMeanVar);
    var->Arg(250)->Arg(500);
    if (slow) var->Arg(1000)->Arg(2000);
    var->Apply(gp_case)->Complexity(benchmark::oNSquared);
  }
  for (const char* k : {"nn", "matern_add"})
    benchmark::RegisterBenchmark((std::string("gp/predict_local_mean/") + k).c_str(), BM_PredictGrid, std::string(k),
                                 Predict::LocalMean)
        ->Apply(lattice_sizes)
        ->Complexity(benchmark::oN);
  benchmark::RegisterBenchmark("gp/cholesky", BM_Cholesky)->Apply(sizes)->Complexity(benchmark::oNCubed);
  benchmark::RegisterBenchmark("gp/cholesky_eigen", BM_CholeskyEigen)->Apply(eigen_sizes)->Complexity(benchmark::oNCubed);
  benchmark::RegisterBenchmark("gp/inverse_from_factor", BM_InverseFromFactor)->Apply(sizes)->Complexity(benchmark::oNCubed);
  benchmark::RegisterBenchmark("gp/gemm_1thread", BM_Gemm, false)->Apply(eigen_sizes)->Complexity(benchmark::oNCubed);
  benchmark::RegisterBenchmark("gp/gemm_threads", BM_Gemm, true)->Apply(eigen_sizes)->Complexity(benchmark::oNCubed);
  benchmark::RegisterBenchmark("gp/gemm_blas", BM_GemmBlas)->Apply(sizes)->Complexity(benchmark::oNCubed);
  return 0;
}
const int registered = register_all();

}  // namespace
