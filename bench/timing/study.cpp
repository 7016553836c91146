// One survey turn of the kernel study, end to end, per kernel: the next leg of
// the lawnmower survey of scenario b, binning, the GP update (a hyperparameter
// re-estimation on a random half when the schedule says so, then conditioning
// on all bins), and the predicted mean over the 256 x 256 grid. Turn 36 is a
// refit turn (every fourth) and the paper's Fig. 3 turn; turn 35 is not.
#include <benchmark/benchmark.h>

#include <string>

#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/registry.hpp"
#include "timing_data.hpp"

namespace {

using namespace safepath;

void BM_SurveyTurn(benchmark::State& state, const std::string& kernel, int turn) {
  const survey::LawnmowerSurvey& before = timing::survey_after(turn - 1);
  const gp::GridGeometry grid = timing::study_grid();
  long n = 0;
  int evaluations = 0;
  for (auto _ : state) {
    survey::LawnmowerSurvey sv = before;
    sv.advance();
    const survey::Observations obs = sv.observations();
    gp::SurveyModel model(kernel);
    const gp::TurnUpdate u = model.update(turn, obs.X, obs.y);
    benchmark::DoNotOptimize(model.predict_grid_mean(grid).data());
    n = static_cast<long>(obs.size());
    evaluations = u.refitted ? u.fit.evaluations : 0;
  }
  state.counters["n"] = static_cast<double>(n);
  state.counters["evaluations"] = evaluations;
}

int register_all() {
  for (const auto& k : gp::kernel_names())
    for (int turn : {35, 36})
      benchmark::RegisterBenchmark(("study/survey_turn/" + k + "/turn" + std::to_string(turn)).c_str(), BM_SurveyTurn, k,
                                   turn)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(0.2);
  return 0;
}
const int registered = register_all();

}  // namespace
