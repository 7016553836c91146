// The online survey (docs/design.md §4.11): the sonar along any leg, the
// flown track, the plan's posterior against hand computation, the stopping
// rule, the strategies and their runner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "safepath/online/belief.hpp"
#include "safepath/online/online_run.hpp"
#include "safepath/online/path_posterior.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::online {
namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

field::Field flat(int n, double value) { return field::Field(n, n, 1.0, 0.0, 0.0, value); }

TEST(OnlineSurvey, TransitsAreFlownAndCountedButNotSensed) {
  const field::Field truth = scenario::generate_scenario('b', 64, 64);
  survey::OnlineSurvey s(truth, survey::SurveyConfig{}, {10, 10});
  s.fly({{40, 10}, {40, 60}});
  EXPECT_DOUBLE_EQ(s.transit_m(), 30.0);
  EXPECT_DOUBLE_EQ(s.sensed_m(), 50.0);
  const std::size_t after_first = s.samples().size();
  for (const auto& p : s.samples()) {  // only the leg's swath: 10-20 m across it, within its ends
    EXPECT_GE(std::abs(p.x - 40), 10 - 1e-9);
    EXPECT_LE(std::abs(p.x - 40), 20 + 1e-9);
    EXPECT_GE(p.y, 10.0);
    EXPECT_LE(p.y, 60.0);
  }
  s.fly({{10, 63}, {60, 63}});  // transit from (40, 60): hypot(30, 3)
  EXPECT_NEAR(s.transit_m(), 30.0 + std::hypot(30.0, 3.0), 1e-12);
  EXPECT_NEAR(s.distance_m(), s.transit_m() + 100.0, 1e-12);
  EXPECT_GT(s.samples().size(), after_first);
  EXPECT_THROW(s.fly({{10, 10}, {80, 10}}), core::InputError);  // leaves the field
}

TEST(OnlineSurvey, AnyHeadingSeesItsSwathAndALegAndItsReverseSeeTheSamePoints) {
  const field::Field truth = scenario::generate_scenario('a', 96, 96);
  const survey::Leg leg{{20, 30}, {70, 65}};
  survey::OnlineSurvey forward(truth, survey::SurveyConfig{}, leg.from), back(truth, survey::SurveyConfig{}, leg.to);
  forward.fly(leg);
  back.fly({leg.to, leg.from});
  const double len = leg.length(), ux = (leg.to.x - leg.from.x) / len, uy = (leg.to.y - leg.from.y) / len;
  std::set<std::pair<double, double>> a, b;
  for (const auto& p : forward.samples()) {
    const double across = std::abs(-(p.x - leg.from.x) * uy + (p.y - leg.from.y) * ux);
    EXPECT_GE(across, 10 - 1e-9);
    EXPECT_LE(across, 20 + 1e-9);
    a.insert({p.x, p.y});
  }
  for (const auto& p : back.samples()) b.insert({p.x, p.y});
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST(OnlineSurvey, TheLawnmowerStrategyFliesTheLawnmowerSurveysLegsAndSeesItsSamples) {
  const field::Field truth = scenario::generate_scenario('c', 64, 64);
  survey::SurveyConfig config;
  config.seed = 7;
  survey::LawnmowerSurvey lawnmower(truth, config);
  survey::OnlineSurvey online(truth, config, lawnmower.leg(0).from);
  for (int k = 0; k < lawnmower.num_legs(); ++k) online.fly(lawnmower.leg(k));
  lawnmower.advance_to(lawnmower.num_legs());
  ASSERT_EQ(online.samples().size(), lawnmower.samples().size());
  for (std::size_t i = 0; i < online.samples().size(); ++i) {
    EXPECT_EQ(online.samples()[i].x, lawnmower.samples()[i].x);
    EXPECT_EQ(online.samples()[i].y, lawnmower.samples()[i].y);
    EXPECT_EQ(online.samples()[i].value, lawnmower.samples()[i].value);  // the same noise stream per leg
  }
  EXPECT_NEAR(online.transit_m(), (lawnmower.num_legs() - 1) * config.lane_spacing_m, 1e-9);
}

TEST(PathPoints, SpacingAndTrapezoidWeightsSumToTheLength) {
  const plan::Path path{{0, 0}, {3, 4}, {3, 4}, {10, 4}};
  const PathPoints p = path_points(path, 2.0);
  EXPECT_DOUBLE_EQ(p.length, 12.0);
  EXPECT_NEAR(p.weight.sum(), 12.0, 1e-12);
  for (Eigen::Index i = 1; i < p.xy.rows(); ++i)
    EXPECT_LE(std::hypot(p.xy(i, 0) - p.xy(i - 1, 0), p.xy(i, 1) - p.xy(i - 1, 1)), 2.0 + 1e-12);
  EXPECT_EQ(p.xy(0, 0), 0.0);
  EXPECT_EQ(p.xy(p.xy.rows() - 1, 0), 10.0);
}

// The path points' step count keeps its 1e-9 slack (plan::segment_steps):
// a path a rounding error longer than 3 spacings gets 3 steps (4 points),
// not 4; a longer one gets the extra step.
TEST(PathPoints, LengthARoundingErrorAboveAWholeNumberOfSpacingsAddsNoStep) {
  EXPECT_EQ(path_points(plan::Path{{0, 0}, {3.0 + 1e-12, 0}}, 1.0).xy.rows(), 4);
  EXPECT_EQ(path_points(plan::Path{{0, 0}, {3.0 + 1e-6, 0}}, 1.0).xy.rows(), 5);
  EXPECT_EQ(path_points(plan::Path{{0, 0}, {0, 0}}, 1.0).xy.rows(), 1);  // no length: one point, no step
}

// One observation y0 at x0: the posterior at x is, by hand,
// mean k(x, x0) y0 / (k0 + sn^2) and variance k0 - k(x, x0)^2 / (k0 + sn^2).
struct OneObservation {
  std::unique_ptr<gp::GaussianProcess> gp;
  survey::Observations data;
  double mean(const field::Point& p) const {
    const gp::Point x(p.x, p.y), x0(data.X(0, 0), data.X(0, 1));
    return gp->kernel().value(x, x0) * data.y[0] / (gp->kernel().value(x, x) + std::exp(2 * gp->log_sn()));
  }
  double sd(const field::Point& p) const {
    const gp::Point x(p.x, p.y), x0(data.X(0, 0), data.X(0, 1));
    const double k = gp->kernel().value(x, x0), k0 = gp->kernel().value(x, x);
    return std::sqrt(k0 - k * k / (k0 + std::exp(2 * gp->log_sn())));
  }
};

OneObservation one_observation(double y0) {
  OneObservation o;
  o.gp = std::make_unique<gp::GaussianProcess>(gp::make_kernel("se"), std::log(0.05));
  o.data.X.resize(1, 2);
  o.data.X << 50, 50;
  o.data.y.resize(1);
  o.data.y << y0;
  o.data.count = {1};
  o.gp->fit(o.data.X, o.data.y);
  return o;
}

TEST(PathPosterior, MatchesTheHandComputedPosteriorOfOneObservation) {
  const OneObservation o = one_observation(1.2);
  // Two path points: one 4 m from the observation, one 300 m away (independent of it and of each other).
  const plan::Path path{{54, 50}, {354, 50}};
  PosteriorOptions opt;
  opt.spacing_m = 1000;  // the two ends only
  opt.reach_m = 0;
  opt.draws = 40000;
  opt.seed = 3;
  const field::Field extent(400, 100, 1.0);
  plan::CostSettings centre_line_only;
  centre_line_only.dilation_m = 0;
  const PathPosterior p = path_posterior(*o.gp, o.data, extent, path, centre_line_only, opt);
  ASSERT_EQ(p.mean.size(), 2);
  const field::Point a{54, 50}, b{354, 50};
  EXPECT_NEAR(p.mean[0], o.mean(a), 1e-12);
  EXPECT_NEAR(p.sd[0], o.sd(a), 1e-9);
  EXPECT_NEAR(p.mean[1], o.mean(b), 1e-12);
  EXPECT_NEAR(p.sd[1], o.sd(b), 1e-9);
  // P(some point > 0.9) = 1 - prod_i Phi((0.9 - m_i) / s_i); 40000 draws: sd of the estimate < 0.0025.
  const double expected = 1 - normal_cdf((0.9 - o.mean(a)) / o.sd(a)) * normal_cdf((0.9 - o.mean(b)) / o.sd(b));
  EXPECT_NEAR(p.crossing_probability, expected, 0.01);
  EXPECT_EQ(p.crossing_probability, p.path_crossing_probability);  // no corridor
  // The stopping rule on it: met only for epsilon above the crossing probability.
  EXPECT_FALSE(rule_met({expected - 0.02, 10.0}, p, 1.0));
  EXPECT_TRUE(rule_met({expected + 0.02, 10.0}, p, 1.0));
  EXPECT_FALSE(rule_met({1.0, 1e-9}, p, 1.0));  // a spread this tight is not met
  // ... and only once enough of the corridor has been sensed.
  EXPECT_FALSE(rule_met({expected + 0.02, 10.0, 0.95}, p, 0.94));
  EXPECT_TRUE(rule_met({expected + 0.02, 10.0, 0.95}, p, 0.95));
  EXPECT_TRUE(rule_met({expected + 0.02, 10.0, 0.0}, p, 0.0));  // the clause off
}

// The corridor's sensed share by hand: a straight path along y = 10.5 on a
// 40 x 20 field, radius 2 m, so the corridor is rows 8-12 (cell centres within
// 2 m) of the columns near the path. Sensed cells: the western half (x < 20)
// of every row; the one-cell reach adds column 20.
TEST(StoppingRule, TheCorridorsSensedShareCountsItsCellsWithinReachOfASample) {
  field::Field coverage(40, 20, 1.0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) coverage.at(c, r) = 1;
  const plan::Path path{{5.5, 10.5}, {34.5, 10.5}};
  // Corridor: columns 4..35 on row 10 (the path's row, x within 2 m of 5.5..34.5: 3.5..36.5),
  // fewer on rows 9/11 and 8/12 at the ends; count by brute force.
  long in = 0, seen = 0;
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 40; ++c) {
      const double x = c + 0.5, y = r + 0.5;
      const double along = std::clamp(x, 5.5, 34.5);
      if (std::hypot(x - along, y - 10.5) > 2.0) continue;
      ++in;
      seen += c <= 20;
    }
  EXPECT_NEAR(corridor_sensed(path, coverage, 2.0), static_cast<double>(seen) / in, 1e-12);
  EXPECT_EQ(corridor_sensed({}, coverage, 2.0), 1.0);
  field::Field none(40, 20, 1.0);
  EXPECT_EQ(corridor_sensed(path, none, 2.0), 0.0);
  EXPECT_THROW(check_rule({0.05, 0.02, 1.5}), core::InputError);
}

TEST(PathPosterior, ConditioningOnTheObservationsWithinReachMatchesAllOfThem) {
  const field::Field truth = scenario::generate_scenario('b', 128, 128);
  survey::LawnmowerSurvey s(truth, survey::SurveyConfig{});
  s.advance_to(12);
  const survey::Observations data = s.observations();
  gp::GaussianProcess gp(gp::make_kernel("matern3"), std::log(0.01));
  gp.fit(data.X, data.y);
  const plan::Path path{{10, 10}, {60, 90}, {118, 118}};
  PosteriorOptions all, near;
  all.reach_m = 0;
  near.reach_m = 20;
  const PathPosterior a = path_posterior(gp, data, truth, path, {}, all), b = path_posterior(gp, data, truth, path, {}, near);
  ASSERT_EQ(a.mean.size(), b.mean.size());
  EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 5e-3);  // complexity is in [0, 1]
  EXPECT_LT((a.sd - b.sd).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(a.crossing_probability, b.crossing_probability, 0.03);
  EXPECT_NEAR(a.cost_mean, b.cost_mean, 1e-3 * a.cost_mean);
}

TEST(PosteriorCovariance, ItsDiagonalIsTheExactGpsVarianceAndItIsSymmetric) {
  const field::Field truth = scenario::generate_scenario('a', 64, 64);
  survey::LawnmowerSurvey s(truth, survey::SurveyConfig{});
  s.advance_to(4);
  const survey::Observations data = s.observations();
  gp::GaussianProcess gp(gp::make_kernel("matern5"), std::log(0.02));
  gp.fit(data.X, data.y);
  Eigen::MatrixXd Xs(5, 2);
  Xs << 3, 4, 10, 10, 30, 50, 60, 2, 33.3, 12.7;
  const Eigen::MatrixXd cov = gp.posterior_covariance(Xs);
  const gp::Prediction p = gp.predict(Xs, true);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(cov(i, i), p.var_latent[i], 1e-10);
  EXPECT_LT((cov - cov.transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

OnlineOptions small_options(const std::string& strategy) {
  OnlineOptions o;
  o.strategy = strategy;
  o.survey.bin_size_m = 10;
  o.posterior.draws = 32;
  o.refit_every_m = 400;
  return o;
}

TEST(OnlineRun, AStrategyHandedTheTruthAsItsBeliefStopsAtOnceWithZeroRegret) {
  // A field with one block off the diagonal: the plan on the truth is the oracle's.
  field::Field truth = flat(64, 0.1);
  for (int r = 40; r < 55; ++r)
    for (int c = 5; c < 20; ++c) truth.at(c, r) = 1.0;
  const plan::Pose start{5, 5, 0}, goal{58, 58, 0};
  for (const std::string strategy : {"path_aware", "variance", "lawnmower_stop"}) {
    KnownField known(truth);
    OnlineOptions o = small_options(strategy);
    o.rule.sensed = 0;  // the belief is handed the truth, not sensed: the corridor clause does not apply
    const OnlineRun run = run_online_survey(truth, start, goal, o, {}, &known);
    ASSERT_EQ(run.steps.size(), 1u) << strategy;
    EXPECT_EQ(run.end, "rule") << strategy;
    EXPECT_TRUE(run.legs.empty()) << strategy;
    EXPECT_EQ(run.steps[0].distance_m, 0.0);
    EXPECT_EQ(run.steps[0].crossing_probability, 0.0);
    const plan::CostField cost(truth, 5.0, 0.9);
    const plan::PlanResult oracle = plan::plan_astar(cost, start, goal, {0.75, 8});
    EXPECT_EQ(plan::astar_path_cost(cost, run.steps[0].path, {0.75, 8}), oracle.cost) << strategy;  // zero regret
  }
}

TEST(OnlineRun, ObeyingTheRuleStopsWhereTheTraceFirstMeetsItWithTheSameSteps) {
  const field::Field truth = scenario::generate_scenario('b', 96, 96);
  const plan::Pose start{8, 8, 0}, goal{88, 88, 0};
  OnlineOptions o = small_options("path_aware");
  o.rule = {0.2, 0.05, 0.5};
  o.budget_m = 1500;
  o.stop_at_rule = false;
  const OnlineRun trace = run_online_survey(truth, start, goal, o);
  o.stop_at_rule = true;
  const OnlineRun stopped = run_online_survey(truth, start, goal, o);
  std::size_t first = 0;
  while (first < trace.steps.size() && !trace.steps[first].rule_met) ++first;
  ASSERT_LT(first, trace.steps.size()) << "the rule never held: the test needs a looser one";
  EXPECT_EQ(stopped.end, "rule");
  ASSERT_EQ(stopped.steps.size(), first + 1);
  for (std::size_t i = 0; i <= first; ++i) {
    EXPECT_EQ(stopped.steps[i].distance_m, trace.steps[i].distance_m);
    EXPECT_EQ(stopped.steps[i].crossing_probability, trace.steps[i].crossing_probability);
    ASSERT_EQ(stopped.steps[i].path.size(), trace.steps[i].path.size());
    for (std::size_t v = 0; v < trace.steps[i].path.size(); ++v) EXPECT_EQ(stopped.steps[i].path[v].x, trace.steps[i].path[v].x);
  }
}

// A strategy outside the registry (as a Python one is): path_aware's choice,
// keeping the mean each view showed it.
class ShownMeans final : public SurveyStrategy {
 public:
  std::optional<survey::Leg> next_leg(const SurveyView& view) override {
    means.push_back(view.mean ? view.mean->values() : std::vector<double>{});
    return inner_->next_leg(view);
  }
  std::vector<std::vector<double>> means;

 private:
  std::unique_ptr<SurveyStrategy> inner_ = make_strategy("path_aware");
};

TEST(OnlineRun, AGivenStrategyFliesAsItsNamedTwinAndIsShownTheMeanThePlanWasMadeOn) {
  const field::Field truth = scenario::generate_scenario('b', 96, 96);
  const plan::Pose start{8, 8, 0}, goal{88, 88, 0};
  OnlineOptions o = small_options("path_aware");
  o.budget_m = 1500;
  const OnlineRun named = run_online_survey(truth, start, goal, o);
  ShownMeans given;
  std::vector<std::vector<double>> stepped;
  const OnlineRun run = run_online_survey(truth, start, goal, o, given, strategy_info("path_aware").stops,
                                          [&](const OnlineStep&, const field::Field& mean, const survey::OnlineSurvey&) {
                                            stepped.push_back(mean.values());
                                          });
  EXPECT_EQ(run.end, named.end);
  ASSERT_EQ(run.legs.size(), named.legs.size());
  for (std::size_t i = 0; i < run.legs.size(); ++i) {
    EXPECT_EQ(run.legs[i].to.x, named.legs[i].to.x);
    EXPECT_EQ(run.legs[i].to.y, named.legs[i].to.y);
  }
  ASSERT_EQ(run.steps.size(), named.steps.size());
  for (std::size_t i = 0; i < run.steps.size(); ++i)
    EXPECT_EQ(run.steps[i].crossing_probability, named.steps[i].crossing_probability);
  // One choice per leg: the first before any data (zeros), each later one on the last step's mean.
  ASSERT_EQ(given.means.size(), run.legs.size());
  ASSERT_GE(given.means.size(), 3u);
  ASSERT_EQ(given.means[0].size(), truth.size());
  EXPECT_TRUE(std::all_of(given.means[0].begin(), given.means[0].end(), [](double v) { return v == 0; }));
  for (std::size_t i = 1; i < given.means.size(); ++i) EXPECT_EQ(given.means[i], stepped[i - 1]) << i;
  // Under a rule that holds soon, `stops` decides whether the run ends there.
  o.rule = {0.2, 0.05, 0.5};
  ShownMeans obeys, flies_on;
  EXPECT_EQ(run_online_survey(truth, start, goal, o, obeys, true).end, "rule");
  EXPECT_EQ(run_online_survey(truth, start, goal, o, flies_on, false).end, "budget");
}

TEST(OnlineRun, TheSameSeedFliesTheSameTrackAndTheBudgetIsKept) {
  const field::Field truth = scenario::generate_scenario('d', 96, 96);
  const plan::Pose start{8, 8, 0}, goal{88, 88, 0};
  OnlineOptions o = small_options("variance");
  o.stop_at_rule = false;
  o.budget_m = 900;
  o.seed = 11;
  const OnlineRun a = run_online_survey(truth, start, goal, o), b = run_online_survey(truth, start, goal, o);
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    EXPECT_EQ(a.legs[i].from.x, b.legs[i].from.x);
    EXPECT_EQ(a.legs[i].to.y, b.legs[i].to.y);
  }
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) EXPECT_EQ(a.steps[i].relative_spread, b.steps[i].relative_spread);
  EXPECT_EQ(a.end, "budget");
  EXPECT_NEAR(a.steps.back().distance_m, 900.0, 1e-6);  // the last leg cut to the budget
}

TEST(OnlineRun, BadRulesBudgetsAndStrategiesAreInputErrors) {
  const field::Field truth = flat(40, 0.1);
  const plan::Pose start{5, 5, 0}, goal{35, 35, 0};
  OnlineOptions o = small_options("variance");
  o.rule.epsilon = 0;
  EXPECT_THROW(run_online_survey(truth, start, goal, o), core::InputError);
  o = small_options("variance");
  o.rule.delta = -1;
  EXPECT_THROW(run_online_survey(truth, start, goal, o), core::InputError);
  o = small_options("variance");
  o.budget_m = -5;
  EXPECT_THROW(run_online_survey(truth, start, goal, o), core::InputError);
  o = small_options("zigzag");
  EXPECT_THROW(run_online_survey(truth, start, goal, o), core::InputError);
}

TEST(Strategies, EveryRegisteredStrategyHasAFactoryAndADescription) {
  ASSERT_FALSE(strategy_names().empty());
  for (const auto& n : strategy_names()) {
    EXPECT_NE(make_strategy(n), nullptr) << n;
    EXPECT_FALSE(strategy_info(n).description.empty()) << n;
  }
  EXPECT_FALSE(strategy_info("lawnmower").stops);
  EXPECT_TRUE(strategy_info("lawnmower_stop").stops);
}

TEST(Candidates, EveryCandidateLiesInsideTheFieldAndIsAtLeastTheMinimumLeg) {
  const field::Field extent = flat(128, 0);
  const CandidateOptions options;
  const auto legs = candidate_legs(extent, options);
  ASSERT_FALSE(legs.empty());
  for (const auto& l : legs) {
    EXPECT_TRUE(extent.contains(l.from.x, l.from.y) && extent.contains(l.to.x, l.to.y));
    EXPECT_GE(l.length(), options.lengths_m.front() - 1e-9);
  }
}

}  // namespace
}  // namespace safepath::online
