// Vessel simulator speed: simulated seconds per wall-clock second when
// following a 300 m path (straight 100 m, 180-degree arc at the Dubins radius,
// straight to 300 m), plus the cost of one RK4 step and of the turning circle.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "safepath/field/angles.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;

namespace {

std::vector<field::Point> path_300m(double radius) {
  const double pi = kPi;
  std::vector<field::Point> p;
  for (double x = 0.0; x <= 100.0; x += 1.0) p.push_back({20.0 + x, 40.0});
  const double arc = pi * radius;
  const int n = static_cast<int>(std::ceil(arc));
  for (int i = 1; i <= n; ++i) {
    const double a = pi * i / n;
    p.push_back({120.0 + radius * std::sin(a), 40.0 + radius - radius * std::cos(a)});
  }
  const double rest = 300.0 - 100.0 - arc;
  const field::Point e = p.back();
  for (double s = 1.0; s <= rest; s += 1.0) p.push_back({e.x - s, e.y});
  return p;
}

void BM_FollowPath300m(benchmark::State& state) {
  const vessel::VesselModel model = vessel::default_vessel();
  const auto path = path_300m(vessel::dubins_turning_radius(model));
  double simulated = 0.0;
  for (auto _ : state) {
    const vessel::FollowResult r = vessel::follow_path(model, path);
    benchmark::DoNotOptimize(r.length_m);
    simulated += r.time_s;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_run"] = benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FollowPath300m)->Name("vessel/follow_300m")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Rk4Step(benchmark::State& state) {
  const vessel::VesselModel model = vessel::default_vessel();
  vessel::VesselState s;
  s.u = model.cruise_speed_mps, s.v = 0.05, s.r = 0.02;
  for (auto _ : state) {
    s = vessel::rk4_step(model, s, 30.0, 0.1, 0.05);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Rk4Step)->Name("vessel/rk4_step");

void BM_TurningCircle(benchmark::State& state) {
  const vessel::VesselModel model = vessel::default_vessel();
  for (auto _ : state) benchmark::DoNotOptimize(vessel::minimum_turning_radius(model));
}
BENCHMARK(BM_TurningCircle)->Name("vessel/turning_circle")->Unit(benchmark::kMillisecond);

}  // namespace
