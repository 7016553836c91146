// Vecchia GP timings (Google Benchmark) on raw sonar samples, no binning:
// every sample of the complete lawnmower survey of scenario b (256 m, 270 848
// samples) with m = 30 neighbours under the max-min ordering (all but
// nlml_gradient for matern_add only unless SAFEPATH_TIMING_LARGE=1):
//   gp/vecchia/structure/<kernel>      fit(): ordering, neighbour sets, NLML
//   gp/vecchia/nlml_gradient/<kernel>  one evaluation as the optimiser runs it
//   gp/vecchia/hyper_fit/<kernel>      a full re-estimation on all samples
//   gp/vecchia/predict_grid/<kernel>   the mean over the 65 536-cell grid
// and, with SAFEPATH_TIMING_LARGE=1, the growth in n: prefixes (in survey
// order) of the survey of a 1024 m field generated like b, 10 000 samples to
// all of its 4.5 million (gp/vecchia/scaling/{nlml_gradient,structure}/matern3/<n|all>),
// and the prediction of its whole 1024 x 1024 grid (gp/vecchia/scaling/predict_grid).
// The exact GP's NLML + gradient at n = 4000 (gp/nlml_gradient, gp.cpp) runs
// in the same binary, for the comparison docs/design.md §4.10 draws.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <utility>
#include <string>

#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "timing_data.hpp"

namespace {

using namespace safepath;
using namespace safepath::gp;
using timing::Data;

constexpr int kNeighbours = 30;

// Every sonar sample of the complete survey of a side x side m field
// generated like scenario b (1 m cells), in survey order; built once.
const Data& raw_survey(int side) {
  static std::map<int, Data> cache;
  auto it = cache.find(side);
  if (it == cache.end()) {
    const field::Field truth = scenario::generate_scenario('b', side, side, 1.0);
    survey::LawnmowerSurvey sv(truth, survey::SurveyConfig{});
    sv.advance_to(sv.num_legs());
    const auto& s = sv.samples();
    Data d{Eigen::MatrixXd(static_cast<Eigen::Index>(s.size()), 2), Eigen::VectorXd(static_cast<Eigen::Index>(s.size()))};
    for (std::size_t i = 0; i < s.size(); ++i) {
      d.X(static_cast<Eigen::Index>(i), 0) = s[i].x;
      d.X(static_cast<Eigen::Index>(i), 1) = s[i].y;
      d.y[static_cast<Eigen::Index>(i)] = s[i].value;
    }
    it = cache.emplace(side, std::move(d)).first;
  }
  return it->second;
}

// The first n samples (0 = all).
Data prefix(const Data& d, Eigen::Index n) {
  if (n <= 0 || n >= d.X.rows()) return d;
  return Data{d.X.topRows(n), d.y.head(n)};
}

VecchiaGp make_vecchia(const std::string& kernel) {
  VecchiaOptions o;
  o.neighbours = kNeighbours;
  return VecchiaGp(make_kernel(kernel), std::log(0.1), o);
}

void counters(benchmark::State& state, Eigen::Index n) {
  state.SetComplexityN(n);
  state.counters["n"] = static_cast<double>(n);
  state.counters["m"] = kNeighbours;
}

void BM_Structure(benchmark::State& state, const std::string& kernel, int side, Eigen::Index n) {
  const Data d = prefix(raw_survey(side), n);
  VecchiaGp v = make_vecchia(kernel);
  for (auto _ : state) {
    v.fit(d.X, d.y);
    benchmark::DoNotOptimize(v.nlml());
  }
  counters(state, d.X.rows());
}

// A model fitted on the first n samples (0 = all) under `kernel`. The ordering
// and conditioning sets depend on the points only: they are built once per
// survey prefix and shared by every kernel's model (setup, not timed).
// Only the last prefix's structure is kept: the cases run prefix by prefix,
// and the large ones (up to 4.5 M samples) must not pile up in memory.
VecchiaGp fitted_vecchia(const std::string& kernel, int side, Eigen::Index n) {
  static std::pair<int, Eigen::Index> key{-1, -1};
  static std::unique_ptr<VecchiaGp> structure;
  if (!structure || key != std::make_pair(side, n)) {
    structure.reset();
    const Data d = prefix(raw_survey(side), n);
    auto v = std::make_unique<VecchiaGp>(make_vecchia(kernel));
    v->fit(d.X, d.y);
    structure = std::move(v);
    key = {side, n};
  }
  return structure->with_kernel(make_kernel(kernel), std::log(0.1));
}

void BM_NlmlGradient(benchmark::State& state, const std::string& kernel, int side, Eigen::Index n) {
  VecchiaGp v = fitted_vecchia(kernel, side, n);
  const Eigen::VectorXd h = v.hyper();
  for (auto _ : state) {
    v.set_hyper(h);  // as an optimiser's evaluation: NLML and gradient in one pass
    benchmark::DoNotOptimize(v.nlml_gradient().data());
  }
  counters(state, v.size());
}

void BM_HyperFit(benchmark::State& state, const std::string& kernel) {
  const Data& d = raw_survey(256);
  const VecchiaGp v = make_vecchia(kernel);
  FitResult r;
  for (auto _ : state) r = fit_hyperparameters(v, d.X, d.y);
  counters(state, d.X.rows());
  state.counters["evaluations"] = r.evaluations;
  state.counters["start_nlml"] = r.start_nlml;
  state.counters["nlml"] = r.nlml;
}

void BM_PredictGrid(benchmark::State& state, const std::string& kernel, int side) {
  const Eigen::MatrixXd centres = gp::GridGeometry{side, side, 1.0, 0.0, 0.0}.centers();
  const VecchiaGp v = fitted_vecchia(kernel, side, 0);
  for (auto _ : state) benchmark::DoNotOptimize(v.predict(centres, false).mean.data());
  counters(state, v.size());
  state.counters["queries"] = static_cast<double>(centres.rows());
}

using B = benchmark::internal::Benchmark;
void once(B* b) { b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1); }
void repeated(B* b) { b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0); }
// The whole survey, half a second or more per iteration: a fixed count, since
// Google Benchmark's trial run to size a minimum time would be one more, discarded.
void whole_survey(B* b) { b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3); }

int register_all() {
  const char* large = std::getenv("SAFEPATH_TIMING_LARGE");
  const bool all = large && std::string(large) == "1";
  for (const auto& k : kernel_names()) {
    const auto reg = [&](const std::string& what, auto&&... args) {
      return benchmark::RegisterBenchmark(("gp/vecchia/" + what + "/" + k).c_str(), args...);
    };
    // Every kernel's evaluation (beside the exact GP's, per kernel); the rest
    // for the paper's preferred kernel, and for all with SAFEPATH_TIMING_LARGE=1.
    reg("nlml_gradient", BM_NlmlGradient, k, 256, Eigen::Index{0})->Apply(whole_survey);
    if (!all && k != "matern_add") continue;
    reg("structure", BM_Structure, k, 256, Eigen::Index{0})->Apply(once);
    reg("hyper_fit", BM_HyperFit, k)->Apply(once);
    reg("predict_grid", BM_PredictGrid, k, 256)->Apply(whole_survey);
  }
  if (all) {
    const std::string k = "matern3";
    for (const Eigen::Index n : {10000, 40000, 160000, 640000, 2560000, 0}) {
      const std::string size = n > 0 ? std::to_string(n) : "all";
      benchmark::RegisterBenchmark(("gp/vecchia/scaling/nlml_gradient/" + k + "/" + size).c_str(), BM_NlmlGradient, k,
                                   1024, n)
          ->Apply(repeated);
      benchmark::RegisterBenchmark(("gp/vecchia/scaling/structure/" + k + "/" + size).c_str(), BM_Structure, k, 1024, n)
          ->Apply(once);
    }
    // The whole 1024 m grid (1 048 576 cells) from the whole survey.
    benchmark::RegisterBenchmark(("gp/vecchia/scaling/predict_grid/" + k + "/all").c_str(), BM_PredictGrid, k, 1024)
        ->Apply(once);
  }
  return 0;
}
const int registered = register_all();

}  // namespace
