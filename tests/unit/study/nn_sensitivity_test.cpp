// The nn sensitivity variants (docs/design.md §4.3, nn): the input frame, the
// refit box, their place in the unit store's key, and K3 under a variant.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "support/study_fixtures.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/run/nn_sensitivity.hpp"
#include "safepath/survey/lawnmower.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

using safepath::testing::slurp;
using safepath::testing::TempDir;

// A survey's binned observations after `turns` legs over tiny_field.
survey::Observations surveyed(const std::string& asc, int turns) {
  const field::Field f = field::read_asc(asc);
  survey::LawnmowerSurvey sv(f, survey::SurveyConfig{});
  sv.advance_to(turns);
  return sv.observations();
}

Eigen::MatrixXd in_frame(const Eigen::MatrixXd& X, const FrameMap& m) {
  Eigen::MatrixXd out = X;
  out.col(0).array() -= m.cx;
  out.col(1).array() -= m.cy;
  return out / m.unit;
}

TEST(InputFrame, CentredMapsTheFieldsLongerSideOntoMinusOneToOne) {
  field::Field f(80, 40, 2.0, 100.0, -20.0);  // 160 m x 80 m from (100, -20)
  const FrameMap m = frame_map(InputFrame::Centred, f);
  EXPECT_DOUBLE_EQ((100.0 - m.cx) / m.unit, -1.0);
  EXPECT_DOUBLE_EQ((260.0 - m.cx) / m.unit, 1.0);
  EXPECT_DOUBLE_EQ((-20.0 - m.cy) / m.unit, -0.5);  // the shorter side keeps the aspect
  EXPECT_DOUBLE_EQ((60.0 - m.cy) / m.unit, 0.5);
  const FrameMap raw = frame_map(InputFrame::Raw, f);
  EXPECT_EQ(raw.cx, 0.0);
  EXPECT_EQ(raw.unit, 1.0);
}

// A stationary kernel sees only distances, which the frame scales by 1/unit,
// and its length starts at 10 m in that unit: the same NLML in either frame.
// nn sees positions relative to the origin: a different model.
TEST(InputFrame, StationaryKernelHasTheSameNlmlInBothFramesNnDoesNot) {
  TempDir dir;
  const std::string asc = test::tiny_field(dir);
  const field::Field f = field::read_asc(asc);
  const survey::Observations obs = surveyed(asc, 3);
  const FrameMap m = frame_map(InputFrame::Centred, f);
  ASSERT_NE(m.unit, 1.0);
  for (const std::string kernel : {"matern3", "se", "matern_add", "nn"}) {
    gp::SurveyModelOptions raw_options, centred_options;
    raw_options.schedule = centred_options.schedule = std::make_shared<gp::NeverRefit>();
    centred_options.length_unit_m = m.unit;
    gp::SurveyModel raw(kernel, raw_options), centred(kernel, centred_options);
    const double a = raw.update(1, obs.X, obs.y).nlml;
    const double b = centred.update(1, in_frame(obs.X, m), obs.y).nlml;
    if (kernel == "nn")
      EXPECT_GT(std::abs(a - b), 1e-3 * std::abs(a)) << kernel;
    else
      EXPECT_NEAR(a, b, 1e-9 * std::abs(a)) << kernel;
  }
}

// Only the length hyperparameters move with the unit; sf and sn do not.
TEST(InputFrame, LengthUnitShiftsOnlyLogEll) {
  gp::SurveyModelOptions o;
  o.length_unit_m = 4.0;
  o.schedule = std::make_shared<gp::NeverRefit>();
  const gp::SurveyModel scaled("matern_add", o), metres("matern_add");
  const auto names = scaled.hyper_names();
  const Eigen::VectorXd a = scaled.regression().hyper(), b = metres.regression().hyper();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const bool length = names[static_cast<std::size_t>(i)].find("log_ell") != std::string::npos;
    EXPECT_NEAR(a[i], b[i] - (length ? std::log(4.0) : 0.0), 1e-15) << names[static_cast<std::size_t>(i)];
  }
}

// The paper's box keeps every refit within a factor 3 of the start; without
// it nn's first refit on raw coordinates leaves that range (its sf runs off).
TEST(RefitBox, NoneLetsAFitLeaveTheBox) {
  TempDir dir;
  const survey::Observations obs = surveyed(test::tiny_field(dir), 4);
  gp::SurveyModelOptions boxed, free;
  free.fit.max_factor = parse_refit_box("none", "--refit-box");
  const gp::TurnUpdate a = gp::SurveyModel("nn", boxed).update(1, obs.X, obs.y);
  const gp::TurnUpdate b = gp::SurveyModel("nn", free).update(1, obs.X, obs.y);
  ASSERT_TRUE(a.refitted && b.refitted);
  const double box = std::log(3.0) + 1e-12;
  EXPECT_LE((a.hyper - a.fit.start).cwiseAbs().maxCoeff(), box);
  EXPECT_GT((b.hyper - b.fit.start).cwiseAbs().maxCoeff(), box);
  EXPECT_LE(b.nlml, a.nlml + 1e-9 * std::abs(a.nlml));  // the larger search space fits no worse
}

TEST(SensitivityFlags, ParseTheirValuesAndNameTheFlagOtherwise) {
  EXPECT_EQ(parse_input_frame("raw", "--input-frame"), InputFrame::Raw);
  EXPECT_EQ(parse_input_frame("centred", "--input-frame"), InputFrame::Centred);
  EXPECT_EQ(parse_refit_box("3", "--refit-box"), 3.0);
  EXPECT_EQ(parse_refit_box("1.5", "--refit-box"), 1.5);
  EXPECT_EQ(parse_refit_box("none", "--refit-box"), 0.0);
  for (const std::string bad : {"1", "0.5", "-3", "inf", "nan", "3x", "", "None"}) {
    try {
      parse_refit_box(bad, "--refit-box");
      ADD_FAILURE() << bad;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--refit-box: '" + bad + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_input_frame("centered", "--input-frame"), core::InputError);
}

// A variant's units are saved under another key: a run with another frame,
// box or prediction in the same folder computes its units rather than reusing
// the paper's, and the paper's rows are unchanged after it.
TEST(SensitivityFlags, EnterTheUnitStoresKey) {
  TempDir dir;
  KernelStudyConfig cfg;
  cfg.scenarios = {test::tiny_field(dir)};
  cfg.kernels = {"nn"};
  cfg.turns = 4;
  cfg.regret_enabled = false;
  cfg.snapshot_kernels = {};
  cfg.out_dir = dir.file("out");
  cfg.gp_threads = 1;
  EXPECT_EQ(run_kernel_study(cfg), 1);
  const std::string paper = slurp(cfg.out_dir + "/kernel_rmse.csv");
  EXPECT_EQ(run_kernel_study(cfg), 0);  // resumed
  KernelStudyConfig centred = cfg, nobox = cfg, exact = cfg;
  centred.input_frame = InputFrame::Centred;
  nobox.refit_box = 0.0;
  exact.exact_prediction = true;
  for (const auto* c : {&centred, &nobox, &exact}) {
    EXPECT_EQ(run_kernel_study(*c), 1);
    EXPECT_NE(slurp(cfg.out_dir + "/kernel_rmse.csv"), paper);
  }
  EXPECT_EQ(run_kernel_study(cfg), 0);  // the paper's own units, kept apart from the variants'
  EXPECT_EQ(slurp(cfg.out_dir + "/kernel_rmse.csv"), paper);
}

// kernel_rmse.csv rows: every kernel's RMSE per scenario, one seed, two turns.
std::string rmse_csv(const std::map<std::string, std::map<std::string, double>>& rmse, const std::string& only = "") {
  std::ostringstream s;
  s << "scenario,kernel,seed,turn,n_obs,refit,rmse,nlml,hyperparameters\n";
  for (const auto& [sc, kernels] : rmse)
    for (const auto& [k, v] : kernels)
      if (only.empty() || k == only)
        for (int t : {1, 2}) s << sc << "," << k << ",1," << t << ",10,1," << v * t << ",0,log_sn=0\n";
  return s.str();
}

TEST(NnSensitivity, JudgesK3WithTheVariantsNnRowsAndTheMainRunsOthers) {
  TempDir dir;
  std::map<std::string, std::map<std::string, double>> main, variant;
  for (const std::string sc : {"a", "b", "c", "d", "e", "f"}) {
    main[sc] = {{"se", 0.2}, {"matern3", 0.1}, {"matern5", 0.15}, {"nn", 0.5}, {"matern_add", 0.08}};  // nn worst everywhere
    variant[sc] = main[sc];
    if (sc == "b" || sc == "d") variant[sc]["nn"] = 0.05;  // nn best in b and d, as the paper states
  }
  variant["a"]["se"] = 9.0;  // never read: only the variant's nn rows count
  const std::string m = dir.write("main.csv", rmse_csv(main));
  const std::string v = dir.write("variant.csv", rmse_csv(variant, "nn"));
  const std::string all = dir.write("all.csv", rmse_csv(variant));
  const auto rows = nn_sensitivity(m, {{"centred", v}, {"all", all}});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].variant, "paper");
  EXPECT_EQ(rows[0].k3.verdict, kHoldsExceptException);
  EXPECT_EQ(rows[1].k3.verdict, kHoldsAsStated);
  EXPECT_EQ(rows[2].k3.verdict, kHoldsAsStated);  // the variant's other kernels are ignored
  ASSERT_EQ(rows[1].scenarios.size(), 6u);
  EXPECT_EQ(rows[1].kernels_above_nn[1], 4);  // b
  EXPECT_EQ(rows[1].kernels_above_nn[0], 0);  // a
  EXPECT_NEAR(rows[1].nn_mean_rmse[1], 0.075, 1e-12);

  write_nn_sensitivity(m, {{"centred", v}}, dir.file("tables"));
  const io::TextTable t = io::read_text_csv(dir.file("tables/nn_sensitivity.csv"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][0], "centred");
  EXPECT_EQ(t.rows[1][1], kHoldsAsStated);
  EXPECT_TRUE(std::filesystem::exists(dir.file("tables/nn_sensitivity.md")));
}

// K3 over fields under each variant: a flip between the paper's nn and a
// variant is shown as "depends on the reading" (a constructed case: nn worst
// in every field of the main run, best in every field of the variant's).
TEST(NnSensitivity, K3OverFieldsIsJudgedUnderEveryVariant) {
  TempDir dir;
  const auto csv = [](double nn, bool nn_only) {
    std::ostringstream s;
    s << "scenario,kernel,seed,turn,n_obs,refit,rmse,nlml,hyperparameters\n";
    for (const std::string sc : {"a", "b", "c", "d", "e", "f"})
      for (int seed = 1; seed <= 5; ++seed)
        for (const auto& [k, v] : std::map<std::string, double>{
                 {"se", 0.2}, {"matern3", 0.1}, {"matern5", 0.15}, {"nn", nn}, {"matern_add", 0.08}})
          if (!nn_only || k == "nn")
            for (int t : {1, 2}) s << sc << "," << k << "," << seed << "," << t << ",10,1," << v * t << ",0,log_sn=0\n";
    return s.str();
  };
  const std::string m = dir.write("main.csv", csv(0.5, false));
  const std::string v = dir.write("best.csv", csv(0.01, true));
  const auto readings = nn_field_readings(m, {{"best", v}});
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(readings[0].reading, "nn paper");
  EXPECT_TRUE(readings[0].headline);
  EXPECT_EQ(readings[0].verdict, kHoldsOverFields);  // 20 of 20 claimed fields (a, c, e, f) in 4 clusters
  EXPECT_EQ(readings[1].verdict, kFailsOverFields);
  write_nn_sensitivity(m, {{"best", v}}, dir.file("tables"));
  const std::string md = slurp(dir.file("tables/nn_fields_readings.md"));
  EXPECT_NE(md.find("depends on the reading"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir.file("tables/nn_fields_readings.csv")));
}

TEST(NnSensitivity, RefusesAVariantWithOtherTurnsNamingItsFile) {
  TempDir dir;
  std::map<std::string, std::map<std::string, double>> main;
  for (const std::string sc : {"a", "b"}) main[sc] = {{"se", 0.2}, {"nn", 0.5}};
  const std::string m = dir.write("main.csv", rmse_csv(main));
  std::string text = rmse_csv(main, "nn");
  text = text.substr(0, text.rfind("b,nn,1,2"));  // b's turn 2 missing
  const std::string v = dir.write("short.csv", text);
  try {
    nn_sensitivity(m, {{"x", v}});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(v + ": scenario b seed 1 turn 2"), std::string::npos) << e.what();
  }
  main["a"].erase("nn");
  main["b"].erase("nn");
  EXPECT_THROW(nn_sensitivity(dir.write("no_nn.csv", rmse_csv(main)), {{"x", v}}), core::InputError);
}

}  // namespace
}  // namespace safepath::study
