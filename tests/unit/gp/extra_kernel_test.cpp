// A kernel the suite does not ship, added the way a researcher adds one: one
// kernel class and one registration, nothing else edited. The rational
// quadratic has a hyperparameter (log_alpha) that is neither a length scale
// nor a signal variance, which the generic tests must accept. This file
// registers it for the test_gp executable only; the parameterised suites over
// kernel_names() (kernel_test.cpp, gaussian_process_test.cpp) then cover it,
// and the tests below prove that they did and that a kernel study runs on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "safepath/gp/composite.hpp"
#include "safepath/gp/exact/gaussian_process.hpp"
#include "safepath/gp/fit/hyper_fit.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "support/temp_dir.hpp"
#include "support/gp_test_support.hpp"

namespace safepath::gp {
namespace {

constexpr const char* kName = testing::kTestOnlyKernel;

// k = (1 + r^2 / (2 a ell^2))^(-a), GPML covRQiso without its sf (Rasmussen &
// Williams 2006, eq. 4.19); hyperparameters [log ell, log a].
class UnitRationalQuadratic final : public LeafKernel {
 public:
  UnitRationalQuadratic() : LeafKernel(kName, {"log_ell", "log_alpha"}, initial()) {}
  std::unique_ptr<Kernel> clone() const override { return std::make_unique<UnitRationalQuadratic>(*this); }
  bool stationary() const override { return true; }

  double value(const Point& x, const Point& z) const override {
    double unused[2];
    return value_grad(x, z, unused);
  }
  double value_grad(const Point& x, const Point& z, double* grad) const override {
    const double ell = std::exp(hyp()[0]), a = std::exp(hyp()[1]);
    const double q = (x - z).squaredNorm() / (2.0 * a * ell * ell);
    const double k = std::pow(1.0 + q, -a);
    grad[0] = 2.0 * a * q / (1.0 + q) * k;                                // d/dlog ell
    grad[1] = k * a * (q / (1.0 + q) - std::log1p(q));                    // d/dlog a
    return k;
  }

 private:
  static Eigen::VectorXd initial() {
    Eigen::VectorXd h(2);
    h << std::log(10.0), std::log(2.0);
    return h;
  }
};

// A unit-variance leaf: rq_test_only is then scale(leaf), and expressions can
// use the leaf itself.
const bool registered = register_leaf(kName, "rational quadratic (test-only)",
                                      [] { return std::make_unique<UnitRationalQuadratic>(); }, {"rational quadratic", 0});

TEST(ExtraKernel, IsRegisteredBesideTheSuitesKernels) {
  ASSERT_TRUE(registered);
  const auto names = kernel_names();
  EXPECT_NE(std::find(names.begin(), names.end(), kName), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "matern_add"), names.end());
  auto k = make_kernel(kName);
  EXPECT_EQ(k->name(), kName);
  EXPECT_EQ(k->num_hyper(), 3);  // log_ell, log_alpha, log_sf
  EXPECT_EQ(kernel_description(kName), "rational quadratic (test-only)");
  EXPECT_EQ(kernel_info(kName).label, "rational quadratic");
  // In an expression beside the suite's kernels, with no rebuild of anything.
  auto mix = make_kernel(std::string("prod(scale(") + kName + "),matern3)");
  EXPECT_EQ(mix->hyper_names(), (std::vector<std::string>{"k1.log_ell", "k1.log_alpha", "k1.log_sf", "k2.log_ell"}));
  EXPECT_EQ(kernel_info(std::string("sum(") + kName + ",se)").label, "rational quadratic + squared exponential");
}

TEST(ExtraKernel, TheGenericSuitesCoverIt) {
  // Every parameterised suite over the registry has instances for the new
  // kernel: no test list was edited to get them.
  const auto* unit = ::testing::UnitTest::GetInstance();
  int covered = 0;
  for (int s = 0; s < unit->total_test_suite_count(); ++s) {
    const auto* suite = unit->GetTestSuite(s);
    const std::string suite_name = suite->name();
    if (suite_name != "Registry/EveryKernel" && suite_name != "Registry/EveryGpKernel") continue;
    for (int t = 0; t < suite->total_test_count(); ++t) {
      const std::string test = suite->GetTestInfo(t)->name();
      if (test.size() > std::string(kName).size() && test.compare(test.size() - std::string(kName).size(), std::string::npos, kName) == 0)
        ++covered;
    }
  }
  EXPECT_GE(covered, 8) << "instances of the generic kernel and GP tests for " << kName;
}

TEST(ExtraKernel, RegisteringATakenOrBadNameIsRefused) {
  const auto factory = [] { return make_kernel("se"); };
  EXPECT_THROW(register_kernel(kName, "again", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("se", "shadow", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("Has Space", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("a,b", "bad", factory), std::invalid_argument);
  EXPECT_THROW(register_kernel("no_factory", "bad", nullptr), std::invalid_argument);
  EXPECT_THROW(register_kernel("a-b", "bad", factory), std::invalid_argument);  // '-' joins file-safe names
  for (const char* reserved : {"sum", "prod", "scale"})
    EXPECT_THROW(register_kernel(reserved, "bad", factory), std::invalid_argument) << reserved;
  EXPECT_THROW(register_kernel("labelled", "bad", factory, {"a, b", 0}), std::invalid_argument);  // a CSV cell
  EXPECT_THROW(register_kernel("negative_k", "bad", factory, {"x", -1}), std::invalid_argument);
}

TEST(ExtraKernel, FitsAndRunsAKernelStudyLikeTheBaselines) {
  // A hyperparameter fit moves it off its start and lowers the NLML.
  const Eigen::MatrixXd X = testing::random_points(120, 21);
  const Eigen::VectorXd y = testing::step_field(X, 22, 0.02);
  GaussianProcess gp(make_kernel(kName), std::log(0.1));
  const FitResult fit = fit_hyperparameters(gp, X, y, FitOptions{});
  EXPECT_LT(fit.nlml, fit.start_nlml);

  // A reduced kernel study with it beside a baseline, through the library.
  safepath::testing::TempDir dir;
  dir.write("step.asc", testing::step_asc());
  study::KernelStudyConfig cfg;
  cfg.scenarios = {(dir.path() / "step.asc").string()};
  cfg.kernels = {kName, "se"};
  cfg.turns = 3;
  cfg.snapshot_kernels = {};
  cfg.out_dir = (dir.path() / "out").string();
  ASSERT_EQ(study::run_kernel_study(cfg), 2);
  const auto table = io::read_text_csv((dir.path() / "out" / "kernel_rmse.csv").string());
  int rows = 0;
  for (const auto& row : table.rows) rows += row.at(table.column_index("kernel")) == kName;
  EXPECT_EQ(rows, 3);  // turns 1, 2, 3
}

}  // namespace
}  // namespace safepath::gp
