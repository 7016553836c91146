// Planner timings on a deterministic synthetic 256 x 256 field: the cost
// field (dilation), A* for each alpha, and RRT* by iteration budget with the
// paper's complexity objective beside OMPL's PathLengthOptimizationObjective
// on the same space and settings (the difference is the cost of the
// complexity integral). RRT* cases report the solution cost as a counter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "safepath/core/math.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/field/field.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/rrtstar.hpp"
#include "safepath/study/paper.hpp"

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
  static const plan::CostField cf(synthetic_field(), plan::kDilationRadiusM, plan::kObstacleThreshold);
  return cf;
}

const plan::Pose kStart{10, 10, kPi / 4};
const plan::Pose kGoal{246, 246, kPi / 4};

void BM_CostField256(benchmark::State& state) {
  const field::Field& f = synthetic_field();
  for (auto _ : state) {
    plan::CostField cf(f, plan::kDilationRadiusM, plan::kObstacleThreshold);
    benchmark::DoNotOptimize(cf.obstacle_mask().data());
  }
}

void BM_AStar256(benchmark::State& state, double alpha, int connectivity) {
  plan::AStarOptions o;
  o.alpha = alpha;
  o.connectivity = connectivity;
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

// RRT* by iteration budget; "ms_per_1k" is the time per 1000 iterations.
void BM_RrtStar(benchmark::State& state, plan::RrtObjective objective) {
  plan::RrtStarOptions o;  // library defaults: turning radius 15 m, range 60 m, rewire factor 6
  o.alpha = study::paper::kHeadlineAlpha;
  o.objective = objective;
  o.iterations = static_cast<unsigned>(state.range(0));
  o.seed = 1;
  double cost = kNaN;
  for (auto _ : state) {
    const plan::PlanResult r = plan::plan_rrtstar(synthetic_cost(), kStart, kGoal, o);
    cost = r.cost;
  }
  state.SetComplexityN(state.range(0));
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["cost"] = cost;
  state.counters["iterations_per_run"] = static_cast<double>(o.iterations);
}

std::string alpha_text(double a) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", a);
  return buf;
}

int register_all() {
  benchmark::RegisterBenchmark("plan/cost_field", BM_CostField256)->Unit(benchmark::kMillisecond);
  for (int conn : {8, 16})
    for (double a : study::paper::kAlphas)
      benchmark::RegisterBenchmark(("plan/astar/conn" + std::to_string(conn) + "/alpha" + alpha_text(a)).c_str(),
                                   BM_AStar256, a, conn)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
  const std::pair<const char*, plan::RrtObjective> objectives[] = {{"complexity", plan::RrtObjective::Complexity},
                                                                   {"path_length", plan::RrtObjective::PathLength}};
  for (const auto& [name, objective] : objectives)
    benchmark::RegisterBenchmark((std::string("plan/rrtstar_") + name).c_str(), BM_RrtStar, objective)
        ->Arg(1000)
        ->Arg(2000)
        ->Arg(4000)
        ->Arg(8000)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->Complexity(benchmark::oNLogN);
  return 0;
}
const int registered = register_all();

}  // namespace
