// GP timings (Google Benchmark): kernel matrix, Cholesky, NLML + gradient and
// prediction of a full 256 x 256 grid for every kernel at n = 500 ... 4000.
// Data: uniform points on the 256 m field, a step-plus-wave target.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "gp/gaussian_process.hpp"
#include "gp/registry.hpp"

namespace {

using namespace safepath::gp;

struct Data {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
};

Data make_data(Eigen::Index n) {
  std::mt19937_64 rng(2024);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Data d{Eigen::MatrixXd(n, 2), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    d.X(i, 0) = 256.0 * u();
    d.X(i, 1) = 256.0 * u();
    d.y[i] = 0.6 * (d.X(i, 0) > 128.0) + 0.2 * (1.0 + std::sin(d.X(i, 1) / 15.0)) + 0.05 * (u() - 0.5);
  }
  return d;
}

Eigen::MatrixXd grid_centres() {
  Eigen::MatrixXd g(256 * 256, 2);
  for (int r = 0; r < 256; ++r)
    for (int c = 0; c < 256; ++c) g.row(r * 256 + c) << c + 0.5, r + 0.5;
  return g;
}

GaussianProcess make_gp(const std::string& kernel) {
  GaussianProcess gp(make_kernel(kernel), std::log(0.1));
  if (kernel == "nn") gp.set_local_neighbours(10);  // as in the study (SPEC 4.3)
  return gp;
}

void BM_KernelMatrix(benchmark::State& state, const std::string& kernel) {
  const Data d = make_data(state.range(0));
  const auto k = make_kernel(kernel);
  for (auto _ : state) benchmark::DoNotOptimize(k->K(d.X).data());
}

void BM_Cholesky(benchmark::State& state) {
  const Data d = make_data(state.range(0));
  Eigen::MatrixXd Ky = make_kernel("matern5")->K(d.X);
  Ky.diagonal().array() += 0.01;
  for (auto _ : state) {
    CholeskyFactor f;
    benchmark::DoNotOptimize(f.compute(Ky));
  }
}

// Eigen's own (single-threaded) LLT, for comparison with the blocked one.
void BM_CholeskyEigen(benchmark::State& state) {
  const Data d = make_data(state.range(0));
  Eigen::MatrixXd Ky = make_kernel("matern5")->K(d.X);
  Ky.diagonal().array() += 0.01;
  for (auto _ : state) {
    Eigen::LLT<Eigen::MatrixXd> llt(Ky);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
  }
}

void BM_InverseFromFactor(benchmark::State& state) {
  const Data d = make_data(state.range(0));
  Eigen::MatrixXd Ky = make_kernel("matern5")->K(d.X);
  Ky.diagonal().array() += 0.01;
  CholeskyFactor f;
  f.compute(Ky);
  for (auto _ : state) benchmark::DoNotOptimize(inverse_from_factor_lower(f).data());
}

// The NLML gradient's elementwise contraction sum_ij W_ij dK_ij/dtheta alone.
void BM_GradContract(benchmark::State& state, const std::string& kernel) {
  const Data d = make_data(state.range(0));
  const auto k = make_kernel(kernel);
  const Eigen::MatrixXd W = Eigen::MatrixXd::Constant(d.X.rows(), d.X.rows(), 1e-3);
  for (auto _ : state) benchmark::DoNotOptimize(k->grad_contract(d.X, W).data());
}

// One evaluation as the optimiser sees it: factorise, NLML, gradient.
void BM_NlmlGradient(benchmark::State& state, const std::string& kernel) {
  const Data d = make_data(state.range(0));
  GaussianProcess gp = make_gp(kernel);
  for (auto _ : state) {
    gp.fit(d.X, d.y);
    benchmark::DoNotOptimize(gp.nlml());
    benchmark::DoNotOptimize(gp.nlml_gradient().data());
  }
}

void BM_PredictGrid(benchmark::State& state, const std::string& kernel, bool variance) {
  const Data d = make_data(state.range(0));
  const Eigen::MatrixXd grid = grid_centres();
  GaussianProcess gp = make_gp(kernel);
  gp.fit(d.X, d.y);
  for (auto _ : state) benchmark::DoNotOptimize(gp.predict(grid, variance).mean.data());
  state.counters["queries"] = static_cast<double>(grid.rows());
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {500, 1000, 2000, 4000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}

int register_all() {
  for (const auto& k : kernel_names()) {
    benchmark::RegisterBenchmark(("gp/kernel_matrix/" + k).c_str(), BM_KernelMatrix, k)->Apply(sizes);
    benchmark::RegisterBenchmark(("gp/grad_contract/" + k).c_str(), BM_GradContract, k)->Apply(sizes);
    benchmark::RegisterBenchmark(("gp/nlml_gradient/" + k).c_str(), BM_NlmlGradient, k)->Apply(sizes);
    benchmark::RegisterBenchmark(("gp/predict_grid_mean/" + k).c_str(), BM_PredictGrid, k, false)->Apply(sizes);
    benchmark::RegisterBenchmark(("gp/predict_grid_mean_var/" + k).c_str(), BM_PredictGrid, k, true)->Apply(sizes);
  }
  benchmark::RegisterBenchmark("gp/cholesky", BM_Cholesky)->Apply(sizes);
  benchmark::RegisterBenchmark("gp/cholesky_eigen", BM_CholeskyEigen)->Apply(sizes);
  benchmark::RegisterBenchmark("gp/inverse_from_factor", BM_InverseFromFactor)->Apply(sizes);
  return 0;
}
const int registered = register_all();

}  // namespace
