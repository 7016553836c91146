#include "safepath/survey/lawnmower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "safepath/core/error.hpp"
#include "safepath/scenario/generator.hpp"
#include "support/temp_dir.hpp"

namespace safepath::survey {
namespace {

field::Field test_field() { return scenario::generate_scenario('b', 64, 64); }

TEST(LawnmowerSurvey, SonarSeesOnlyBetweenOcclusionAndMaxRange) {
  const field::Field truth = test_field();
  LawnmowerSurvey sv(truth, SurveyConfig{});
  sv.advance_to(sv.num_legs());
  ASSERT_FALSE(sv.samples().empty());
  for (const auto& s : sv.samples()) {
    const double d = std::abs(s.x - sv.leg_x(s.leg));
    ASSERT_GE(d, 10.0 - 1e-12);
    ASSERT_LE(d, 20.0 + 1e-12);
    ASSERT_TRUE(truth.contains(s.x, s.y));
  }
}

TEST(LawnmowerSurvey, FullCoverageAfterTheLastLegWithDefaultSpacing) {
  const field::Field truth = scenario::generate_scenario('a', 256, 256);
  LawnmowerSurvey sv(truth, SurveyConfig{});
  EXPECT_EQ(sv.num_legs(), 51);  // legs at 2.5, 7.5, ..., 252.5 m
  sv.advance_to(36);
  double seen36 = 0;
  for (double v : sv.coverage().values()) seen36 += v;
  EXPECT_LT(seen36, truth.size());  // after 36 turns the east is still unseen
  sv.advance_to(sv.num_legs());
  for (double v : sv.coverage().values()) ASSERT_EQ(v, 1.0);
  EXPECT_FALSE(sv.advance());
}

TEST(LawnmowerSurvey, NoiseStaysWithinTheStatedBound) {
  const field::Field truth = test_field();
  SurveyConfig cfg;
  cfg.seed = 7;
  LawnmowerSurvey sv(truth, cfg);
  sv.advance_to(6);
  const double bound = 1e-4 * truth.max_value();
  double largest = 0;
  for (const auto& s : sv.samples()) {
    const double e = std::abs(s.value - truth.sample(s.x, s.y));
    ASSERT_LE(e, bound * (1 + 1e-12));
    largest = std::max(largest, e);
  }
  EXPECT_GT(largest, 0.5 * bound);  // the noise is really there
}

TEST(LawnmowerSurvey, BinsAreTheMeansOfTheirSamplesAtTheBinCentre) {
  const field::Field truth = test_field();
  SurveyConfig cfg;
  cfg.bin_size_m = 6.0;  // does not divide 64 m: partial bins at the edges
  LawnmowerSurvey sv(truth, cfg);
  sv.advance_to(5);
  std::map<std::pair<int, int>, std::pair<double, int>> brute;
  for (const auto& s : sv.samples()) {
    auto& b = brute[{static_cast<int>(s.x / 6.0), static_cast<int>(s.y / 6.0)}];
    b.first += s.value;
    ++b.second;
  }
  const Observations obs = sv.observations();
  ASSERT_EQ(static_cast<std::size_t>(obs.size()), brute.size());
  for (Eigen::Index i = 0; i < obs.size(); ++i) {
    const int c = static_cast<int>(obs.X(i, 0) / 6.0), r = static_cast<int>(obs.X(i, 1) / 6.0);
    const auto& b = brute.at({c, r});
    EXPECT_NEAR(obs.y(i), b.first / b.second, 1e-12);
    EXPECT_EQ(obs.count[i], b.second);
    EXPECT_DOUBLE_EQ(obs.X(i, 0), c < 10 ? 6.0 * c + 3.0 : 62.0);  // last column spans [60, 64]
  }
}

TEST(LawnmowerSurvey, BinSizeZeroGivesEverySampleUnbinnedInSurveyOrder) {
  const field::Field truth = test_field();
  SurveyConfig cfg;
  cfg.bin_size_m = 0;
  LawnmowerSurvey sv(truth, cfg);
  sv.advance_to(3);
  const Observations obs = sv.observations();
  ASSERT_EQ(static_cast<std::size_t>(obs.size()), sv.samples().size());
  ASSERT_GT(obs.size(), 0);
  for (std::size_t i = 0; i < sv.samples().size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    EXPECT_EQ(obs.X(r, 0), sv.samples()[i].x);
    EXPECT_EQ(obs.X(r, 1), sv.samples()[i].y);
    EXPECT_EQ(obs.y[r], sv.samples()[i].value);
    EXPECT_EQ(obs.count[i], 1);
  }
  // The same samples as a binned survey of the same seed sees.
  LawnmowerSurvey binned(truth, SurveyConfig{});
  binned.advance_to(3);
  ASSERT_EQ(binned.samples().size(), sv.samples().size());
  EXPECT_EQ(binned.samples().back().value, sv.samples().back().value);
}

TEST(LawnmowerSurvey, SameSeedSameDataDifferentSeedDifferentNoise) {
  const field::Field truth = test_field();
  SurveyConfig cfg;
  cfg.seed = 3;
  LawnmowerSurvey a(truth, cfg), b(truth, cfg);
  a.advance_to(4);
  for (int i = 0; i < 4; ++i) b.advance();
  EXPECT_EQ(a.observations().y, b.observations().y);
  cfg.seed = 4;
  LawnmowerSurvey c(truth, cfg);
  c.advance_to(4);
  EXPECT_NE(a.observations().y, c.observations().y);
}

TEST(LawnmowerSurvey, LegsAlternateDirectionAndSpacing) {
  const field::Field truth = test_field();
  SurveyConfig cfg;
  cfg.lane_spacing_m = 8;
  LawnmowerSurvey sv(truth, cfg);
  EXPECT_DOUBLE_EQ(sv.leg_x(1) - sv.leg_x(0), 8.0);
  EXPECT_NE(sv.leg_northbound(0), sv.leg_northbound(1));
  sv.advance_to(2);
  // The first samples of leg 1 are at the north end (it runs south).
  const SonarSample* first_leg1 = nullptr;
  for (const auto& s : sv.samples())
    if (s.leg == 1) {
      first_leg1 = &s;
      break;
    }
  ASSERT_NE(first_leg1, nullptr);
  EXPECT_GT(first_leg1->y, 60.0);
}

TEST(LawnmowerSurvey, RejectsImpossibleSettings) {
  const field::Field truth = test_field();
  auto with = [&](auto change) {
    SurveyConfig cfg;
    change(cfg);
    return cfg;
  };
  EXPECT_THROW(LawnmowerSurvey(truth, with([](SurveyConfig& c) { c.lane_spacing_m = 0; })), core::InputError);
  EXPECT_THROW(LawnmowerSurvey(truth, with([](SurveyConfig& c) { c.min_range_m = 30; })), core::InputError);
  EXPECT_THROW(LawnmowerSurvey(truth, with([](SurveyConfig& c) { c.bin_size_m = -1; })), core::InputError);
  EXPECT_THROW(LawnmowerSurvey(truth, with([](SurveyConfig& c) { c.noise_fraction = -1; })), core::InputError);
}

// Found by the command-line fuzzer (vecchia_convergence --bin 1.8e19 crashed):
// a bin a billion times wider than the field rounded to no bins at all.
TEST(LawnmowerSurvey, ABinWiderThanTheFieldIsOneBinHoldingEverySample) {
  const field::Field truth = test_field();
  SurveyConfig config;
  config.bin_size_m = 1.8e19;
  LawnmowerSurvey sv(truth, config);
  sv.advance_to(sv.num_legs());
  const Observations obs = sv.observations();
  ASSERT_EQ(obs.size(), 1);
  EXPECT_EQ(static_cast<std::size_t>(obs.count[0]), sv.samples().size());
}

// A turn count beyond the survey is refused, never clamped (issue 32).
TEST(LawnmowerSurvey, TurnsBeyondTheSurveyAreAnErrorNotTheWholeSurvey) {
  EXPECT_EQ(last_turn(0, 13, "b"), 13);
  EXPECT_EQ(last_turn(13, 13, "b"), 13);
  EXPECT_EQ(last_turn(4, 13, "b"), 4);
  try {
    last_turn(14, 13, "b");
    FAIL() << "14 of 13 legs was accepted";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "--turns: 14: at most 13, the legs of the survey over scenario b (0 = the whole survey)");
  }
}

}  // namespace
}  // namespace safepath::survey
