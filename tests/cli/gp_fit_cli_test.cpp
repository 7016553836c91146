// bench/gp_fit: its results equal the library's, and every bad input is a
// one-line error with a non-zero exit that leaves no output behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/vecchia/vecchia.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int code;
  std::string err;
};

class GpFitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gp_fit_test_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    X = testing::random_points(25, 201);
    y = testing::step_field(X, 202);
    std::ofstream train(dir / "train.csv");
    train.precision(17);
    train << "x,y,value\n";
    for (Eigen::Index i = 0; i < X.rows(); ++i) train << X(i, 0) << ',' << X(i, 1) << ',' << y[i] << '\n';
    std::ofstream query(dir / "query.csv");
    query << "1.5,2.5\n50,50\n99,3\n";
  }
  void TearDown() override { fs::remove_all(dir); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  CliResult run(const std::string& args) const {
    const std::string err = (dir / "stderr.txt").string();
    const std::string cmd = std::string(SAFEPATH_BINARY_DIR) + "/bench/gp_fit " + args + " --out " +
                            (dir / "out").string() + " > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, core::read_file(err)};
  }
  void expect_error(const std::string& args, const std::vector<std::string>& mentions) {
    const CliResult r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("gp_fit: error: ", 0), 0u) << r.err;
    for (const auto& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << "'" << m << "' not in: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "fit.csv")) << args;
    EXPECT_FALSE(fs::exists(dir / "out" / "predictions.csv")) << args;
  }

  fs::path dir;
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
};

TEST_F(GpFitCli, ResultsMatchTheLibrary) {
  const CliResult r = run("--train " + path("train.csv") + " --kernel matern5 --hyp 2,-0.5,-2 --query " + path("query.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto kv = testing::read_key_values(path("out/fit.csv"));
  GaussianProcess gp(make_kernel("matern5"), -2.0);
  gp.set_hyper(Eigen::Vector3d(2.0, -0.5, -2.0));
  gp.fit(X, y);
  EXPECT_NEAR(kv.at("nlml"), gp.nlml(), 1e-12 * std::abs(gp.nlml()));
  EXPECT_NEAR(kv.at("dnlml_log_sn"), gp.nlml_gradient()[2], 1e-10);
  EXPECT_EQ(kv.at("log_ell"), 2.0);
  const auto pred = io::read_numeric_csv(path("out/predictions.csv"));
  ASSERT_EQ(pred.columns, (std::vector<std::string>{"x_m", "y_m", "mean", "var_latent", "var_noisy"}));
  ASSERT_EQ(pred.rows.size(), 3u);
  Eigen::MatrixXd Xs(3, 2);
  Xs << 1.5, 2.5, 50, 50, 99, 3;
  const Prediction p = gp.predict(Xs);
  for (Eigen::Index i = 0; i < 3; ++i) {
    const auto& row = pred.rows[static_cast<std::size_t>(i)];
    EXPECT_EQ(row[0], Xs(i, 0));
    EXPECT_NEAR(row[2], p.mean[i], 1e-13);
    EXPECT_NEAR(row[3], p.var_latent[i], 1e-13);
    EXPECT_NEAR(row[4], p.var_noisy[i], 1e-13);
  }
}

TEST_F(GpFitCli, VecchiaResultsMatchTheLibrary) {
  const CliResult r = run("--train " + path("train.csv") + " --kernel matern3 --hyp 2.5,-0.3,-2 --inference vecchia "
                          "--neighbours 6 --ordering random --ordering-seed 9 --time-repeats 2 --query " + path("query.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto kv = testing::read_key_values(path("out/fit.csv"));
  VecchiaOptions o;
  o.neighbours = 6;
  o.ordering = VecchiaOrdering::Random;
  o.seed = 9;
  VecchiaGp gp(make_kernel("matern3"), -2.0, o);
  gp.set_hyper(Eigen::Vector3d(2.5, -0.3, -2.0));
  gp.fit(X, y);
  EXPECT_NEAR(kv.at("nlml"), gp.nlml(), 1e-12 * std::abs(gp.nlml()));
  EXPECT_NEAR(kv.at("dnlml_log_ell"), gp.nlml_gradient()[0], 1e-10);
  EXPECT_GT(kv.at("nlml_grad_seconds"), 0.0);
  EXPECT_NE(core::read_file(path("out/fit.csv")).find("\ninference,vecchia(m=6; random; seed 9)\n"), std::string::npos);
  const auto pred = io::read_numeric_csv(path("out/predictions.csv"));
  Eigen::MatrixXd Xs(3, 2);
  Xs << 1.5, 2.5, 50, 50, 99, 3;
  const Prediction p = gp.predict(Xs);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(pred.rows[static_cast<std::size_t>(i)][2], p.mean[i], 1e-13);
}

TEST_F(GpFitCli, BadInferenceSettingsAreErrors) {
  expect_error("--train " + path("train.csv") + " --inference laplace", {"--inference", "laplace", "exact, vecchia"});
  expect_error("--train " + path("train.csv") + " --inference vecchia --ordering morton", {"--ordering", "morton"});
  expect_error("--train " + path("train.csv") + " --inference vecchia --neighbours 0", {"--neighbours"});
  expect_error("--train " + path("train.csv") + " --inference vecchia --local-k 5", {"--local-k", "--neighbours"});
}

TEST_F(GpFitCli, OptimizeLowersTheNlml) {
  const CliResult r = run("--train " + path("train.csv") + " --kernel se --optimize --max-factor 3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto kv = testing::read_key_values(path("out/fit.csv"));
  EXPECT_LE(kv.at("nlml"), kv.at("start_nlml"));
  EXPECT_LE(std::abs(kv.at("log_ell") - std::log(10.0)), std::log(3.0) + 1e-12);
  EXPECT_GT(kv.at("evaluations"), 1);
}

TEST_F(GpFitCli, NonNumericCellNamesFileLineAndColumn) {
  write("bad.csv", "x,y,value\n1,2,3\n4,five,6\n");
  expect_error("--train " + path("bad.csv"), {"bad.csv", "line 3 column 2", "five"});
}

TEST_F(GpFitCli, WrongColumnCountsAreErrors) {
  write("two.csv", "1,2\n3,4\n");
  expect_error("--train " + path("two.csv"), {"two.csv", "3 columns"});
  write("ragged.csv", "1,2,3\n4,5,6,7\n");
  expect_error("--train " + path("ragged.csv"), {"ragged.csv", "line 2"});
  write("q3.csv", "1,2,3\n");
  expect_error("--train " + path("train.csv") + " --query " + path("q3.csv"), {"q3.csv", "2 columns"});
}

TEST_F(GpFitCli, EmptyOrMissingTrainingFileIsAnError) {
  write("empty.csv", "x,y,value\n");
  expect_error("--train " + path("empty.csv"), {"empty.csv", "at least one data row"});
  expect_error("--train " + path("nope.csv"), {"nope.csv"});
}

TEST_F(GpFitCli, BadHyperparametersAreErrors) {
  expect_error("--train " + path("train.csv") + " --kernel matern_add --hyp 1,2,3",
               {"--hyp", "5 values", "matern_add", "found 3"});
  expect_error("--train " + path("train.csv") + " --kernel se --hyp 1,abc,3", {"--hyp", "abc"});
}

TEST_F(GpFitCli, UnknownKernelListsTheKnownOnes) {
  // Every kernel the tool was built with is listed, whatever the registry holds.
  std::vector<std::string> mentions = {"--kernel", "'no_such_kernel'"};
  for (const auto& name : testing::shipped_kernel_names()) mentions.push_back(name);
  expect_error("--train " + path("train.csv") + " --kernel no_such_kernel", mentions);
}

TEST_F(GpFitCli, AKernelExpressionRunsWithoutARebuild) {
  const std::string hyp = " --hyp 2.1,-0.4,3.0,-1.2,-2";
  const CliResult r = run("--train " + path("train.csv") + " --kernel 'sum(scale(matern3), scale(matern5))'" + hyp);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto kv = testing::read_key_values(path("out/fit.csv"));
  GaussianProcess add(make_kernel("matern_add"), -2.0);  // the same function at the same hyperparameters
  Eigen::VectorXd h(5);
  h << 2.1, -0.4, 3.0, -1.2, -2.0;
  add.set_hyper(h);
  add.fit(X, y);
  EXPECT_NEAR(kv.at("nlml"), add.nlml(), 1e-12 * std::abs(add.nlml()));
  EXPECT_NEAR(kv.at("dnlml_k2.log_sf"), add.nlml_gradient()[3], 1e-10 * std::max(1.0, std::abs(add.nlml_gradient()[3])));
  EXPECT_EQ(kv.at("k1.log_ell"), 2.1);
  // The kernel cell is the file-safe spelling: no comma splits the row.
  EXPECT_NE(core::read_file(path("out/fit.csv")).find("\nkernel,sum-scale-matern3-scale-matern5\n"), std::string::npos);
}

TEST_F(GpFitCli, ListKernelsPrintsTheShippedKernelsWithoutTrainingData) {
  const std::string out = path("list.csv");
  const std::string tool = std::string(SAFEPATH_BINARY_DIR) + "/bench/gp_fit";
  ASSERT_EQ(std::system((tool + " --list-kernels > " + out).c_str()), 0);
  const auto table = io::read_text_csv(out);
  EXPECT_EQ(table.columns,
            (std::vector<std::string>{"name", "label", "local_k", "stationary", "structure", "hyperparameters"}));
  std::vector<std::string> names;
  for (const auto& row : table.rows) names.push_back(row.at(0));
  EXPECT_EQ(names, testing::shipped_kernel_names());
  for (const auto& row : table.rows) {
    const KernelInfo info = kernel_info(row.at(0));
    EXPECT_EQ(row.at(1), info.label);
    EXPECT_EQ(row.at(2), std::to_string(info.local_neighbours));
    EXPECT_EQ(make_kernel(row.at(4))->num_hyper(), make_kernel(row.at(0))->num_hyper()) << row.at(4);
  }
  // With --kernel, that kernel alone (an expression too).
  ASSERT_EQ(std::system((tool + " --list-kernels --kernel 'prod(scale(se),matern1)' > " + out).c_str()), 0);
  EXPECT_EQ(core::read_file(out),
            "name,label,local_k,stationary,structure,hyperparameters\n"
            "prod-scale-se-matern1,squared exponential × Matérn 1/2,0,1,prod-scale-se-matern1,k1.log_ell;k1.log_sf;k2.log_ell\n");
}

TEST_F(GpFitCli, ABadKernelExpressionIsAnError) {
  expect_error("--train " + path("train.csv") + " --kernel 'sum(se,matern3'",
               {"--kernel", "at character 15", "')' closing 'sum('"});
}

TEST_F(GpFitCli, CholeskyFailureIsAnError) {
  // sf^2 overflows: the covariance is not finite.
  expect_error("--train " + path("train.csv") + " --kernel se --hyp 1,400,-2", {"Cholesky", "se"});
}

}  // namespace
}  // namespace safepath::gp
