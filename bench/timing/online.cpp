// The online survey's work after each leg (docs/design.md §4.11), on the
// lawnmower survey of scenario b after 24 turns with the exact GP (matern3 at
// its initial hyperparameters): the joint posterior along the A* plan's
// corridor (the stopping rule's draws, the hot spot of a leg), and the
// strategies' choice of the next leg among the candidates.
#include <benchmark/benchmark.h>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/online/candidates.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"
#include "timing_data.hpp"

namespace {

using namespace safepath;

struct Surveyed {
  survey::Observations data;
  gp::GaussianProcess gp{gp::make_kernel("matern3"), std::log(0.01)};
  field::Field extent;
  plan::Path path;
  Surveyed() : extent(timing::survey_after(24).coverage()) {
    data = timing::survey_after(24).observations();
    gp.fit(data.X, data.y);
    const Eigen::VectorXd m = gp.predict_grid_mean(timing::study_grid());
    field::Field mean = extent;
    for (Eigen::Index i = 0; i < m.size(); ++i) mean.values()[static_cast<std::size_t>(i)] = m[i];
    path = plan::plan_astar(plan::cost_field_from_mean(mean), {10, 10, 0}, {246, 246, 0}, {plan::kHeadlineAlpha, 8}).path;
  }
};

const Surveyed& surveyed() {
  static const Surveyed s;
  return s;
}

void BM_PathPosterior(benchmark::State& state) {
  const Surveyed& s = surveyed();
  online::PosteriorOptions o;
  o.draws = static_cast<int>(state.range(0));
  long points = 0;
  for (auto _ : state) {
    const online::PathPosterior p = online::path_posterior(s.gp, s.data, s.extent, s.path, {}, o);
    benchmark::DoNotOptimize(p.crossing_probability);
    points = static_cast<long>(p.mean.size());
  }
  state.counters["n"] = static_cast<double>(s.data.size());
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_PathPosterior)->Name("online/path_posterior")->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BestLeg(benchmark::State& state) {
  const Surveyed& s = surveyed();
  const online::CandidateSet candidates(s.extent, survey::SurveyConfig{});
  std::vector<double> values(static_cast<std::size_t>(candidates.map.size()), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(candidates.best_gain_per_metre(values, {128, 128}));
  state.counters["candidates"] = static_cast<double>(candidates.legs.size());
}
BENCHMARK(BM_BestLeg)->Name("online/best_leg")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
