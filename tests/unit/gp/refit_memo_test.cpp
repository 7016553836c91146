// The refit memo: exact round trips, keys that change with every input, a
// model that uses what the memo holds, and clear errors for a damaged file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/fit/refit_memo.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

using safepath::testing::TempDir;

FitResult some_fit() {
  FitResult f;
  f.start = Eigen::Vector3d(std::log(10.0), 0.0, std::log(0.1));
  f.hyper = Eigen::Vector3d(1.0 / 3.0, -0x1.23456789abcdep-7, -2.0);
  f.lower = f.start.array() - std::log(3.0);
  f.upper = f.start.array() + std::log(3.0);
  f.start_nlml = 123.456789;
  f.nlml = -0.1 / 7.0;
  f.evaluations = 17;
  f.failed_evaluations = 2;
  f.stop = "line search: step too small\nsecond line";
  return f;
}

TEST(RefitMemo, TextRoundTripsEveryBit) {
  const FitResult f = some_fit();
  const FitResult g = fit_from_text(fit_to_text(f), "memo");
  EXPECT_EQ(g.start, f.start);
  EXPECT_EQ(g.hyper, f.hyper);
  EXPECT_EQ(g.lower, f.lower);
  EXPECT_EQ(g.upper, f.upper);
  EXPECT_EQ(g.start_nlml, f.start_nlml);
  EXPECT_EQ(g.nlml, f.nlml);
  EXPECT_EQ(g.evaluations, 17);
  EXPECT_EQ(g.failed_evaluations, 2);
  EXPECT_EQ(g.stop, "line search: step too small second line");  // kept on one line
}

TEST(RefitMemo, KeyChangesWithEveryInput) {
  const Eigen::MatrixXd X = testing::random_points(30, 1);
  const Eigen::VectorXd y = testing::step_field(X, 2);
  const GaussianProcess gp(make_kernel("matern3"), std::log(0.1));
  const FitOptions options;
  const std::string key = refit_key(gp, X, y, options);
  EXPECT_EQ(key.size(), 32u);
  EXPECT_EQ(refit_key(gp, X, y, options), key);

  Eigen::MatrixXd X2 = X;
  X2(7, 1) = std::nextafter(X2(7, 1), 1e9);
  EXPECT_NE(refit_key(gp, X2, y, options), key);
  Eigen::VectorXd y2 = y;
  y2[3] += 1e-12;
  EXPECT_NE(refit_key(gp, X, y2, options), key);
  GaussianProcess other_start = gp;
  Eigen::VectorXd h = gp.hyper();
  h[0] += 1e-9;
  other_start.set_hyper(h);
  EXPECT_NE(refit_key(other_start, X, y, options), key);
  EXPECT_NE(refit_key(GaussianProcess(make_kernel("matern5"), std::log(0.1)), X, y, options), key);
  for (int field = 0; field < 5; ++field) {
    FitOptions other = options;
    if (field == 0) other.max_factor = 2.0;
    if (field == 1) other.max_iterations += 1;
    if (field == 2) other.max_evaluations += 1;
    if (field == 3) other.epsilon *= 10;
    if (field == 4) other.delta *= 10;
    EXPECT_NE(refit_key(gp, X, y, other), key) << "option " << field;
  }
  EXPECT_NE(refit_key(GaussianProcess(make_kernel("matern3"), std::log(0.2)), X, y, options), key);  // log sn
  set_threads(threads() + 1);
  EXPECT_NE(refit_key(gp, X, y, options), key);
  set_threads(0);
}

// A survey-like sequence: the observations of turn t are the first 12 t rows.
struct Turns {
  Eigen::MatrixXd X = testing::random_points(96, 3);
  Eigen::VectorXd y = testing::step_field(X, 4);
  std::vector<TurnUpdate> run(SurveyModelOptions options) const {
    SurveyModel model("se", std::move(options));
    std::vector<TurnUpdate> out;
    for (int t = 1; t <= 8; ++t) out.push_back(model.update(t, X.topRows(12 * t), y.head(12 * t)));
    return out;
  }
};

TEST(RefitMemo, AModelWritesItsRefitsAndAnotherReadsThem) {
  TempDir dir;
  const auto memo = std::make_shared<const RefitMemo>(dir.file("refits"));
  const Turns turns;
  const auto plain = turns.run({});
  SurveyModelOptions writing;
  writing.refit_memo = {memo, false};
  const auto written = turns.run(writing);
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("refits")), {}), 3);  // turns 1, 4, 8
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(written[i].hyper, plain[i].hyper) << "turn " << i + 1;

  // Every remembered fit is replaced by one with other hyperparameters: a
  // reading model must take them (it did not refit), a writing one not.
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("refits"))) {
    FitResult f = fit_from_text(safepath::testing::slurp(entry.path().string()), "memo");
    f.hyper.array() += 0.01;
    std::ofstream(entry.path()) << fit_to_text(f);
  }
  SurveyModelOptions reading;
  reading.refit_memo = {memo, true};
  const auto read = turns.run(reading);
  // Turn 1 read the replaced fit; turns 4 and 8 then start elsewhere, miss and are written.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("refits")), {}), 5);
  const Eigen::VectorXd replaced = (plain[0].hyper.array() + 0.01).matrix();
  EXPECT_EQ(read[0].hyper, replaced);
  EXPECT_EQ(turns.run(writing)[0].hyper, plain[0].hyper);

  // An entry that does not start where the model stands is not taken (the
  // writing run above put the true fits back; these would show if taken).
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("refits"))) {
    FitResult f = fit_from_text(safepath::testing::slurp(entry.path().string()), "memo");
    f.start[0] += 1.0;
    f.hyper.array() += 0.01;
    std::ofstream(entry.path()) << fit_to_text(f);
  }
  EXPECT_EQ(turns.run(reading)[0].hyper, plain[0].hyper);
}

TEST(RefitMemo, DamagedEntriesAreErrorsNamingTheFileAndField) {
  const std::string good = fit_to_text(some_fit());
  const auto message = [](const std::string& text) {
    try {
      fit_from_text(text, "units/refits/k.csv");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string truncated = good.substr(0, good.find("\nnlml ") + 1);
  EXPECT_NE(message(truncated).find("units/refits/k.csv: fit: the 9 fields"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("hyper ") + 6, 1, "z");
  EXPECT_NE(message(bad).find("units/refits/k.csv: hyper: hex floating-point numbers"), std::string::npos)
      << message(bad);
  EXPECT_NE(message(good + "colour blue\n").find("colour:"), std::string::npos);
  EXPECT_NE(message(good + "nlml 0x1p+0\n").find("nlml: one line of it, found two"), std::string::npos);
  bad = good;
  bad.replace(bad.find("evaluations ") + 12, 2, "-1");
  EXPECT_NE(message(bad).find("evaluations: a whole number"), std::string::npos) << message(bad);
}

}  // namespace
}  // namespace safepath::gp
