// Surveys scenario b for twelve turns, fits the additive Matérn GP and plans
// the safest A* path (alpha = 0.75) on its prediction. The scenario comes from
// the installed share/safepath/scenarios (or $SAFEPATH_SCENARIO_DIR).
#include <cstdio>
#include <exception>

#include "safepath/field/field.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/survey/lawnmower.hpp"

int main() try {
  using namespace safepath;
  const scenario::Scenario s = scenario::load_scenario("b");
  survey::LawnmowerSurvey survey(s.truth, survey::SurveyConfig{});
  gp::SurveyModel model("matern_add");
  for (int turn = 1; turn <= 12; ++turn) {
    survey.advance();
    const survey::Observations obs = survey.observations();
    model.update(turn, obs.X, obs.y);
  }
  field::Field predicted = s.truth;
  const Eigen::VectorXd mean = model.predict_grid_mean(
      {predicted.cols(), predicted.rows(), predicted.cell_size(), predicted.x0(), predicted.y0()});
  for (Eigen::Index i = 0; i < mean.size(); ++i) predicted.values()[i] = mean[i];
  const plan::Pose start = s.start, goal = s.goal;
  const plan::PlanResult path = plan::plan_astar(plan::CostField(predicted), start, goal, {0.75});
  std::printf("%s: %d observations, path of %zu points, cost %.3f (%s)\n", s.id.c_str(),
              static_cast<int>(survey.observations().y.size()), path.path.size(), path.cost,
              plan::to_string(path.status).c_str());
  return path.status == plan::PlanStatus::Solved ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "consumer: error: %s\n", e.what());
  return 2;
}
