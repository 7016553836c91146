// Planner timings on a deterministic synthetic 256 x 256 field: the cost
// field (dilation), A* for each alpha, and RRT* by iteration budget with the
// paper's complexity objective beside OMPL's PathLengthOptimizationObjective
// on the same space and settings (the difference is the cost of the
// complexity integral). RRT* cases report the solution cost as a counter.
#include <benchmark/benchmark.h>

#include <cmath>

#include "field/field.hpp"
#include "plan/astar.hpp"
#include "plan/cost_field.hpp"
#include "plan/rrtstar.hpp"

namespace {

using namespace safepath;

// Three Gaussian blobs on a 0.1 plain and a sharp-edged 0.95 block with a gap
// to its north, so both planners have a real choice to make.
const field::Field& synthetic_field() {
  static const field::Field f = [] {
    field::Field g(256, 256, 1.0);
    for (int r = 0; r < 256; ++r)
      for (int c = 0; c < 256; ++c) {
        const field::Point p = g.cell_center(c, r);
        auto blob = [&](double x, double y, double s, double h) {
          return h * std::exp(-((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y)) / (2 * s * s));
        };
        double v = 0.1 + blob(70, 90, 25, 0.6) + blob(170, 165, 30, 0.5) + blob(200, 60, 15, 0.7);
        if (p.x > 110 && p.x < 150 && p.y > 30 && p.y < 200) v = 0.95;
        g.at(c, r) = std::min(1.0, v);
      }
    return g;
  }();
  return f;
}

const plan::CostField& synthetic_cost() {
  static const plan::CostField cf(synthetic_field(), 5.0, 0.9);
  return cf;
}

constexpr double kAlphas[] = {0, 0.25, 0.75, 2, 1000};
const plan::Pose kStart{10, 10, M_PI / 4};
const plan::Pose kGoal{246, 246, M_PI / 4};

void BM_CostField256(benchmark::State& state) {
  const field::Field& f = synthetic_field();
  for (auto _ : state) {
    plan::CostField cf(f, 5.0, 0.9);
    benchmark::DoNotOptimize(cf.obstacle_mask().data());
  }
}
BENCHMARK(BM_CostField256)->Unit(benchmark::kMillisecond);

void BM_AStar256(benchmark::State& state) {
  plan::AStarOptions o;
  o.alpha = kAlphas[state.range(0)];
  o.connectivity = static_cast<int>(state.range(1));
  double cost = 0;
  long expanded = 0;
  for (auto _ : state) {
    const plan::PlanResult r = plan::plan_astar(synthetic_cost(), kStart, kGoal, o);
    cost = r.cost;
    expanded = r.iterations;
  }
  state.counters["alpha"] = o.alpha;
  state.counters["cost"] = cost;
  state.counters["expanded"] = static_cast<double>(expanded);
}
BENCHMARK(BM_AStar256)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {8, 16}})
    ->ArgNames({"alpha_idx", "conn"})
    ->Unit(benchmark::kMillisecond);

void rrt(benchmark::State& state, plan::RrtObjective objective) {
  plan::RrtStarOptions o;  // library defaults: turning radius 15 m, range 60 m, rewire factor 6
  o.alpha = 0.75;
  o.objective = objective;
  o.iterations = static_cast<unsigned>(state.range(0));
  o.seed = 1;
  double cost = NAN;
  for (auto _ : state) {
    const plan::PlanResult r = plan::plan_rrtstar(synthetic_cost(), kStart, kGoal, o);
    cost = r.cost;
  }
  state.counters["cost"] = cost;
  state.counters["iter_per_s"] =
      benchmark::Counter(static_cast<double>(o.iterations) * state.iterations(), benchmark::Counter::kIsRate);
}
void BM_RrtStarComplexity(benchmark::State& state) { rrt(state, plan::RrtObjective::Complexity); }
void BM_RrtStarPathLength(benchmark::State& state) { rrt(state, plan::RrtObjective::PathLength); }
BENCHMARK(BM_RrtStarComplexity)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrtStarPathLength)->Arg(1000)->Arg(2000)->Arg(5000)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
